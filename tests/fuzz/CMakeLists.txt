# libFuzzer targets, one per input format fleetplay reads (tools/sanitize_and_fuzz.sh runs
# them). Built with clang: -fsanitize=fuzzer on top of the build's sanitizers.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLEETPLAY_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(FLEETPLAY_FUZZ_TARGETS
  fuzz_sumo_net fuzz_scenario_config fuzz_cabspotting fuzz_trips_csv fuzz_demand_file
  fuzz_gnn_network fuzz_gnn_model fuzz_training_data)
foreach(target ${FLEETPLAY_FUZZ_TARGETS})
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE fleetplay_learn_core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${target} PRIVATE FLEETPLAY_FUZZ_SEEDS="${CMAKE_CURRENT_SOURCE_DIR}/seeds")
endforeach()
