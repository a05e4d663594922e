# The examples as a user runs them (docs/external_estimators.md).
if(NOT WB_PYTHON3_WITH_NUMPY)
  message(STATUS "examples.python_odometry_icp skipped: no python3 with numpy (Debian: apt-get install python3-numpy)")
  return()
endif()
add_test(NAME examples.python_odometry_icp_beats_odometry_on_the_circle_in_replay_and_runs_in_a_study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python_odometry_icp.sh $<TARGET_FILE:whiskerbench> ${WB_PYTHON3_WITH_NUMPY}
                 ${PROJECT_SOURCE_DIR}/examples/python_odometry_icp/estimator.py
                 ${CMAKE_BINARY_DIR}/tests/golden/circle_3loop_seed1.mcap ${CMAKE_CURRENT_BINARY_DIR}/python_odometry_icp)
set_tests_properties(examples.python_odometry_icp_beats_odometry_on_the_circle_in_replay_and_runs_in_a_study
                     PROPERTIES FIXTURES_REQUIRED golden_circle_3loop LABELS integration COST 500)
