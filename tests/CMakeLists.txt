find_package(GTest REQUIRED)
include(GoogleTest)

set(TOV_TEST_DEFS TOV_SOURCE_DIR="${TOV_SOURCE_DIR}")

# One test binary per layer, each linking its layer (and, where a test reads a scenario file, the
# config layer that loads it).
function(tov_layer_tests name link)
  add_executable(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE ${TOV_TEST_DEFS})
  target_link_libraries(${name} PRIVATE ${link} GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

tov_layer_tests(tov_core_tests tov_core
  test_se3.cpp test_object_path.cpp test_haptic.cpp test_grasp_admissibility.cpp test_cue_law.cpp test_atomic_file.cpp)
tov_layer_tests(tov_operators_tests tov_operators test_operators.cpp)
tov_layer_tests(tov_sim_tests tov_sim
  test_chain_mujoco.cpp test_panda_chain.cpp test_tov_redundant.cpp test_ik.cpp test_tov_planar.cpp test_slave.cpp test_torque_effort.cpp
  test_joint_path.cpp test_inverse_dynamics.cpp test_contact_pairs.cpp)
tov_layer_tests(tov_config_tests tov_config
  test_scenario.cpp test_scenario_names.cpp test_scenario_files.cpp test_tov_gradient.cpp test_execution.cpp
  test_haptic_loop.cpp test_effort_gradient.cpp test_cue_law_trial.cpp test_cue_objective_loop.cpp test_force_cost.cpp)
tov_layer_tests(tov_render_tests tov_render test_render.cpp)
tov_layer_tests(tov_study_tests tov_study
  test_tov_feasibility.cpp test_haptic_trial.cpp test_scenarios_smoke.cpp test_mujoco_errors.cpp
  test_grasp_optimizer.cpp test_records.cpp test_effort_measured.cpp test_job_pool.cpp
  test_batch_folder.cpp test_haptic_trial_system.cpp test_experiments.cpp test_key_sweep.cpp test_study.cpp
  test_sweep_optimum.cpp)

tov_layer_tests(tov_live_tests tov_live test_live_protocol.cpp)
# The Panda (a 7-joint arm) through IK, the slave and the execution.
tov_layer_tests(tov_panda_tests tov_config test_panda_execution.cpp)

# Allocation test in its own binary: it replaces the global operator new.
tov_layer_tests(tov_alloc_tests tov_live test_no_allocation.cpp allocation_counter.cpp)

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
  target_link_libraries(tovsim_bench PRIVATE tov_study benchmark::benchmark ${orocos_kdl_LIBRARIES})

  # Off-screen rendering: ms per 640x480 frame of the Viper model.
  add_executable(tov_render_bench bench_render.cpp)
  target_compile_definitions(tov_render_bench PRIVATE ${TOV_TEST_DEFS})
  target_link_libraries(tov_render_bench PRIVATE tov_render benchmark::benchmark)
endif()

# The layers: no #include points upward, no include cycle; and the check fails on planted ones.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME layers.no_upward_includes COMMAND ${Python3_EXECUTABLE} ${TOV_SOURCE_DIR}/scripts/check_layers.py ${TOV_SOURCE_DIR})
add_test(NAME layers.planted_violations_fail COMMAND bash ${TOV_SOURCE_DIR}/tests/check_layers_planted.sh ${TOV_SOURCE_DIR})
set_tests_properties(layers.no_upward_includes layers.planted_violations_fail PROPERTIES LABELS lint)

# The code follows .clang-format.
add_test(NAME format.clang_format COMMAND bash ${TOV_SOURCE_DIR}/scripts/check_format.sh)
add_test(NAME Install.TheInstalledProgramFindsItsDataAndRunsFromAnywhere
         COMMAND bash ${TOV_SOURCE_DIR}/tests/check_install.sh ${CMAKE_BINARY_DIR} ${TOV_SOURCE_DIR})
set_tests_properties(Install.TheInstalledProgramFindsItsDataAndRunsFromAnywhere PROPERTIES LABELS cli)
# docs/keys.md is `tovsim keys --markdown`: regenerate it when a schema changes.
add_test(NAME Keys.DocsKeysMdIsTheProgramsOutput
         COMMAND bash -c "diff -u ${TOV_SOURCE_DIR}/docs/keys.md <($<TARGET_FILE:tovsim> keys --markdown) || { echo 'docs/keys.md is stale: tovsim keys --markdown > docs/keys.md'; exit 1; }")
set_tests_properties(Keys.DocsKeysMdIsTheProgramsOutput PROPERTIES LABELS cli)
add_test(NAME PlotBatch.GroupStatisticsAgreeWithTheBatchSummaries
         COMMAND bash ${TOV_SOURCE_DIR}/tests/check_plot_batch.sh $<TARGET_FILE:tovsim> ${TOV_SOURCE_DIR})
set_tests_properties(PlotBatch.GroupStatisticsAgreeWithTheBatchSummaries PROPERTIES LABELS cli)
add_test(NAME PlotSweep.NeededOptimaGiveTheFullSweepsIdentification
         COMMAND bash ${TOV_SOURCE_DIR}/tests/check_plot_sweep.sh $<TARGET_FILE:tovsim> ${TOV_SOURCE_DIR})
set_tests_properties(PlotSweep.NeededOptimaGiveTheFullSweepsIdentification PROPERTIES LABELS cli)
add_test(NAME PlotSensitivity.ReductionsAndTheReproducingPointsOfAKnownTable
         COMMAND /usr/bin/python3 ${TOV_SOURCE_DIR}/tests/check_plot_sensitivity.py ${TOV_SOURCE_DIR})
set_tests_properties(PlotSensitivity.ReductionsAndTheReproducingPointsOfAKnownTable PROPERTIES LABELS cli)
add_test(NAME Readme.EveryTovsimCommandShownRunsAsShown
         COMMAND /usr/bin/python3 ${TOV_SOURCE_DIR}/tests/check_readme_commands.py ${TOV_SOURCE_DIR} $<TARGET_FILE:tovsim>)
set_tests_properties(Readme.EveryTovsimCommandShownRunsAsShown PROPERTIES LABELS cli)
set_tests_properties(format.clang_format PROPERTIES LABELS lint)

# `tovsim live` over UDP with the reference client (scripts/live_client.py), headless.
add_executable(tov_live_cli_tests test_cli_live.cpp test_cli_study.cpp)
target_compile_definitions(tov_live_cli_tests PRIVATE ${TOV_TEST_DEFS} TOVSIM_EXE="$<TARGET_FILE:tovsim>"
  TOVSIM_CLIENT_EXE="$<TARGET_FILE:tovsim-client>")
target_link_libraries(tov_live_cli_tests PRIVATE GTest::gtest GTest::gtest_main)
add_dependencies(tov_live_cli_tests tovsim tovsim-client)
# Serial: they run the loop on the wall clock at 1 kHz against a client on its own clock, and a
# stall from another test on the same 2 cores (a 108 ms one once tripped the watchdog mid-replay)
# moves the replayed grasp past its tolerance.
gtest_discover_tests(tov_live_cli_tests PROPERTIES LABELS cli RUN_SERIAL TRUE DISCOVERY_TIMEOUT 60)

# Under ThreadSanitizer: the reproducer of the llvmpipe fence race (tests/osmesa_fence_race.cpp),
# with no suppressions. With llvmpipe's rasterizer threads it reports a race that involves one of
# them ("llvmpipe-N"): the test passes while the installed Mesa has it (once it fails,
# renders/offscreen_context.cpp's workaround can go). With LP_NUM_THREADS=0, what tovsim sets, no
# report involves a rasterizer thread. What remains there, now and then, is a fence freed by the
# context that drops its last reference: ordered by Mesa's acquire-release reference count, which
# TSan cannot see in an uninstrumented library (tests/tsan.supp says more).
if(TOV_TSAN)
  add_executable(osmesa_fence_race osmesa_fence_race.cpp)
  target_link_libraries(osmesa_fence_race PRIVATE PkgConfig::OSMESA Threads::Threads)
  add_test(NAME threads.osmesa_fence_race_is_mesas COMMAND osmesa_fence_race 2 300 64)
  set_tests_properties(threads.osmesa_fence_race_is_mesas PROPERTIES
    ENVIRONMENT "TSAN_OPTIONS=exitcode=0;LP_NUM_THREADS=2"
    PASS_REGULAR_EXPRESSION "Thread T[0-9]+ 'llvmpipe-[0-9]+'"
    LABELS threads)
  add_test(NAME threads.osmesa_fence_race_gone_without_rasterizer_threads COMMAND osmesa_fence_race 2 300 64)
  set_tests_properties(threads.osmesa_fence_race_gone_without_rasterizer_threads PROPERTIES
    ENVIRONMENT "TSAN_OPTIONS=exitcode=0;LP_NUM_THREADS=0"
    FAIL_REGULAR_EXPRESSION "'llvmpipe-[0-9]+'"
    LABELS threads)
endif()

# The Python module (python/), by pytest (tests/python): a test per file, label python.
if(TOV_PYTHON)
  foreach(name evaluate errors optimize trial study examples)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${TOV_SOURCE_DIR}/tests/python/test_${name}.py)
    set_tests_properties(python.${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;TOV_SOURCE_DIR=${TOV_SOURCE_DIR};TOVSIM_EXE=$<TARGET_FILE:tovsim>;MPLBACKEND=Agg")
  endforeach()
endif()

# The reference device client (clients/): its simulated device, script and lockstep loop.
tov_layer_tests(tov_client_tests tov_client test_client.cpp allocation_counter.cpp)
