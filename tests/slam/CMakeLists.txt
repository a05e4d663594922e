wb_add_test_program(slam_tests
  SOURCES
    estimator_parameters_test.cc
    external/external_estimator_test.cc
    external/external_protocol_test.cc
    core/core_estimator_test.cc
    core/core_options_test.cc
    core/heading_drift_tracker_test.cc
    core/keyframer_test.cc
    core/loop_candidates_test.cc
    core/loop_verifier_test.cc
    core/node_graph_test.cc
    core/place_gate_test.cc
    core/pose_graph_options_test.cc
    core/revisit_merger_test.cc
    core/scale_tracker_test.cc
    core/scan_builder_test.cc
    internal/heading_drift_test.cc
    internal/odometry_scale_test.cc
    internal/pose_graph_test.cc
    internal/registration_test.cc
    place_recognition/place_recognition_test.cc
    thesis/thesis_loop_target_test.cc
    thesis/thesis_options_test.cc
  LIBS wb_slam
  LONG "CoreEstimator.MergingRevisits*:CoreEstimator.TheGyroBiasTheLoopsMeasure*:CalibrateFromSpins.ACleanSpin*"
)

# The external estimator's tests talk to tests/slam/external/misbehaving_estimator.py,
# which needs only the standard library (scripts/deps.sh --tests installs python3).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
target_compile_definitions(slam_tests PRIVATE WB_TEST_PYTHON3="${Python3_EXECUTABLE}"
                           WB_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/external")
