find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vsl_tests ${test_srcs})
# The compressed-geometry tests encode with the libraries the loader decodes with.
target_link_libraries(vsl_tests PRIVATE vsl_app GTest::gtest GTest::gtest_main vsl_draco
  meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json)
target_include_directories(vsl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vsl_tests PRIVATE
  VSL_BINARY="$<TARGET_FILE:vsl>"
  VSL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  VSL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(vsl_tests vsl)

# Every test runs under the Khronos validation layer, synchronization
# validation included; the context counts its messages and the tests fail on
# any. (The sanitizer build uses core validation only, to keep CI short: the
# main build has covered synchronization.)
set(VSL_TEST_VALIDATION sync CACHE STRING "VSL_VALIDATION for the tests: 1 (core) or sync")
gtest_discover_tests(vsl_tests
  DISCOVERY_TIMEOUT 60
  TEST_FILTER "-BudgetCli.*"
  PROPERTIES ENVIRONMENT "VSL_VALIDATION=${VSL_TEST_VALIDATION}")
# --budget's tests compare runs given equal wall time: alone on the machine,
# so that another test's load does not decide them.
gtest_discover_tests(vsl_tests
  DISCOVERY_TIMEOUT 60
  TEST_FILTER "BudgetCli.*"
  PROPERTIES ENVIRONMENT "VSL_VALIDATION=${VSL_TEST_VALIDATION}" RUN_SERIAL TRUE)
# tools/farm.py on a local Dask cluster (a scheduler and two workers on
# 127.0.0.1): tiles and pass ranges merged, a worker killed mid-part.
add_test(NAME Farm.LocalClusterTilesPassesAndAKilledWorker
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/farm/farm_test.py --vsl $<TARGET_FILE:vsl>
          --farm ${CMAKE_SOURCE_DIR}/tools/farm.py)
set_tests_properties(Farm.LocalClusterTilesPassesAndAKilledWorker PROPERTIES
  ENVIRONMENT "VSL_VALIDATION=${VSL_TEST_VALIDATION}" TIMEOUT 300)
# A generated doc's hand-written part lives beside its generator.
add_test(NAME Docs.BenchNotesAreWhatTheGeneratorAppends
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs/bench_notes_test.py ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.BudgetCheckScalesTheSweepToTheRunsSpeed
  COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs/budget_eval_test.py ${CMAKE_SOURCE_DIR})
