wb_add_test_program(robot_model_tests
  SOURCES arena_clearance_test.cc kinematics_test.cc place_calibration_test.cc tracks_test.cc robot_physics_test.cc
          replay_run_test.cc simulation_test.cc whisker_configurations_test.cc
  LIBS wb_robot_model wb_replay OpenSSL::Crypto)
