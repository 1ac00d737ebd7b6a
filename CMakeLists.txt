cmake_minimum_required(VERSION 3.20)
project(xquad VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The layers are compiled once into one shared library, libxquad.so: plug-ins link it, and so share its registries.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
include(GNUInstallDirs)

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

# Hardened builds, each in a build folder of its own (the README's "Sanitizers and fuzzing" says how to run them).
# XQUAD_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer over everything, the first report fatal, warnings
# as errors. XQUAD_FUZZ (clang only): the same sanitizers plus libFuzzer's coverage, and the fuzz targets.
option(XQUAD_SANITIZE "Build everything with -fsanitize=address,undefined, warnings as errors" OFF)
option(XQUAD_FUZZ "Build the libFuzzer targets of the parsers (clang++)" OFF)
if(XQUAD_SANITIZE OR XQUAD_FUZZ)
  set(XQUAD_SANITIZERS address,undefined)
  if(XQUAD_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
      message(FATAL_ERROR "XQUAD_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
    endif()
    set(XQUAD_SANITIZERS fuzzer-no-link,address,undefined)
  endif()
  # -O1 keeps ASan's stacks readable at a bearable speed; no frame pointer omitted, so leak stacks are whole;
  # -g1: line tables only (a report still names file:line), about a third less compile time than -g.
  add_compile_options(-fsanitize=${XQUAD_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
  list(APPEND XQUAD_WARNINGS -Werror)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 with -fsanitize=address reports -Wmaybe-uninitialized where the instrumentation hides the
    # initialisation from its flow analysis (false positives; the same code builds clean without ASan and
    # under clang's sanitizers, where it stays an error). It stays a warning here, every other one an error.
    list(APPEND XQUAD_WARNINGS -Wno-error=maybe-uninitialized)
  endif()
endif()

configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/xquad/version.h @ONLY)

# Layers. Each is one library whose headers are reachable only through its own include root
# (build/include/<layer>/<folder> -> src/<folder>), so a header of a layer not linked as a dependency is not
# found: an #include against the grain fails to compile. The README's layout table lists the same edges.
# HEADERS: single headers of a folder that another layer owns, reachable as <folder>/<file>, nothing else of it.
# A layer is an OBJECT library: its objects go into libxquad.so (core layers), the executable (cli, bench,
# render_api) or the render module (render), never into two places at once.
function(xquad_layer name)
  cmake_parse_arguments(L "" "" "FOLDERS;HEADERS;SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(xquad_${name} OBJECT ${L_SOURCES})
  set(root ${CMAKE_CURRENT_BINARY_DIR}/include/${name})
  foreach(folder ${L_FOLDERS})
    get_filename_component(leaf ${folder} NAME)
    file(MAKE_DIRECTORY ${root})
    if(NOT EXISTS ${root}/${leaf})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${root}/${leaf} SYMBOLIC)
    endif()
  endforeach()
  foreach(header ${L_HEADERS})
    get_filename_component(folder ${header} DIRECTORY)
    get_filename_component(leaf ${folder} NAME)
    get_filename_component(file ${header} NAME)
    file(MAKE_DIRECTORY ${root}/${leaf})
    if(NOT EXISTS ${root}/${leaf}/${file})
      file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${header} ${root}/${leaf}/${file} SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(xquad_${name} PUBLIC $<BUILD_INTERFACE:${root}>)
  target_compile_options(xquad_${name} PRIVATE ${XQUAD_WARNINGS})
  target_link_libraries(xquad_${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
endfunction()

# config: the YAML tree with sources, located errors, invariant checks, struct decoding.
xquad_layer(config FOLDERS src/config
            SOURCES src/config/yaml_tree.cpp src/config/yaml_bounds.cpp src/config/suggest.cpp src/config/data_dir.cpp
                    src/config/shared_library.cpp
            PUBLIC yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
target_include_directories(xquad_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
# model: the airframe and its rotors, attitude, allocation and mixer, the loads of a step.
xquad_layer(model FOLDERS src/model
            SOURCES src/model/airframe.cpp src/model/attitude.cpp src/model/mixer.cpp src/model/loads.cpp
                    src/model/aero.cpp src/model/mass_properties.cpp
            PUBLIC Eigen3::Eigen PRIVATE xquad_config)
# plant: three models of the rigid airframe behind one interface; only this layer sees Bullet.
xquad_layer(plant FOLDERS src/plant
            SOURCES src/plant/rotor_wrench.cpp src/plant/bullet_plant.cpp src/plant/rigid_plant.cpp
                    src/plant/paper_plant.cpp src/plant/make_plant.cpp
                    src/plant/bullet_bare.cpp  # the least a Bullet step costs, for `xquad bench`
            PUBLIC xquad_model PRIVATE xquad_config bullet_float64)
# control: the controller interface and registry, one file per controller, the reference.
xquad_layer(control FOLDERS src/control
            SOURCES src/control/pd.cpp src/control/afc.cpp src/control/reference.cpp
                    src/control/controller_registry.cpp src/control/pd_controller.cpp
                    src/control/pd_afc_controller.cpp src/control/paper_afc_controller.cpp
                    src/control/torque_afc_controller.cpp src/control/indi_controller.cpp
                    src/control/pid_controller.cpp src/control/position_controller.cpp
            PUBLIC xquad_model xquad_config)
# disturbance: the load-source interface and registry, one file per type.
xquad_layer(disturbance FOLDERS src/disturbance
            SOURCES src/disturbance/waveform.cpp src/disturbance/point_force.cpp src/disturbance/torque.cpp
                    src/disturbance/dryden.cpp src/disturbance/gust.cpp src/disturbance/wind.cpp
                    src/disturbance/payload.cpp src/disturbance/slung.cpp
                    src/disturbance/disturbance_registry.cpp
            PUBLIC xquad_model xquad_config)
# scenario: a whole run's config from YAML and --set, decoded through the registries.
xquad_layer(scenario FOLDERS src/scenario
            SOURCES src/scenario/scenario.cpp src/scenario/scenario_steps.cpp src/scenario/scenario_variants.cpp
                    src/scenario/plugin.cpp
            PUBLIC xquad_config xquad_model xquad_plant xquad_control xquad_disturbance)
# metrics: error metrics computed as a run goes.
xquad_layer(metrics FOLDERS src/metrics SOURCES src/metrics/metrics.cpp PRIVATE xquad_config)
# sim: the step loop as a pipeline (sense, control, actuate, disturb, step, check, record); runs in parallel.
xquad_layer(sim FOLDERS src/sim
            SOURCES src/sim/sense.cpp src/sim/actuate.cpp src/sim/delay.cpp src/sim/disturb.cpp src/sim/check.cpp src/sim/record.cpp
                    src/sim/simulation.cpp src/sim/parallel_for.cpp src/sim/run_warnings.cpp
            PUBLIC xquad_scenario xquad_metrics PRIVATE xquad_config Threads::Threads)
# io: result files (CSV, JSON, folders swapped in whole), a run read back (for render), progress, gnuplot.
xquad_layer(io FOLDERS src/io
            SOURCES src/io/csv.cpp src/io/summary.cpp src/io/output_dir.cpp src/io/result_folder.cpp src/io/kill_point.cpp
                    src/io/text_file.cpp src/io/run_log.cpp
                    src/io/progress.cpp src/io/gnuplot.cpp
            PUBLIC xquad_sim)
# studies built on runs: cross-validation, the paper's table and figures, sweeps.
xquad_layer(studies FOLDERS src/validate src/paper src/sweep
            SOURCES src/validate/validate.cpp src/paper/paper_reproduction.cpp src/paper/paper_figures.cpp
                    src/sweep/sweep_file.cpp src/sweep/sweep.cpp src/sweep/journal.cpp src/sweep/sweep_plot.cpp
            PUBLIC xquad_io)

# analysis: the Floquet stability analysis of the PD loop about the periodic roll of the sine case.
xquad_layer(analysis FOLDERS src/analysis SOURCES src/analysis/floquet.cpp PUBLIC xquad_scenario)

# libxquad.so: every layer below the command line. Its public headers keep their layer folders
# (#include "control/controller.h"); Bullet stays private.
set(XQUAD_CORE_LAYERS config model plant control disturbance scenario metrics sim io studies analysis)
add_library(xquad_lib SHARED)
set_target_properties(xquad_lib PROPERTIES OUTPUT_NAME xquad EXPORT_NAME xquad VERSION ${PROJECT_VERSION}
                                           SOVERSION ${PROJECT_VERSION_MAJOR})
foreach(layer ${XQUAD_CORE_LAYERS})
  target_sources(xquad_lib PRIVATE $<TARGET_OBJECTS:xquad_${layer}>)
  target_include_directories(xquad_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include/${layer}>)
endforeach()
target_include_directories(xquad_lib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/xquad>)
target_link_libraries(xquad_lib
  PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE bullet_float64 Threads::Threads ${CMAKE_DL_LIBS})
add_library(xquad::xquad ALIAS xquad_lib)

# Everything below the command line, for the tests and the benchmarks.
add_library(xquad_core INTERFACE)
target_link_libraries(xquad_core INTERFACE xquad_lib)

# The data the binary finds at run time (../share/xquad beside bin/, or share/xquad beside it in the build
# tree, or $XQUAD_DATA_DIR): the build tree gets the installed layout.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/share/xquad)
foreach(data models scenarios)
  if(NOT EXISTS ${CMAKE_CURRENT_BINARY_DIR}/share/xquad/${data})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${data} ${CMAKE_CURRENT_BINARY_DIR}/share/xquad/${data} SYMBOLIC)
  endif()
endforeach()

# The commands (argument structs in, exit codes out), then the thin executable that parses the command line.
xquad_layer(cli FOLDERS src/cli
            SOURCES src/cli/run_command.cpp src/cli/validate_command.cpp src/cli/paper_command.cpp
                    src/cli/sweep_command.cpp
            PUBLIC xquad_studies)

# `xquad bench`: Google Benchmark measures the step loop on each plant and a bare Bullet step; the render case
# draws through the render module.
xquad_layer(bench FOLDERS bench SOURCES bench/bench.cpp bench/bench_cases.cpp PUBLIC xquad_studies
            PRIVATE benchmark::benchmark xquad_render_api)
target_compile_definitions(xquad_bench PRIVATE XQUAD_BUILD_TYPE="$<CONFIG>")

# `xquad render`: off-screen OpenGL (OSMesa) frames of logged states, HUD text (FreeType, fontconfig), PNG
# (libpng), H.264 through ffmpeg. The layer is built into a module, xquad_render.so, that the binary opens only when
# it draws (render/render_module.h): OSMesa loads LLVM, and loading it cost every start of xquad about 0.06 s. The
# core library and the executable link none of it.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
xquad_layer(render FOLDERS render
            SOURCES render/renderer.cpp        # the OSMesa context and the 3-D drawing of a pose
                    render/gl_shapes.cpp       # boxes, tubes, spheres, arrows, discs; the colours
                    render/camera.cpp          # chase, fixed, top and side cameras
                    render/hud.cpp             # the HUD's bars, the error strip, the HUD's text
                    render/font_atlas.cpp      # DejaVu Sans through fontconfig, glyphs rasterised once (FreeType)
                    render/utf8.cpp            # UTF-8 decoding of the HUD's text
                    render/hud_text.cpp        # what the HUD's text says for a logged row
                    render/png.cpp             # PNG files
                    render/ffmpeg_pipe.cpp     # raw RGB frames to ffmpeg
                    render/frame_sequence.cpp  # frame times and what each frame shows beside the airframe
                    render/render_run.cpp      # a run's frames to video.mp4 and frames/
            PUBLIC xquad_io PRIVATE PkgConfig::OSMESA PNG::PNG PkgConfig::FREETYPE PkgConfig::FONTCONFIG)
# The module: the layer's objects and its one entry point, in LIBDIR/xquad/ of the build tree as of an installed one.
add_library(xquad_render_module MODULE render/render_module_entry.cpp)
target_compile_options(xquad_render_module PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad_render_module PRIVATE xquad_render xquad_lib)
set_target_properties(xquad_render_module PROPERTIES OUTPUT_NAME xquad_render PREFIX ""
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/xquad
                      INSTALL_RPATH "$ORIGIN/..")
# What the command line and the bench see of the renderer: its options, the module's table and the loader.
xquad_layer(render_api HEADERS render/render_options.h render/render_module.h SOURCES render/render_module.cpp
            PUBLIC xquad_io)
target_compile_definitions(xquad_render_api PRIVATE XQUAD_LIBDIR="${CMAKE_INSTALL_LIBDIR}")

add_executable(xquad src/cli/main.cpp src/cli/render_command.cpp)
target_compile_options(xquad PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(xquad PRIVATE xquad_cli xquad_bench xquad_render_api xquad_lib CLI11::CLI11)
add_dependencies(xquad xquad_render_module)  # opened at run time, not linked: built with the binary
# Installed, the binary finds libxquad.so in ../lib.
set_target_properties(xquad PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# `cmake --install BUILD --prefix P`: P/bin/xquad, P/lib/libxquad.so, P/lib/xquad/xquad_render.so,
# P/include/xquad/<layer>/*.h, P/share/xquad/{models,scenarios}, and the CMake package for find_package(xquad).
install(TARGETS xquad RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS xquad_lib EXPORT xquadTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS xquad_render_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/xquad)
foreach(folder config model plant control disturbance scenario metrics sim io validate paper sweep analysis)
  install(DIRECTORY src/${folder} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xquad FILES_MATCHING PATTERN "*.h"
          PATTERN "bullet_common.h" EXCLUDE)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/xquad/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/xquad/xquad)
install(DIRECTORY models scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/xquad)
include(CMakePackageConfigHelpers)
set(XQUAD_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/xquad)
install(EXPORT xquadTargets NAMESPACE xquad:: DESTINATION ${XQUAD_CMAKE_DIR})
configure_package_config_file(cmake/xquadConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/xquadConfig.cmake
                              INSTALL_DESTINATION ${XQUAD_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/xquadConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/xquadConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/xquadConfigVersion.cmake
        DESTINATION ${XQUAD_CMAKE_DIR})

# The fuzz targets and their replay tests (tests/fuzz/).
if(XQUAD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()

option(XQUAD_BUILD_TESTS "Build the GoogleTest suite" ON)
if(XQUAD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
