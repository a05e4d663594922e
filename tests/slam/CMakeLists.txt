wb_add_test_program(slam_tests
  SOURCES
    core_estimator_test.cc
    estimator_parameters_test.cc
    heading_drift_test.cc
    place_recognition_test.cc
    pose_graph_test.cc
    registration_test.cc
  LIBS wb_slam
)
