# libpng directly too: the PNG tests write grey, palette and 16-bit files that
# WritePng (RGBA8 only) cannot.
find_package(PNG REQUIRED)
wb_add_test_program(golden_tests
  SOURCES chart_test.cc curve_chart_test.cc image_compare_test.cc png_io_test.cc renderer_test.cc snapshot_test.cc
  LIBS wb_golden PNG::PNG)

# Golden cases (docs/golden.md): each track simulated once (1 loop, seed 1) and
# replayed per configuration; golden_check compares trajectory, RMSE and
# snapshot with golden/data/<track>_<config>/.
add_executable(golden_check golden_check.cc)
target_link_libraries(golden_check PRIVATE wb_replay wb_golden)
set(WB_GOLDEN_DATA ${PROJECT_SOURCE_DIR}/golden/data)
set(WB_GOLDEN_ESTIMATOR core)  # the SLAM the goldens guard
foreach(track line u_shape circle eight)
  add_test(NAME golden.simulate_${track}
           COMMAND $<TARGET_FILE:whiskerbench> simulate --track ${track} --loops 1 --seed 1 --quiet
                   -o ${CMAKE_CURRENT_BINARY_DIR}/${track}_1loop_seed1.mcap)
  set_tests_properties(golden.simulate_${track} PROPERTIES FIXTURES_SETUP golden_${track} LABELS golden)
endforeach()
function(wb_golden_case track config)
  set(name ${track}_${config})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME golden.${name}
           COMMAND golden_check ${name} ${CMAKE_CURRENT_BINARY_DIR}/${track}_1loop_seed1.mcap ${config}
                   ${WB_GOLDEN_ESTIMATOR} ${WB_GOLDEN_DATA}/${name} ${out} ${ARGN})
  set_tests_properties(golden.${name} PROPERTIES FIXTURES_REQUIRED golden_${track} LABELS golden
                       ATTACHED_FILES_ON_FAIL "${out}/actual.png;${out}/expected.png;${out}/diff.png")
endfunction()
wb_golden_case(line S2)
wb_golden_case(u_shape S2)
wb_golden_case(circle S2)
wb_golden_case(eight S2)
wb_golden_case(circle N3)
wb_golden_case(eight N3)
# The guards can fail: perturbed goldens must fail (a), (b) and (c) each.
add_test(NAME golden.guards_fail_on_perturbed_goldens
         COMMAND golden_check circle_S2 ${CMAKE_CURRENT_BINARY_DIR}/circle_1loop_seed1.mcap S2
                 ${WB_GOLDEN_ESTIMATOR} ${WB_GOLDEN_DATA}/circle_S2 ${CMAKE_CURRENT_BINARY_DIR}/guards --prove-guards)
set_tests_properties(golden.guards_fail_on_perturbed_goldens PROPERTIES FIXTURES_REQUIRED golden_circle
                     DEPENDS golden.circle_S2 LABELS golden)
