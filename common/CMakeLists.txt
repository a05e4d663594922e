# Shared by every folder: seeded random streams, record spools on disk, atomic
# file writes, a deterministic parallel-for, named fields of options structs.
add_library(wb_common
  file_util.cc
  progress.cc
)
target_include_directories(wb_common PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(wb_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)  # SHA-256
wb_forbid_bullet(wb_common)
