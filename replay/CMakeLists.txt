find_package(ZLIB REQUIRED)  # CRC-32 of MCAP chunks and data section

# The thesis's result tables, embedded so that reports need no file beside the program.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/data/thesis_results.json)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/thesis_results.json WB_THESIS_RESULTS_JSON)
configure_file(thesis_reference.cc.in ${CMAKE_CURRENT_BINARY_DIR}/thesis_reference.cc @ONLY)
add_library(wb_replay
  calibration_study.cc
  cdr.cc
  dataset_reader.cc
  dataset_writer.cc
  file_util.cc
  mcap_reader.cc
  mcap_writer.cc
  metrics.cc
  place_calibration.cc
  replay_run.cc
  run_snapshot.cc
  ros_messages.cc
  study.cc
  ${CMAKE_CURRENT_BINARY_DIR}/thesis_reference.cc
  trajectory.cc
)
# replay/ uses the Bullet-free headers of the folders below it (sim_frame.h,
# whisker_layout.h, whisker_inverse.h, whisker_configurations.h, tracks.h) and
# never includes Bullet; linking their libraries brings Bullet's along.
target_include_directories(wb_replay PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(wb_replay PUBLIC wb_robot_model wb_slam wb_golden Eigen3::Eigen ZLIB::ZLIB nlohmann_json::nlohmann_json
                      OpenSSL::Crypto)
