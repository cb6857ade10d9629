cmake_minimum_required(VERSION 3.22)
project(tovsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TOV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOV_BUILD_BENCHMARKS "Build the tovsim_bench target" ON)
option(TOV_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang): everything with ASan and UBSan" OFF)

if(TOV_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(TOV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)

# Paths baked into the binaries so that tests find the models and references from any directory.
set(TOV_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

# ---- core: SE(3), chain kinematics, IK, paths, TOV + gradient. Eigen only. ----
add_library(tov_core STATIC
  core/se3.cpp
  core/chain.cpp
  core/ik.cpp
  core/object_path.cpp
  core/tov.cpp
  core/master_device.cpp
  core/haptic_cue.cpp
  core/grasp_admissibility.cpp
  core/grasp_optimizer.cpp
)
target_include_directories(tov_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tov_core PUBLIC Eigen3::Eigen)

# ---- operators: virtual people at the master (core only, no MuJoCo). ----
add_library(tov_operators STATIC
  operators/human_operator.cpp
)
target_link_libraries(tov_operators PUBLIC tov_core)

# ---- sim: MuJoCo adapter, scenario loading, the commands. ----
add_library(tov_sim STATIC
  sim/mujoco_model.cpp
  sim/chain_from_mjcf.cpp
  sim/yaml_strict.cpp
  sim/scenario.cpp
  sim/tov_setup.cpp
  sim/tov_report.cpp
  sim/atomic_file.cpp
  sim/scene.cpp
  sim/slave_controller.cpp
  sim/execution.cpp
  sim/execution_setup.cpp
  sim/run_command.cpp
  sim/trial_render.cpp
  sim/haptic_loop.cpp
  sim/haptic_trial.cpp
  sim/haptic_batch.cpp
  sim/haptic_results.cpp
  sim/haptic_render.cpp
  sim/haptic_study.cpp
  sim/interrupt.cpp
  sim/commands.cpp
  sim/reproduce.cpp
  sim/grasp_search.cpp
  sim/search_commands.cpp
)
target_compile_definitions(tov_sim PRIVATE TOV_SOURCE_DIR="${TOV_SOURCE_DIR}")
find_package(Threads REQUIRED)
target_link_libraries(tov_sim PUBLIC Threads::Threads tov_core tov_operators tov_render mujoco::mujoco yaml-cpp nlohmann_json::nlohmann_json)

# ---- renders: off-screen rendering (OSMesa, no display), overlays, PNG, MP4 through ffmpeg. ----
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(tov_render STATIC
  renders/offscreen_context.cpp
  renders/camera.cpp
  renders/projection.cpp
  renders/overlays.cpp
  renders/atomic_output.cpp
  renders/image.cpp
  renders/video_writer.cpp
  renders/renderer.cpp
)
target_link_libraries(tov_render PUBLIC tov_core mujoco::mujoco
                                 PRIVATE PkgConfig::OSMESA PNG::PNG ${CMAKE_DL_LIBS})

add_executable(tovsim sim/main.cpp)
target_link_libraries(tovsim PRIVATE tov_sim CLI11::CLI11)

# ---- libFuzzer harnesses (scripts/fuzz.sh) ----
if(TOV_FUZZ)
  foreach(harness fuzz_scenario fuzz_pose fuzz_record)
    add_executable(${harness} fuzz/${harness}.cpp)
    target_compile_definitions(${harness} PRIVATE TOV_SOURCE_DIR="${TOV_SOURCE_DIR}")
    target_link_libraries(${harness} PRIVATE tov_sim)
    target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# ---- tests and benchmarks ----
include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
