wb_add_test_program(replay_tests
  SOURCES cdr_test.cc dataset_writer_test.cc mcap_writer_test.cc
  LIBS wb_replay)

# Independent check: a synthetic dataset written by DatasetWriter must open in
# the npm MCAP/CDR readers (shared/reference/formats.md section 10).
add_executable(make_fixture_dataset make_fixture_dataset.cc)
target_link_libraries(make_fixture_dataset PRIVATE wb_replay)

get_filename_component(WB_NODE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../node ABSOLUTE)
find_program(NODE_EXECUTABLE node)
if(NOT NODE_EXECUTABLE)
  message(STATUS "replay.independent_reader_opens_dataset skipped: 'node' not found")
elseif(NOT EXISTS ${WB_NODE_TESTS_DIR}/node_modules)
  message(STATUS "replay.independent_reader_opens_dataset skipped: ${WB_NODE_TESTS_DIR}/node_modules "
                 "missing (run: npm ci --prefix tests/node)")
else()
  set(fixture ${CMAKE_CURRENT_BINARY_DIR}/fixture_dataset.mcap)
  add_test(NAME replay.make_fixture_dataset COMMAND make_fixture_dataset ${fixture})
  set_tests_properties(replay.make_fixture_dataset PROPERTIES FIXTURES_SETUP replay_fixture_dataset)
  add_test(NAME replay.independent_reader_opens_dataset
           COMMAND ${NODE_EXECUTABLE} ${WB_NODE_TESTS_DIR}/read_dataset.mjs ${fixture})
  set_tests_properties(replay.independent_reader_opens_dataset PROPERTIES
                       FIXTURES_REQUIRED replay_fixture_dataset LABELS integration)
endif()
