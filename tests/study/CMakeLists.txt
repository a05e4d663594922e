wb_add_test_program(study_tests
  SOURCES place_calibration_test.cc study_test.cc
  LIBS wb_study)
