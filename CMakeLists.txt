cmake_minimum_required(VERSION 3.22)
project(tovsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Position-independent code throughout: the Python module links the static layers into a shared
# library. -fno-semantic-interposition keeps the inlining within a library that -fPIE allows.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

option(TOV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOV_BUILD_BENCHMARKS "Build the tovsim_bench target" ON)
option(TOV_FUZZ "Also build the libFuzzer harnesses of fuzz/ (clang; implies TOV_SANITIZE)" OFF)
option(TOV_TSAN "Build with ThreadSanitizer (the multi-threaded tests; tests/tsan.supp)" OFF)

if(TOV_SANITIZE OR TOV_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(TOV_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
option(TOV_WERROR "Treat compiler warnings as errors (the presets turn it on; CI builds with it)" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(TOV_WERROR)
  add_compile_options(-Werror)
  if(TOV_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 under -fsanitize warns "may be used uninitialized" inside libstdc++'s std::regex
    # and std::function (a known false positive): kept as a warning, not an error.
    add_compile_options(-Wno-error=maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# Paths baked into the binaries so that tests find the models and references from any directory.
set(TOV_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# The layers (README "Architecture"): each a target that links only the layers below it.
# scripts/check_layers.sh fails on an #include that points upward.
#
#   app -> live -> study -> config, renders -> sim -> operators -> core

# ---- core: SE(3), chain kinematics and dynamics, IK, paths, TOV + gradient, atomic files. Eigen only. ----
add_library(tov_core STATIC
  core/se3.cpp
  core/chain.cpp
  core/ik.cpp
  core/joint_path.cpp
  core/joint_path_sensitivity.cpp
  core/inverse_dynamics.cpp
  core/object_path.cpp
  core/tov.cpp
  core/tov_cost.cpp
  core/tov_redundant.cpp
  core/master_device.cpp
  core/haptic_cue.cpp
  core/cue_law.cpp
  core/grasp_admissibility.cpp
  core/grasp_optimizer.cpp
  core/atomic_file.cpp
)
target_include_directories(tov_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tov_core PUBLIC Eigen3::Eigen)

# ---- operators: virtual people at the master (core only, no MuJoCo). ----
add_library(tov_operators STATIC
  operators/human_operator.cpp
  operators/operator_registry.cpp
)
target_link_libraries(tov_operators PUBLIC tov_core)

# ---- sim: the MuJoCo adapter, scene, slave controller, execution, haptic loop and trial. ----
add_library(tov_sim STATIC
  sim/mujoco_model.cpp
  sim/contact_pairs.cpp
  sim/chain_from_mjcf.cpp
  sim/scene.cpp
  sim/slave_controller.cpp
  sim/execution.cpp
  sim/torque_effort.cpp
  sim/effort_cost.cpp
  sim/force_cost.cpp
  sim/grasp_costs.cpp
  sim/haptic_loop.cpp
  sim/haptic_trial.cpp
  sim/haptic_trial_system.cpp
  sim/trial_loop.cpp
)
target_link_libraries(tov_sim PUBLIC tov_core tov_operators mujoco::mujoco)

# ---- config: strict YAML, the scenario schemas, the setups built from a scenario. ----
add_library(tov_config STATIC
  config/yaml_strict.cpp
  config/yaml_read_archive.cpp
  config/scenario.cpp
  config/key_list_archive.cpp
  config/tov_setup.cpp
  config/grasp_evaluator.cpp
  config/execution_setup.cpp
)
target_link_libraries(tov_config PUBLIC tov_sim yaml-cpp)

# ---- renders: off-screen rendering (OSMesa, no display), overlays, PNG, MP4 through ffmpeg,
# and the trial videos. ----
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(tov_render STATIC
  renders/offscreen_context.cpp
  renders/camera.cpp
  renders/projection.cpp
  renders/overlays.cpp
  renders/image.cpp
  renders/video_writer.cpp
  renders/renderer.cpp
  renders/trial_video.cpp
)
target_link_libraries(tov_render PUBLIC tov_sim
                                 PRIVATE PkgConfig::OSMESA PNG::PNG ${CMAKE_DL_LIBS})

# ---- study: batches (resume, shard, merge), records and tables, sweeps, the experiment
# registry and reproduce. ----
find_package(Threads REQUIRED)
add_library(tov_study STATIC
  study/interrupt.cpp
  study/tov_report.cpp
  study/execution_batch.cpp
  study/haptic_batch.cpp
  study/haptic_results.cpp
  study/haptic_study.cpp
  study/batch_folder.cpp
  study/latin_square.cpp
  study/study_schedule.cpp
  study/participant_folder.cpp
  study/grasp_search.cpp
  study/optimize_report.cpp
  study/placement_sweep.cpp
  study/key_sweep.cpp
  study/collect.cpp
  study/experiments.cpp
  study/experiment_paper.cpp
  study/experiment_intuitive.cpp
  study/experiment_execution.cpp
  study/experiment_planar.cpp
  study/experiment_exp1.cpp
  study/experiment_scene.cpp
  study/experiment_batches.cpp
  study/reproduce.cpp
  study/child_process.cpp
  study/data_folder.cpp
)
target_compile_definitions(tov_study PRIVATE TOV_SOURCE_DIR="${TOV_SOURCE_DIR}")  # study/data_folder.cpp
target_link_libraries(tov_study PUBLIC tov_config tov_render Threads::Threads nlohmann_json::nlohmann_json)

# ---- live: a person at a real master in real time (the UDP bridge, the session, the window). ----
# The window: GLFW (an X11 window without GL: frames come from OSMesa) and Xlib; the SpaceMouse
# through libspnav where it is installed.
find_package(glfw3 3.3 REQUIRED)
find_package(X11 REQUIRED)
find_path(SPNAV_INCLUDE_DIR spnav.h)
find_library(SPNAV_LIBRARY spnav)
add_library(tov_live STATIC
  live/live_protocol.cpp
  live/udp_bridge.cpp
  live/live_device.cpp
  live/input_devices.cpp
  live/live_session.cpp
  live/live_hooks.cpp
  live/live_window.cpp
)
target_link_libraries(tov_live PUBLIC tov_study PRIVATE glfw X11::X11)
if(SPNAV_INCLUDE_DIR AND SPNAV_LIBRARY)
  target_compile_definitions(tov_live PRIVATE TOV_HAVE_SPNAV)
  target_include_directories(tov_live PRIVATE ${SPNAV_INCLUDE_DIR})
  target_link_libraries(tov_live PRIVATE ${SPNAV_LIBRARY})
else()
  message(STATUS "libspnav not found: --device spacemouse will say so")
endif()

# ---- app: main and one file per command. ----
add_executable(tovsim
  app/main.cpp
  app/eval_command.cpp
  app/optimize_command.cpp
  app/sweep_command.cpp
  app/run_command.cpp
  app/merge_command.cpp
  app/collect_command.cpp
  app/keys_command.cpp
  app/reproduce_command.cpp
  app/live_command.cpp
)
target_link_libraries(tovsim PRIVATE tov_live CLI11::CLI11)
target_compile_definitions(tovsim PRIVATE TOV_VERSION="${PROJECT_VERSION}")

# ---- clients: the reference device client over the UDP protocol (and the bare deadline loop). ----
add_subdirectory(clients)

# ---- python: the module `tovsim` (pybind11): the package python/tovsim and its C++ part _tovsim,
# put together in <build>/python/tovsim. Built for Debian's python3 unless Python3_EXECUTABLE says
# another. ----
option(TOV_PYTHON "Build the Python module (pybind11-dev, python3-dev)" ON)
if(TOV_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  set(TOV_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/tovsim)
  pybind11_add_module(_tovsim NO_EXTRAS
    python/module.cpp
    python/py_scenario.cpp
    python/bind_scenario.cpp
    python/bind_trial.cpp
    python/bind_study.cpp
  )
  target_include_directories(_tovsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(_tovsim PRIVATE tov_study)
  set_target_properties(_tovsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TOV_PYTHON_PACKAGE_DIR}
                                           CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  file(GLOB TOV_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/tovsim/*.py)
  foreach(f ${TOV_PYTHON_SOURCES})
    get_filename_component(name ${f} NAME)
    configure_file(${f} ${TOV_PYTHON_PACKAGE_DIR}/${name} COPYONLY)
  endforeach()
  set(TOV_PYTHON_INSTALL_DIR "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
      CACHE STRING "where cmake --install puts the Python package, under the prefix")
  install(TARGETS _tovsim LIBRARY DESTINATION ${TOV_PYTHON_INSTALL_DIR}/tovsim)
  install(FILES ${TOV_PYTHON_SOURCES} DESTINATION ${TOV_PYTHON_INSTALL_DIR}/tovsim)
endif()

# ---- install: the program under <prefix>/bin, its data under <prefix>/share/tovsim ----
# (study/data_folder.hpp finds the data beside the installed program; scenarios name the models
# by relative paths, so the two folders stay siblings.)
include(GNUInstallDirs)
install(TARGETS tovsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenarios models DESTINATION ${CMAKE_INSTALL_DATADIR}/tovsim)
install(FILES renders/plot_figures.py renders/plot_cues.py renders/plot_effort.py renders/plot_sweep.py
              renders/compare_studies.py renders/plot_batch.py renders/plot_sensitivity.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tovsim/renders)
install(FILES scripts/live_client.py DESTINATION ${CMAKE_INSTALL_DATADIR}/tovsim/scripts)
install(FILES README.md LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tovsim)

# ---- libFuzzer harnesses (scripts/fuzz.sh) ----
if(TOV_FUZZ)
  # libFuzzer's coverage only where the fuzzed parsers live (the scenario and pose loader, the
  # batch records, the live packets): on the numeric libraries it would slow the unit tests of
  # the same build 2x. The unit tests get the sanitizer runtime's no-op coverage callbacks.
  foreach(lib tov_config tov_study tov_live)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
  endforeach()
  foreach(harness fuzz_scenario fuzz_pose fuzz_record fuzz_live_packet)
    add_executable(${harness} fuzz/${harness}.cpp)
    target_compile_definitions(${harness} PRIVATE TOV_SOURCE_DIR="${TOV_SOURCE_DIR}")
    target_link_libraries(${harness} PRIVATE tov_live)
    target_compile_options(${harness} PRIVATE -fsanitize=fuzzer-no-link)
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---- tests and benchmarks ----
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
