cmake_minimum_required(VERSION 3.20)
project(xquad VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(benchmark REQUIRED)

# Debian's BulletConfig-float64.cmake is broken; pkg-config carries BT_USE_DOUBLE_PRECISION
# together with the -float64 libraries, so the two can never be mixed.
pkg_check_modules(BULLET64 REQUIRED IMPORTED_TARGET bullet-float64)
add_library(bullet_float64 INTERFACE)
target_link_libraries(bullet_float64 INTERFACE PkgConfig::BULLET64)

set(XQUAD_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/xquad/version.h @ONLY)

# Core library: model, plant, control, scenario, simulation, metrics, io, studies. No command line here.
add_library(xquad_core
  # the airframe and its allocation
  src/model/airframe.cpp
  src/model/attitude.cpp
  src/model/mixer.cpp
  # three plants behind one interface; only bullet_plant.cpp sees Bullet
  src/plant/rotor_wrench.cpp
  src/plant/bullet_plant.cpp
  src/plant/rigid_plant.cpp
  src/plant/paper_plant.cpp
  src/plant/make_plant.cpp
  src/plant/bullet_bare.cpp  # the least a Bullet step costs, for `xquad bench`
  # control: PD, AFC, the controller that combines them
  src/control/pd.cpp
  src/control/afc.cpp
  src/control/controller.cpp
  src/disturbance/disturbance.cpp
  # scenarios from YAML
  src/scenario/yaml_tree.cpp
  src/scenario/suggest.cpp
  src/scenario/scenario.cpp
  # the step loop and what is measured of it
  src/sim/simulation.cpp
  src/sim/parallel_for.cpp
  src/metrics/metrics.cpp
  # outputs
  src/io/csv.cpp
  src/io/summary.cpp
  src/io/output_dir.cpp
  src/io/text_file.cpp
  src/io/progress.cpp
  src/io/gnuplot.cpp
  # studies built on runs
  src/validate/validate.cpp
  src/paper/paper_reproduction.cpp
  src/paper/paper_figures.cpp
  src/sweep/sweep_file.cpp
  src/sweep/sweep.cpp
  src/analysis/floquet.cpp  # Floquet multipliers of the pitch-yaw loop about a periodic roll
)
target_include_directories(xquad_core PUBLIC src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(xquad_core PRIVATE XQUAD_MODELS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/models"
                                              XQUAD_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
target_compile_options(xquad_core PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad_core
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE bullet_float64 Threads::Threads)

# The commands (argument structs in, exit codes out), then the thin executable that parses the command line.
add_library(xquad_cli
  src/cli/run_command.cpp
  src/cli/validate_command.cpp
  src/cli/paper_command.cpp
  src/cli/sweep_command.cpp
)
target_compile_options(xquad_cli PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad_cli PUBLIC xquad_core)

# `xquad bench`: Google Benchmark measures the step loop on each plant and a bare Bullet step.
add_library(xquad_bench bench/bench.cpp)
target_include_directories(xquad_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(xquad_bench PRIVATE XQUAD_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios"
                                               XQUAD_BUILD_TYPE="$<CONFIG>")
target_compile_options(xquad_bench PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad_bench PUBLIC xquad_core PRIVATE benchmark::benchmark)

# `xquad render`: off-screen OpenGL (OSMesa) frames of logged states, PNG (libpng), H.264 through ffmpeg.
# Only the executable links it; the core library knows nothing of it.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
add_library(xquad_render
  render/renderer.cpp     # the OSMesa context and the drawing of one pose
  render/png.cpp          # PNG files
  render/ffmpeg_pipe.cpp  # raw RGB frames to ffmpeg
  render/render_run.cpp   # a run's log to frame times, video.mp4 and frames/
)
target_include_directories(xquad_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(xquad_render PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad_render PUBLIC xquad_core PRIVATE PkgConfig::OSMESA PNG::PNG)

add_executable(xquad src/cli/main.cpp src/cli/render_command.cpp)
target_compile_options(xquad PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad PRIVATE xquad_cli xquad_bench xquad_render CLI11::CLI11)

option(XQUAD_BUILD_TESTS "Build the GoogleTest suite" ON)
if(XQUAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
