add_executable(simulation_bench simulation_bench.cc)
target_link_libraries(simulation_bench PRIVATE wb_simulator benchmark::benchmark)
add_executable(replay_bench replay_bench.cc)
target_link_libraries(replay_bench PRIVATE wb_replay wb_simulator benchmark::benchmark)
