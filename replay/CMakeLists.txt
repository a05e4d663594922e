find_package(ZLIB REQUIRED)  # CRC-32 of MCAP chunks and data section
add_library(wb_replay
  cdr.cc
  dataset_reader.cc
  dataset_writer.cc
  file_util.cc
  mcap_reader.cc
  mcap_writer.cc
  metrics.cc
  replay_run.cc
  ros_messages.cc
  trajectory.cc
)
# replay/ uses the Bullet-free headers of the folders below it (sim_frame.h,
# whisker_layout.h, whisker_inverse.h, whisker_configurations.h, tracks.h) and
# never includes Bullet; linking their libraries brings Bullet's along.
target_include_directories(wb_replay PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(wb_replay PUBLIC wb_robot_model wb_slam Eigen3::Eigen ZLIB::ZLIB nlohmann_json::nlohmann_json
                      OpenSSL::Crypto)
