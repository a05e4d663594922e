# The sensing side of a whisker, Bullet-free: layout, magnet field, TLV493D,
# inverse model and calibration, sensor faults and the health monitor. The mast
# (a Bullet hinge) is simulator/'s.
add_library(wb_whisker_model
  hall_sensor.cc
  magnet_field.cc
  whisker_inverse.cc
  sensor_faults.cc
  whisker_layout.cc
)
target_link_libraries(wb_whisker_model PUBLIC wb_common)
wb_forbid_bullet(wb_whisker_model)
