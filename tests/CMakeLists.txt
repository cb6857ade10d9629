find_package(GTest REQUIRED)
include(GoogleTest)

set(TOV_TEST_DEFS TOV_SOURCE_DIR="${TOV_SOURCE_DIR}")

# Unit and integration tests of the core and the MuJoCo adapter.
add_executable(tov_tests
  test_se3.cpp
  test_object_path.cpp
  test_chain_mujoco.cpp
  test_ik.cpp
  test_tov_planar.cpp
  test_tov_gradient.cpp
  test_tov_feasibility.cpp
  test_scenario.cpp
  test_slave.cpp
  test_execution.cpp
  test_haptic.cpp
  test_grasp_admissibility.cpp
  test_operators.cpp
  test_haptic_trial.cpp
  test_scenarios_smoke.cpp
  test_haptic_loop.cpp
  test_render.cpp
  test_mujoco_errors.cpp
  test_grasp_optimizer.cpp
)
target_compile_definitions(tov_tests PRIVATE ${TOV_TEST_DEFS})
target_link_libraries(tov_tests PRIVATE tov_sim tov_render GTest::gtest GTest::gtest_main)
gtest_discover_tests(tov_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Allocation test in its own binary: it replaces the global operator new.
add_executable(tov_alloc_tests test_no_allocation.cpp)
target_compile_definitions(tov_alloc_tests PRIVATE ${TOV_TEST_DEFS})
target_link_libraries(tov_alloc_tests PRIVATE tov_sim GTest::gtest GTest::gtest_main)
gtest_discover_tests(tov_alloc_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The command line, run as a user would.
add_executable(tov_cli_tests test_cli.cpp test_cli_signals.cpp test_cli_disk_full.cpp)
target_compile_definitions(tov_cli_tests PRIVATE ${TOV_TEST_DEFS} TOVSIM_EXE="$<TARGET_FILE:tovsim>")
target_link_libraries(tov_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
add_dependencies(tov_cli_tests tovsim)
gtest_discover_tests(tov_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

if(TOV_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  find_package(orocos_kdl REQUIRED)
  add_executable(tovsim_bench bench_tov.cpp)
  target_compile_definitions(tovsim_bench PRIVATE ${TOV_TEST_DEFS})
  target_include_directories(tovsim_bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(tovsim_bench PRIVATE tov_sim benchmark::benchmark ${orocos_kdl_LIBRARIES})

  # Off-screen rendering: ms per 640x480 frame of the Viper model.
  add_executable(tov_render_bench bench_render.cpp)
  target_compile_definitions(tov_render_bench PRIVATE ${TOV_TEST_DEFS})
  target_link_libraries(tov_render_bench PRIVATE tov_sim tov_render benchmark::benchmark)
endif()
