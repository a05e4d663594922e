add_library(wb_physics
  arena.cc
  world.cc
)
target_include_directories(wb_physics PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(wb_physics PUBLIC PkgConfig::BULLET Eigen3::Eigen)
