# libpng directly too: the PNG tests write grey, palette and 16-bit files that
# WritePng (RGBA8 only) cannot.
find_package(PNG REQUIRED)
wb_add_test_program(golden_tests
  SOURCES ../common/broken_rule.cc chart_test.cc curve_chart_test.cc image_compare_test.cc options_rules_test.cc png_io_test.cc renderer_test.cc snapshot_test.cc strip_chart_test.cc
  LIBS wb_golden PNG::PNG)

# Golden cases (docs/golden.md): each track simulated once (1 loop, seed 1) and
# replayed per configuration; golden_check compares trajectory, RMSE and
# snapshot with golden/data/<track>_<config>/.
add_executable(golden_check golden_check.cc)
target_link_libraries(golden_check PRIVATE wb_replay wb_golden)
set(WB_GOLDEN_DATA ${PROJECT_SOURCE_DIR}/golden/data)
set(WB_GOLDEN_ESTIMATOR core)  # the SLAM the goldens guard
function(wb_golden_recording track loops)
  add_test(NAME golden.simulate_${track}_${loops}loop
           COMMAND $<TARGET_FILE:whiskerbench> simulate --track ${track} --loops ${loops} --seed 1 --quiet
                   -o ${CMAKE_CURRENT_BINARY_DIR}/${track}_${loops}loop_seed1.mcap)
  set_tests_properties(golden.simulate_${track}_${loops}loop PROPERTIES FIXTURES_SETUP golden_${track}_${loops}loop
                       LABELS golden)
endfunction()
foreach(track line u_shape circle eight)
  wb_golden_recording(${track} 1)
endforeach()
# 3 loops: the estimate depends on accepted loop closures and merged revisits.
wb_golden_recording(circle 3)
wb_golden_recording(eight 3)
# wb_golden_case(track loops config [golden_check flags...]); the 1-loop cases keep their old names.
function(wb_golden_case track loops config)
  set(name ${track}_${config})
  if(NOT loops EQUAL 1)
    set(name ${track}_${config}_${loops}loops)
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${name})
  add_test(NAME golden.${name}
           COMMAND golden_check ${name} ${CMAKE_CURRENT_BINARY_DIR}/${track}_${loops}loop_seed1.mcap ${config}
                   ${WB_GOLDEN_ESTIMATOR} ${WB_GOLDEN_DATA}/${name} ${out} ${ARGN})
  set_tests_properties(golden.${name} PROPERTIES FIXTURES_REQUIRED golden_${track}_${loops}loop LABELS golden
                       ATTACHED_FILES_ON_FAIL "${out}/actual.png;${out}/expected.png;${out}/diff.png")
endfunction()
wb_golden_case(line 1 S2)
wb_golden_case(u_shape 1 S2)
wb_golden_case(circle 1 S2)
wb_golden_case(eight 1 S2)
wb_golden_case(circle 1 N3)
wb_golden_case(eight 1 N3)
# Seed 1 accepts 15 (circle) and 16 (eight) closures and merges about 150 revisits.
wb_golden_case(circle 3 S2 --min-closures 10 --min-merged 50)
wb_golden_case(eight 3 S2 --min-closures 10 --min-merged 50)
# The guards can fail: perturbed goldens must fail (a), (b) and (c) each.
add_test(NAME golden.guards_fail_on_perturbed_goldens
         COMMAND golden_check circle_S2 ${CMAKE_CURRENT_BINARY_DIR}/circle_1loop_seed1.mcap S2
                 ${WB_GOLDEN_ESTIMATOR} ${WB_GOLDEN_DATA}/circle_S2 ${CMAKE_CURRENT_BINARY_DIR}/guards --prove-guards)
set_tests_properties(golden.guards_fail_on_perturbed_goldens PROPERTIES FIXTURES_REQUIRED golden_circle_1loop
                     DEPENDS golden.circle_S2 LABELS golden)
# The closure requirement can fail: the 1-loop circle accepts no closure.
add_test(NAME golden.closure_requirement_fails_without_closures
         COMMAND golden_check circle_S2 ${CMAKE_CURRENT_BINARY_DIR}/circle_1loop_seed1.mcap S2
                 ${WB_GOLDEN_ESTIMATOR} ${WB_GOLDEN_DATA}/circle_S2 ${CMAKE_CURRENT_BINARY_DIR}/requirement
                 --min-closures 1)
set_tests_properties(golden.closure_requirement_fails_without_closures PROPERTIES
                     FIXTURES_REQUIRED golden_circle_1loop DEPENDS golden.circle_S2 LABELS golden
                     PASS_REGULAR_EXPRESSION "the run accepted 0 loop closures, the case needs at least 1")
