# The layering rule holds at configure time (cmake/layering.cmake): linking
# Bullet into an estimation-side library must stop the configure, naming the
# library and the path. Each test configures the project afresh with
# WB_LAYERING_PROBE, which adds wb_physics to that library.
foreach(library wb_slam wb_replay wb_io)
  set(probe_dir ${CMAKE_CURRENT_BINARY_DIR}/probe_${library})
  add_test(NAME layering.bullet_is_refused_in_${library}
           COMMAND ${CMAKE_COMMAND} -E env --unset=CMAKE_BUILD_PARALLEL_LEVEL
                   ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${probe_dir} -DWB_BUILD_TESTS=OFF
                   -DWB_BUILD_BENCH=OFF -DWB_LAYERING_PROBE=${library})
  set_tests_properties(layering.bullet_is_refused_in_${library} PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "layering: ${library} must not link Bullet")
endforeach()
