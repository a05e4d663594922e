wb_add_test_program(replay_tests
  SOURCES cdr_test.cc dataset_reader_test.cc dataset_writer_test.cc file_util_test.cc mcap_writer_test.cc
          metrics_test.cc pcd_test.cc study_test.cc trajectory_test.cc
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

# Independent check of replay/metrics: write_metrics_fixture writes two TUM
# files and the C++ metrics of them; metrics_crosscheck.py recomputes every
# metric with numpy (own Umeyama, evo association) and fails on > 1e-9
# relative disagreement.
add_executable(write_metrics_fixture write_metrics_fixture.cc)
target_link_libraries(write_metrics_fixture PRIVATE wb_replay)

# The first python3 on PATH that can import numpy (a pyenv or venv python
# without it is skipped).
function(wb_python_has_numpy result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
find_program(WB_PYTHON3_WITH_NUMPY NAMES python3 VALIDATOR wb_python_has_numpy)
if(NOT WB_PYTHON3_WITH_NUMPY)
  message(STATUS "replay.metrics_crosscheck skipped: no python3 with numpy on PATH "
                 "(Debian: apt-get install python3-numpy; .ci/run installs it)")
else()
  set(metrics_fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/metrics_fixture)
  add_test(NAME replay.write_metrics_fixture COMMAND write_metrics_fixture ${metrics_fixture_dir})
  set_tests_properties(replay.write_metrics_fixture PROPERTIES FIXTURES_SETUP replay_metrics_fixture)
  add_test(NAME replay.metrics_crosscheck
           COMMAND ${WB_PYTHON3_WITH_NUMPY} ${CMAKE_CURRENT_SOURCE_DIR}/metrics_crosscheck.py
                   ${metrics_fixture_dir}/gt.tum ${metrics_fixture_dir}/est.tum
                   ${metrics_fixture_dir}/expected.json)
  set_tests_properties(replay.metrics_crosscheck PROPERTIES
                       FIXTURES_REQUIRED replay_metrics_fixture LABELS integration)
endif()

# Independent check of the map format: PCL's own PCD reader, in a program of
# its own so that PCL's heavy headers stay in one translation unit.
find_package(PCL 1.13 REQUIRED COMPONENTS common io)
wb_add_test_program(replay_pcl_tests SOURCES pcd_opens_in_pcl_test.cc LIBS wb_replay ${PCL_LIBRARIES})
target_include_directories(replay_pcl_tests SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
