# One test program per module; each test registered with ctest by name.
function(wb_add_test_program name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(physics)
add_subdirectory(whisker_model)
add_subdirectory(robot_model)
add_subdirectory(replay)
add_subdirectory(golden)
add_subdirectory(cli)
