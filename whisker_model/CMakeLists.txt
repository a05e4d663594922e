add_library(wb_whisker_model
  hall_sensor.cc
  magnet_field.cc
  whisker_inverse.cc
  sensor_faults.cc
  whisker_layout.cc
  whisker_mast.cc
)
target_link_libraries(wb_whisker_model PUBLIC wb_physics)
