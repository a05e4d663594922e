# libpng directly too: the PNG tests write grey, palette and 16-bit files that
# WritePng (RGBA8 only) cannot.
find_package(PNG REQUIRED)
wb_add_test_program(golden_tests
  SOURCES chart_test.cc image_compare_test.cc png_io_test.cc renderer_test.cc snapshot_test.cc
  LIBS wb_golden PNG::PNG)
