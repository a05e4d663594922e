# File formats: CDR, ROS 2 messages, MCAP reader and writer, the dataset reader
# and writer, the contact export (ROS 2 SLAM input), TUM trajectories, PCD maps. No Bullet, no SLAM.
find_package(ZLIB REQUIRED)  # CRC-32 of MCAP chunks and data section
# MCAP chunk compression: zstd, and lz4 in its frame format [mcap-spec: Records, Chunk].
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
add_library(wb_io
  cdr.cc
  contacts_writer.cc
  dataset_reader.cc
  dataset_writer.cc
  internal/dataset_header.cc
  internal/frame_assembler.cc
  internal/frame_messages.cc
  internal/mcap_compression.cc
  internal/mcap_data_section.cc
  internal/mcap_records.cc
  internal/mcap_summary.cc
  mcap_reader.cc
  mcap_writer.cc
  pcd.cc
  rm3_bag.cc
  rm3_whiskers.cc
  ros_messages.cc
  trajectory.cc
)
target_link_libraries(wb_io PUBLIC wb_robot_model wb_whisker_model wb_common Eigen3::Eigen ZLIB::ZLIB
                      nlohmann_json::nlohmann_json PRIVATE PkgConfig::ZSTD PkgConfig::LZ4)
wb_forbid_bullet(wb_io)
