find_package(GTest REQUIRED)
include(GoogleTest)

# Where the tests find the repository, ../shared, the binary and a scratch folder
# (environment variables of the same names override them).
set(FLEETPLAY_TEST_DEFINITIONS
  FLEETPLAY_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  FLEETPLAY_TEST_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  FLEETPLAY_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/test-tmp")
if(FLEETPLAY_CORE_ONLY)
  list(APPEND FLEETPLAY_TEST_DEFINITIONS FLEETPLAY_TEST_BIN="")
else()
  list(APPEND FLEETPLAY_TEST_DEFINITIONS FLEETPLAY_TEST_BIN="$<TARGET_FILE:fleetplay>")
endif()
if(TARGET fleetplay-mpi)
  list(APPEND FLEETPLAY_TEST_DEFINITIONS FLEETPLAY_TEST_MPI_BIN="$<TARGET_FILE:fleetplay-mpi>")
else()
  list(APPEND FLEETPLAY_TEST_DEFINITIONS FLEETPLAY_TEST_MPI_BIN="")
endif()
set(FLEETPLAY_TEST_ENV "SUMO_HOME=/usr/share/sumo")

# What the compiler cannot check: the layers of src/, file sizes, the documents sources name.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Structure.LayersFileSizesAndReferences
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_structure.py ${CMAKE_SOURCE_DIR})
# The check fails on a repository that breaks a rule (a copy with a lower layer including a higher one).
add_test(NAME Structure.ACheckThatCanFail
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tools/check_structure.py --self-test)

# Planning-core tests: no SUMO, no torch, fast to start.
add_executable(core_tests
  test_support.cc
  graph_test.cc
  distance_columns_test.cc
  turn_graph_test.cc
  demand_test.cc
  planning_model_test.cc
  greedy_test.cc
  greedy_step_test.cc
  evaluation_test.cc
  config_test.cc
  rollout_test.cc
  baselines_test.cc
  cover_assignment_test.cc
  registry_test.cc
  eval_store_test.cc
  import_test.cc
  thread_pool_test.cc
  temporary_folder_test.cc
  adaptivity_test.cc
  sumo_files_test.cc
)
target_link_libraries(core_tests PRIVATE fleetplay_core GTest::gtest_main ZLIB::ZLIB)
target_compile_definitions(core_tests PRIVATE ${FLEETPLAY_TEST_DEFINITIONS})
gtest_discover_tests(core_tests PROPERTIES ENVIRONMENT "${FLEETPLAY_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# A binary of its own: it replaces the global operator new to count allocations.
add_executable(allocation_tests test_support.cc allocation_test.cc)
target_link_libraries(allocation_tests PRIVATE fleetplay_core GTest::gtest_main)
target_compile_definitions(allocation_tests PRIVATE ${FLEETPLAY_TEST_DEFINITIONS})
gtest_discover_tests(allocation_tests PROPERTIES ENVIRONMENT "${FLEETPLAY_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# The sanitizer build has no SUMO and no libtorch: the suites below need one or the other.
if(FLEETPLAY_CORE_ONLY)
  return()
endif()

# The command line as a user runs it: exit codes and messages on bad input.
add_executable(cli_tests test_support.cc cli_test.cc bad_input_test.cc)
target_link_libraries(cli_tests PRIVATE fleetplay_learn_core fleetplay_core GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE ${FLEETPLAY_TEST_DEFINITIONS})
add_dependencies(cli_tests fleetplay)
# A hang (an MPI run waiting forever, SUMO not answering) fails its test instead of the
# whole CI run: the slowest test takes about a minute.
gtest_discover_tests(cli_tests PROPERTIES ENVIRONMENT "${FLEETPLAY_TEST_ENV}" TIMEOUT 600 DISCOVERY_TIMEOUT 60)

# Real SUMO: a libsumo-linked binary (starts fast; libsumo allows one simulation per
# process, and gtest_discover_tests runs every test in a process of its own).
add_executable(sumo_tests test_support.cc sumo_test.cc every_policy_test.cc sumo_hazards_test.cc sumo_scenario_test.cc)
target_link_libraries(sumo_tests PRIVATE fleetplay_registry GTest::gtest_main)
target_compile_definitions(sumo_tests PRIVATE ${FLEETPLAY_TEST_DEFINITIONS})
gtest_discover_tests(sumo_tests PROPERTIES ENVIRONMENT "${FLEETPLAY_TEST_ENV}" DISCOVERY_TIMEOUT 60)

# The learned policies: libtorch-linked (training, the libtorch/Eigen agreement).
add_executable(learn_tests test_support.cc learn_test.cc city_gnn_test.cc)
target_link_libraries(learn_tests PRIVATE fleetplay_learn GTest::gtest_main)
target_compile_definitions(learn_tests PRIVATE ${FLEETPLAY_TEST_DEFINITIONS})
gtest_discover_tests(learn_tests PROPERTIES ENVIRONMENT "${FLEETPLAY_TEST_ENV}" DISCOVERY_TIMEOUT 60)
