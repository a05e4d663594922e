wb_add_test_program(io_tests
  SOURCES cdr_test.cc contacts_writer_test.cc dataset_reader_test.cc dataset_writer_test.cc mcap_compression_test.cc
          mcap_options_test.cc rm3_bag_test.cc rm3_whiskers_test.cc
          mcap_writer_test.cc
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
  # One fixture per chunk compression [mcap-spec: Records, Chunk]; the zstd one keeps the old test names.
  foreach(compression zstd lz4 none)
    set(suffix "")
    if(NOT compression STREQUAL "zstd")
      set(suffix "_${compression}")
    endif()
    set(fixture ${CMAKE_CURRENT_BINARY_DIR}/fixture_dataset${suffix}.mcap)
    add_test(NAME io.make_fixture_dataset${suffix} COMMAND make_fixture_dataset ${fixture} 300 ${compression})
    set_tests_properties(io.make_fixture_dataset${suffix} PROPERTIES FIXTURES_SETUP io_fixture_dataset${suffix})
    add_test(NAME io.independent_reader_opens_dataset${suffix}
             COMMAND ${NODE_EXECUTABLE} ${WB_NODE_TESTS_DIR}/read_dataset.mjs ${fixture} ${compression})
    set_tests_properties(io.independent_reader_opens_dataset${suffix} PROPERTIES
                         FIXTURES_REQUIRED io_fixture_dataset${suffix} LABELS integration)
  endforeach()
endif()

# Independent check of the map format: PCL's own PCD reader, in a program of
# its own so that PCL's heavy headers stay in one translation unit.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
wb_add_test_program(io_pcl_tests SOURCES pcd_opens_in_pcl_test.cc LIBS wb_io ${PCL_LIBRARIES})
target_include_directories(io_pcl_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
