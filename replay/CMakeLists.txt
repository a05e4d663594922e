find_package(ZLIB REQUIRED)  # CRC-32 of MCAP chunks and data section
add_library(wb_replay
  cdr.cc
  dataset_reader.cc
  dataset_writer.cc
  mcap_reader.cc
  mcap_writer.cc
  metrics.cc
  ros_messages.cc
  trajectory.cc
)
# replay/ sees robot_model's plain-data headers (sim_frame.h, whisker_layout.h), never Bullet.
target_include_directories(wb_replay PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(wb_replay PUBLIC Eigen3::Eigen ZLIB::ZLIB nlohmann_json::nlohmann_json)
