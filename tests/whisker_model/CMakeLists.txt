wb_add_test_program(whisker_model_tests
  SOURCES ../common/broken_rule.cc hall_sensor_test.cc magnet_field_test.cc options_rules_test.cc sensor_faults_test.cc whisker_inverse_test.cc
  LIBS wb_whisker_model)
