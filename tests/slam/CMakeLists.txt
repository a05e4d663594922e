wb_add_test_program(slam_tests
  SOURCES
    estimator_parameters_test.cc
    core/core_estimator_test.cc
    internal/heading_drift_test.cc
    internal/odometry_scale_test.cc
    internal/pose_graph_test.cc
    internal/registration_test.cc
    place_recognition/place_recognition_test.cc
  LIBS wb_slam
)
