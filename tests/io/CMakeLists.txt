wb_add_test_program(io_tests
  SOURCES cdr_test.cc dataset_reader_test.cc dataset_writer_test.cc mcap_options_test.cc mcap_writer_test.cc
          pcd_test.cc trajectory_test.cc
  LIBS wb_io)

# Independent check: a synthetic dataset written by DatasetWriter must open in
# the npm MCAP/CDR readers [npm-readers].
add_executable(make_fixture_dataset make_fixture_dataset.cc)
target_link_libraries(make_fixture_dataset PRIVATE wb_io)

get_filename_component(WB_NODE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../node ABSOLUTE)
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(STATUS "io.independent_reader_opens_dataset skipped: 'node' not found")
elseif(NOT EXISTS ${WB_NODE_TESTS_DIR}/node_modules)
  message(STATUS "io.independent_reader_opens_dataset skipped: ${WB_NODE_TESTS_DIR}/node_modules "
                 "missing (run: npm ci --prefix tests/node)")
else()
  set(fixture ${CMAKE_CURRENT_BINARY_DIR}/fixture_dataset.mcap)
  add_test(NAME io.make_fixture_dataset COMMAND make_fixture_dataset ${fixture})
  set_tests_properties(io.make_fixture_dataset PROPERTIES FIXTURES_SETUP io_fixture_dataset)
  add_test(NAME io.independent_reader_opens_dataset
           COMMAND ${NODE_EXECUTABLE} ${WB_NODE_TESTS_DIR}/read_dataset.mjs ${fixture})
  set_tests_properties(io.independent_reader_opens_dataset PROPERTIES
                       FIXTURES_REQUIRED io_fixture_dataset LABELS integration)
endif()

# Independent check of the map format: PCL's own PCD reader, in a program of
# its own so that PCL's heavy headers stay in one translation unit.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
wb_add_test_program(io_pcl_tests SOURCES pcd_opens_in_pcl_test.cc LIBS wb_io ${PCL_LIBRARIES})
target_include_directories(io_pcl_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
