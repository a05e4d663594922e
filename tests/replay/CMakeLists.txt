wb_add_test_program(replay_tests
  SOURCES ../common/broken_rule.cc contact_export_test.cc decoded_recording_test.cc metrics_options_test.cc
          metrics_test.cc replay_options_test.cc replay_run_test.cc rm3_bag_replay_test.cc run_outputs_test.cc
          run_result_test.cc run_scoring_test.cc sensor_front_end_test.cc trajectory_score_test.cc
  LIBS wb_replay wb_simulator
  LONG "Replay.ListsEveryAcceptedLoopClosureWithItsErrorAgainstTheTruth")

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
