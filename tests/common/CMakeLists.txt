wb_add_test_program(common_tests
  SOURCES fields_test.cc file_util_test.cc progress_test.cc random_test.cc record_spool_test.cc
  LIBS wb_common)
