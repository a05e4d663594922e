# Offscreen renderer (OSMesa), snapshots, charts, PNG I/O and image comparison.
# Plain-data inputs: depends on no other folder of the bench but common/ (the
# rules of its options: fields.h, option_rules.h).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)

add_library(wb_golden
  chart.cc
  curve_chart.cc
  image_compare.cc
  internal/bitmap_font.cc
  internal/canvas.cc
  internal/chart_style.cc
  osmesa_renderer.cc
  png_io.cc
  renderer.cc
  snapshot.cc
  strip_chart.cc
)
target_include_directories(wb_golden PUBLIC ${PROJECT_SOURCE_DIR})
# libOSMesa only, never also libGL: libOSMesa exports the whole GL API, and with
# libGL linked the calls bind to glvnd and go nowhere (measured on Debian 12 with Mesa 22.3.6; golden/README.md).
target_link_libraries(wb_golden PUBLIC Eigen3::Eigen PRIVATE wb_common PkgConfig::OSMESA PNG::PNG)
wb_forbid_bullet(wb_golden)

# Renders a synthetic scene: wb_snapshot_demo [output directory, default /tmp].
add_executable(wb_snapshot_demo snapshot_demo.cc)
target_link_libraries(wb_snapshot_demo PRIVATE wb_golden)
