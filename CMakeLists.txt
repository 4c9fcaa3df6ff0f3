cmake_minimum_required(VERSION 3.20)
project(fleetplay VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(FLEETPLAY_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FLEETPLAY_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# The sanitizer/fuzz build (tools/sanitize_and_fuzz.sh): the planning core, the learned
# policies' Eigen half, their tests and the fuzz targets; no SUMO, no libtorch (neither is
# built with sanitizers, and libtorch would triple the build time).
option(FLEETPLAY_CORE_ONLY "build only the planning core, its tests and the fuzz targets" OFF)
set(FLEETPLAY_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined")
option(FLEETPLAY_FUZZ "build the libFuzzer targets in tests/fuzz/ (needs clang)" OFF)
option(FLEETPLAY_WERROR "treat compiler warnings in fleetplay's code as errors" ON)

find_package(Threads REQUIRED)
find_package(pugixml REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
if(NOT FLEETPLAY_CORE_ONLY)
  list(APPEND CMAKE_PREFIX_PATH /usr/share/sumo)
  find_package(SUMO CONFIG REQUIRED)
  find_package(Torch REQUIRED)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CBC REQUIRED IMPORTED_TARGET cbc)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(FLEETPLAY_WERROR)
  add_compile_options(-Werror)
endif()
if(FLEETPLAY_SANITIZE)
  # Stop at the first undefined behaviour instead of printing and going on: a test fails.
  add_compile_options(-fsanitize=${FLEETPLAY_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${FLEETPLAY_SANITIZE})
endif()
if(FLEETPLAY_FUZZ)
  # Coverage feedback from every library the fuzz targets call (the targets add the driver).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The planning core: graph, demand, model, policies, runners, config. No SUMO, no torch.
add_library(fleetplay_core STATIC
  src/graph/sumo_net.cc
  src/graph/strongly_connected.cc
  src/graph/turn_graph.cc
  src/graph/street_graph.cc
  src/graph/street_graph_paths.cc
  src/graph/distance_columns.cc
  src/graph/nearest_node_index.cc
  src/graph/projection.cc
  src/graph/map_import.cc
  src/demand/categorical.cc
  src/demand/demand_model.cc
  src/demand/cabspotting.cc
  src/demand/hourly_demand.cc
  src/demand/wasserstein.cc
  src/demand/recent_demand.cc
  src/demand/demand_switcher.cc
  src/demand/representative_demands.cc
  src/model/planning_model.cc
  src/policy/policy.cc
  src/policy/policy_params.cc
  src/policy/rollout_options.cc
  src/policy/truncation_cost.cc
  src/policy/significance_gate.cc
  src/policy/registry.cc
  src/policy/base_policy.cc
  src/policy/core_policies.cc
  src/policy/greedy.cc
  src/policy/greedy_step.cc
  src/policy/assignment_solver.cc
  src/policy/auction.cc
  src/policy/cover_assignment.cc
  src/policy/cover_targets.cc
  src/policy/lookahead_scenarios.cc
  src/policy/rollout.cc
  src/policy/rollout_tree.cc
  src/policy/milp.cc
  src/policy/oracle.cc
  src/policy/tss.cc
  src/util/thread_pool.cc
  src/util/data_dir.cc
  src/sumo_files/sumocfg.cc
  src/sumo_files/taxi_rides.cc
  src/demand/online_demand.cc
  src/scenario/scenario.cc
  src/scenario/build_scenario.cc
  src/run/episode.cc
  src/run/demand_schedule.cc
  src/run/world_registry.cc
  src/run/model_world.cc
  src/run/visited_state.cc
  src/run/run_episode.cc
  src/run/evaluation.cc
  src/run/results_writer.cc
  src/run/requests_writer.cc
  src/run/switches_writer.cc
  src/run/fleet_writer.cc
  src/run/hourly_report.cc
  src/run/eval_failures.cc
  src/run/eval_store.cc
  src/run/chart.cc
  src/run/gnuplot.cc
  src/run/report.cc
  src/run/ride_edges.cc
  src/run/replay.cc
  src/config/toml_table_reader.cc
  src/config/scenario_config.cc
  src/config/toml_overrides.cc
  src/config/sumocfg_scenario.cc
  src/util/progress.cc
  src/util/subprocess.cc
  src/util/interrupt.cc
  src/util/temporary_folder.cc
)
target_include_directories(fleetplay_core PUBLIC src)
set_source_files_properties(src/util/data_dir.cc PROPERTIES COMPILE_DEFINITIONS FLEETPLAY_DATA_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(fleetplay_core PUBLIC pugixml::pugixml tomlplusplus::tomlplusplus Threads::Threads ZLIB::ZLIB
  PRIVATE PkgConfig::CBC)

# The learned policies as they run: features, Eigen inference, model files, training data.
# No torch: the lookahead calls the networks from here.
add_library(fleetplay_learn_core STATIC
  src/learn/gnn_features.cc
  src/learn/city_features.cc
  src/learn/city_network.cc
  src/learn/city_samples.cc
  src/learn/gcn_adjacency.cc
  src/learn/gnn_network.cc
  src/learn/gnn_network_io.cc
  src/learn/nonzero_inputs.cc
  src/learn/gnn_model.cc
  src/learn/gnn_policy.cc
  src/learn/model_library.cc
  src/learn/switching_policy.cc
  src/learn/gnn_samples.cc
  src/learn/training_data.cc
)
target_include_directories(fleetplay_learn_core PUBLIC src)
target_link_libraries(fleetplay_learn_core PUBLIC fleetplay_core Eigen3::Eigen)
# The network forwards are the lookahead's hot path: let Eigen use the build machine's
# vector units (AVX2/FMA here). Only this library: elsewhere float contraction could change
# committed results.
option(FLEETPLAY_NATIVE_INFERENCE "compile the GNN inference for the build machine's CPU" ON)
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native FLEETPLAY_HAS_MARCH_NATIVE)
if(FLEETPLAY_NATIVE_INFERENCE AND FLEETPLAY_HAS_MARCH_NATIVE)
  target_compile_options(fleetplay_learn_core PRIVATE -march=native)
endif()
# GCC 12 warns inside its own AVX-512 intrinsics as Eigen inlines them (a false positive
# known upstream); nothing of ours is uninitialised there. For the whole library: every file
# of it that multiplies Eigen matrices meets it on an AVX-512 machine (city_network.cc did,
# with -Werror, when only gnn_network.cc was exempt).
target_compile_options(fleetplay_learn_core PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

if(NOT FLEETPLAY_CORE_ONLY)
# The only code that includes SUMO headers.
add_library(fleetplay_sumo STATIC
  src/sumo/sumo_version.cc
  src/sumo/libsumo_bridge.cc
  src/sumo/traci_bridge.cc
  src/sumo/make_bridge.cc
)
target_include_directories(fleetplay_sumo PUBLIC src)
target_link_libraries(fleetplay_sumo PUBLIC fleetplay_core SUMO::libsumocpp SUMO::libtracicpp)

# The co-simulation controller: the planning core driven by SUMO through the bridge.
add_library(fleetplay_cosim STATIC
  src/run/sumo_taxis.cc
  src/run/sumo_fleet_meter.cc
  src/run/sumo_session.cc
  src/run/sumo_world.cc
  src/run/sumo_scenario_world.cc
  src/run/sumo_world_info.cc
  src/run/sumo_launch.cc
  src/run/sumo_request.cc
)
target_include_directories(fleetplay_cosim PUBLIC src)
target_link_libraries(fleetplay_cosim PUBLIC fleetplay_core fleetplay_sumo)

# The only code that includes libtorch headers: training.
add_library(fleetplay_learn STATIC src/learn/torch_runtime.cc src/learn/gnn_training.cc src/learn/city_training.cc)
target_include_directories(fleetplay_learn PUBLIC src)
target_link_libraries(fleetplay_learn PUBLIC fleetplay_learn_core torch)

# Every policy and world of the program, assembled by explicit registration calls.
add_library(fleetplay_registry STATIC src/app/registries.cc)
target_include_directories(fleetplay_registry PUBLIC src)
target_link_libraries(fleetplay_registry PUBLIC fleetplay_cosim fleetplay_learn_core)

# The subcommands, for both programs.
add_library(fleetplay_app STATIC
  src/app/program.cc
  src/app/job_farm.cc
  src/app/farmed_episode.cc
  src/app/scenario_options.cc
  src/app/cmd_run.cc
  src/app/cmd_dispatch.cc
  src/app/cmd_reference.cc
  src/app/cmd_eval.cc
  src/app/eval_workers.cc
  src/app/cmd_graph.cc
  src/app/cmd_import.cc
  src/app/cmd_check_routes.cc
  src/app/cmd_gen_data.cc
  src/app/cmd_train.cc
  src/app/cmd_models.cc
  src/app/cmd_report.cc
  src/app/cmd_sweep.cc
)
target_link_libraries(fleetplay_app PUBLIC fleetplay_registry fleetplay_learn CLI11::CLI11)

add_executable(fleetplay src/app/main.cc)
target_link_libraries(fleetplay PRIVATE fleetplay_app)

# fleetplay-mpi: the same program under mpirun, its ranks sharing eval's episodes and
# gen-data's states (src/app/mpi_farm.cc). Built when Open MPI is installed; fleetplay itself
# never needs MPI.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_executable(fleetplay-mpi src/app/mpi_farm.cc)
  target_link_libraries(fleetplay-mpi PRIVATE fleetplay_app MPI::MPI_CXX)
endif()

endif()

if(FLEETPLAY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FLEETPLAY_BUILD_BENCHMARKS AND NOT FLEETPLAY_CORE_ONLY)
  add_subdirectory(bench)
endif()
if(FLEETPLAY_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
