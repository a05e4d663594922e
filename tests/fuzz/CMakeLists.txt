# Fuzz targets for every file and option the bench reads (docs/reliability.md).
# Always: each target replays its committed corpus under ctest (any compiler).
# With -DWB_FUZZ=ON (clang): libFuzzer binaries <target>_fuzzer as well.
set(dataset_libs wb_replay)
set(tum_libs wb_io)
set(pcd_libs wb_io)
set(png_libs wb_golden)
set(options_libs wb_slam wb_robot_model)
foreach(target dataset tum pcd png options)
  add_executable(${target}_corpus ${target}_fuzzer.cc corpus_main.cc)
  target_link_libraries(${target}_corpus PRIVATE ${${target}_libs})
  target_include_directories(${target}_corpus PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME fuzz.${target}_corpus_replays_without_a_crash
           COMMAND ${target}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz.${target}_corpus_replays_without_a_crash PROPERTIES LABELS unit)
  if(WB_FUZZ)
    add_executable(${target}_fuzzer ${target}_fuzzer.cc)
    target_link_libraries(${target}_fuzzer PRIVATE ${${target}_libs})
    target_include_directories(${target}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
