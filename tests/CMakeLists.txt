find_package(GTest REQUIRED)
include(GoogleTest)

# Under the sanitizers, every test (and every xquad it starts) reads Mesa's one known leak from the suppressions
# file (-fno-sanitize-recover=all already stops at the first report).
if(XQUAD_SANITIZE)
  set(XQUAD_SANITIZER_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
  set(XQUAD_TEST_PROPERTIES PROPERTIES ENVIRONMENT "${XQUAD_SANITIZER_ENV}")
endif()

set(XQUAD_TESTS
  airframe_test
  mixer_test
  attitude_test
  waveform_test
  disturbances_test
  controller_registry_test
  reference_test
  bullet_plant_test
  contact_free_world_test
  pd_test
  metrics_test
  scenario_test
  scenario_variants_test
  simulation_test
  check_test
  csv_test
  output_dir_test
  journal_test
  rk4_test
  step_loop_alloc_test
  afc_test
  paper_reproduction_test
  sweep_test
  rigid_plant_test
  paper_plant_test
  validate_test
  yaml_tree_test
  decode_test
  rotor_wrench_test
  parallel_for_test
  summary_test
  gnuplot_test
  bench_test
  render_test
  render_module_test
  frame_sequence_test
  layout_test
  floquet_test
  dryden_test
  gust_test
  wind_test
  indi_controller_test
  pid_controller_test
  position_controller_test
  delay_test
  plant_scale_test
  yaml_bounds_test
  run_warnings_test
  payload_test
  slung_test
  run_log_test
  utf8_test
  hud_text_test
)
foreach(t ${XQUAD_TESTS})
  add_executable(${t} ${t}.cpp)
  target_compile_options(${t} PRIVATE ${XQUAD_WARNINGS})
  target_link_libraries(${t} PRIVATE xquad_core GTest::gtest_main)
  target_compile_definitions(${t} PRIVATE XQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60 ${XQUAD_TEST_PROPERTIES})
endforeach()
target_link_libraries(step_loop_alloc_test PRIVATE bullet_float64)  # to hook Bullet's allocator
target_link_libraries(contact_free_world_test PRIVATE bullet_float64)  # against the stock Bullet world
target_link_libraries(paper_reproduction_test PRIVATE xquad_cli)     # compares with `xquad run`'s RunCommand
target_link_libraries(bench_test PRIVATE xquad_bench xquad_render_api)  # MeasureBench, RunBench (render_fps draws)
target_link_libraries(render_test PRIVATE xquad_render)              # Renderer, PNG, frame timing
target_link_libraries(render_module_test PRIVATE xquad_render_api)   # the module as the binary opens it
# Both open the module; from build/tests/ it is in ../LIBDIR/xquad/, where an installed bin/xquad finds it.
add_dependencies(bench_test xquad_render_module)
add_dependencies(render_module_test xquad_render_module)
target_link_libraries(frame_sequence_test PRIVATE xquad_render)      # what a frame shows beside the airframe
target_link_libraries(utf8_test PRIVATE xquad_render)                # the HUD's UTF-8 decoder
target_link_libraries(hud_text_test PRIVATE xquad_render)            # the HUD's text for a logged row

# Golden outputs of the paper's runs, through the binary itself (tests/golden_test.cpp says how to refresh).
add_executable(golden_test golden_test.cpp)
target_compile_options(golden_test PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(golden_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(golden_test PRIVATE XQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}" XQUAD_BINARY="$<TARGET_FILE:xquad>")
add_dependencies(golden_test xquad)
gtest_discover_tests(golden_test DISCOVERY_TIMEOUT 60 ${XQUAD_TEST_PROPERTIES})

# Plug-ins: the example (built in-tree here; CI also builds it against the installed package) and broken ones.
add_library(example_lqr_plugin MODULE ${PROJECT_SOURCE_DIR}/examples/custom_controller/example_lqr.cpp)
target_link_libraries(example_lqr_plugin PRIVATE xquad_lib)
foreach(p no_entry wrong_abi duplicate)
  add_library(${p}_plugin MODULE plugins/${p}_plugin.cpp)
  target_link_libraries(${p}_plugin PRIVATE xquad_lib)
endforeach()
add_executable(plugin_test plugin_test.cpp)
target_compile_options(plugin_test PRIVATE ${XQUAD_WARNINGS})
target_link_libraries(plugin_test PRIVATE xquad_core GTest::gmock GTest::gtest_main)
target_compile_definitions(plugin_test PRIVATE XQUAD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  XQUAD_EXAMPLE_PLUGIN="$<TARGET_FILE:example_lqr_plugin>" XQUAD_NO_ENTRY_PLUGIN="$<TARGET_FILE:no_entry_plugin>"
  XQUAD_WRONG_ABI_PLUGIN="$<TARGET_FILE:wrong_abi_plugin>" XQUAD_DUPLICATE_PLUGIN="$<TARGET_FILE:duplicate_plugin>")
add_dependencies(plugin_test example_lqr_plugin no_entry_plugin wrong_abi_plugin duplicate_plugin)
gtest_discover_tests(plugin_test DISCOVERY_TIMEOUT 60 ${XQUAD_TEST_PROPERTIES})
# A render module of another version, refused by the binary (tests/render_cli.sh).
add_library(wrong_abi_render_module MODULE plugins/wrong_abi_render_module.cpp)
target_include_directories(wrong_abi_render_module PRIVATE ${CMAKE_BINARY_DIR}/include/render_api)
# A bad plug-in on the command line: exit 2, nothing written.
add_test(NAME cli.bad_plugin_exits_2_writes_nothing
  COMMAND sh -c "rm -rf \"$1\"; \"$0\" run --plugin \"$2\" --out \"$1\" -q; rc=$?; test $rc -eq 2 && test ! -e \"$1\""
          $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/bad_plugin_run $<TARGET_FILE:wrong_abi_plugin>)
# A data folder named by XQUAD_DATA_DIR that holds no models/ is an error, never passed over.
add_test(NAME cli.bad_data_dir_exits_2
  COMMAND sh -c "XQUAD_DATA_DIR=/nonexistent \"$0\" run --out \"$1\" -q 2>&1 | grep -q 'XQUAD_DATA_DIR: /nonexistent: no models/'"
          $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/bad_data_dir)
# The installed package: install into a temporary prefix, build the example against it alone, run its scenario
# with the installed binary from another folder.
add_test(NAME install.example_plugin_from_the_installed_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/install_test)
set_tests_properties(install.example_plugin_from_the_installed_package PROPERTIES TIMEOUT 600)

# The layers are enforced by the build: a control source that includes a plant header does not compile (the
# control layer's include roots do not hold plant/), while one that includes a model header does.
add_library(layering_against_the_grain EXCLUDE_FROM_ALL layering/control_includes_plant.cpp)
target_link_libraries(layering_against_the_grain PRIVATE xquad_control)
add_library(layering_with_the_grain EXCLUDE_FROM_ALL layering/control_includes_model.cpp)
target_link_libraries(layering_with_the_grain PRIVATE xquad_control)
add_test(NAME build.include_against_the_grain_fails
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_against_the_grain)
# Passes only when the build fails for the right reason: the plant header is not found from control.
set_tests_properties(build.include_against_the_grain_fails PROPERTIES PASS_REGULAR_EXPRESSION "plant/plant.h: No such file")
add_test(NAME build.include_with_the_grain_builds
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_with_the_grain)
# The same for the renderer: render_api exposes two headers of render/, and the renderer's own stay out of reach.
add_library(layering_render_api_includes_renderer EXCLUDE_FROM_ALL layering/render_api_includes_renderer.cpp)
target_link_libraries(layering_render_api_includes_renderer PRIVATE xquad_render_api)
add_test(NAME build.renderer_header_out_of_reach_of_render_api
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_render_api_includes_renderer)
set_tests_properties(build.renderer_header_out_of_reach_of_render_api PROPERTIES
                     PASS_REGULAR_EXPRESSION "render/renderer.h: No such file")
# The render stack (OSMesa and the LLVM it loads, FreeType, fontconfig, libpng) is the render module's alone: the
# binary opens the module only to draw, so that no other command pays for loading it. The module must list them
# (else the pattern matches nothing and proves nothing), the binary and all it loads none.
add_test(NAME build.xquad_links_no_render_library
  COMMAND sh -c "stack='libOSMesa|libLLVM|libfreetype|libfontconfig|libpng'; test $(ldd \"$1\" | grep -Ec \"$stack\") -ge 5 || { echo \"the module lacks some of the render stack: $(ldd \"$1\")\"; exit 1; }; if ldd \"$0\" | grep -E \"$stack\"; then echo 'xquad loads the render stack at start'; exit 1; fi"
          $<TARGET_FILE:xquad> $<TARGET_FILE:xquad_render_module>)

# CLI smoke tests: the binary itself.
add_test(NAME cli.help COMMAND xquad --help)
# --help lists the exit codes, the environment's and the internal error's among them.
add_test(NAME cli.help_lists_exit_codes
  COMMAND sh -c "\"$0\" --help | tr '\\n' ' ' | grep -q '2 bad input.*70 an internal error.*74 the environment'" $<TARGET_FILE:xquad>)
# Bare `xquad`: every command on a line of its own, then exit 2 (a command is required).
add_test(NAME cli.bare_lists_the_commands
  COMMAND sh -c "out=$(\"$0\" 2>&1); test $? -eq 2 || exit 1; for c in run validate paper sweep merge bench render; do printf '%s\\n' \"$out\" | grep -Eq \"^  $c +[A-Z]\" || { echo \"no line for $c\"; exit 1; }; done" $<TARGET_FILE:xquad>)
# The repository stands alone: links in README.md and docs/ resolve; nothing refers to documents it lacks.
add_test(NAME docs.links_resolve_and_nothing_refers_outside
  COMMAND sh ${PROJECT_SOURCE_DIR}/scripts/check_docs.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.short_run COMMAND xquad run --set duration_s=0.1 --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_run -q)
# Bad input must exit exactly 2 (not crash, not 1).
add_test(NAME cli.unknown_key_exits_2
  COMMAND sh -c "\"$0\" run --set controller.rol.kp=1 --out \"$1\"; test $? -eq 2" $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/smoke_bad)
# `xquad bench --json` prints every documented key with a number (speed itself is never checked).
add_test(NAME cli.bench_json
  COMMAND sh -c "out=$(\"$0\" bench --json --min-time-s 0.01) || exit 1; for k in bullet_steps_per_s rigid_steps_per_s paper_steps_per_s bullet_logged_steps_per_s bare_bullet_steps_per_s bullet_vs_bare_ratio render_fps; do printf '%s' \"$out\" | grep -Eq \"\\\"$k\\\": [0-9]\" || { echo \"missing $k\"; exit 1; }; done" $<TARGET_FILE:xquad>)
# Cross-validation of the paper's sine case must pass.
add_test(NAME cli.validate_sine
  COMMAND xquad validate ${PROJECT_SOURCE_DIR}/scenarios/paper/sine.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/validate_sine -q)
# CLI behaviour: exit codes, nothing written on bad input, determinism, signals (tests/cli_smoke.sh).
foreach(check bad_input_writes_nothing bad_wind_writes_nothing failed_run_keeps_previous_results same_bytes_twice diverged_exits_3
              interrupt_exits_130 terminate_exits_143
              validate_exits_1_when_out_of_tolerance validate_bad_input_exits_2_writes_nothing plant_flag_wins_over_set
              payload_bad_input_writes_nothing slung_needs_bullet_and_free validate_slung_exits_2
              run_render_writes_video_and_frames write_failure_exits_74 internal_error_exits_70
              missing_ffmpeg_exits_74)
  add_test(NAME cli.${check}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_smoke.sh ${check} $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/cli_${check})
endforeach()
# Input limits (size, nesting, alias expansion) from outside: exit 2 naming the limit, nothing written.
foreach(check file_too_large nesting_too_deep billion_laughs sweep_billion_laughs name_too_long)
  add_test(NAME cli.input_bounds_${check}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/input_bounds.sh ${check} $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/bounds_${check})
endforeach()
# Result folders from outside: whole swaps under kills (named kill points and random moments), users' folders
# refused, environment errors (tests/result_folder_cli.sh); exit 77 is a skip.
foreach(check kill_points_leave_old_or_new kill_points_without_exchange_leave_old_or_new random_kills_leave_old_or_new render_kill_points_leave_old_or_new
              users_folder_is_refused enotdir_exits_74 read_only_folder_exits_74 sweep_resume_is_byte_identical
              sweep_killed_at_the_swap_resumes sweep_resume_from_another_folder_and_build
              sweep_resume_refuses_a_changed_sweep sweep_lock_refuses_a_second_sweep sweep_random_kills_then_resume)
  add_test(NAME folder.${check}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/result_folder_cli.sh ${check} $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/folder_${check})
  set_tests_properties(folder.${check} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# `xquad render` of a 1 s run: video.mp4 and the first PNG frame exist and are not empty.
add_test(NAME cli.render_smoke
  COMMAND sh -c "rm -rf \"$1\" && \"$0\" run --set duration_s=1 --out \"$1\" -q && \"$0\" render \"$1\" --fps 10 --width 160 --height 120 && test -s \"$1/video.mp4\" && test -s \"$1/frames/frame_00000.png\"" $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/render_smoke)

# A real Slurm (munged, slurmctld, slurmd for this machine, started and stopped by the test): a sweep sharded over
# an array job and merged after it equals the unsharded sweep. Skipped unless root with slurm-wlm and munge, except
# under CI=true, where it has to run.
add_test(NAME slurm.array_sweep_merges_to_the_unsharded_bytes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:xquad> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.array_sweep_merges_to_the_unsharded_bytes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# `xquad render`'s own errors and messages: --ghost, --camera, a missing font, progress and Ctrl-C; `xquad run
# --render` checking the font and ffmpeg before the run.
foreach(check ghost_bad_input_exits_2 bad_camera_exits_2 missing_font_exits_74 progress_and_interrupt
              run_render_checks_font_and_ffmpeg_first)
  add_test(NAME cli.render_${check}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli.sh ${check} $<TARGET_FILE:xquad> ${CMAKE_CURRENT_BINARY_DIR}/render_${check})
endforeach()
# A copy of the binary without the render module beside it, then with a library in its place that is not one
# (the no-entry plug-in), then with one of another version: exit 74 naming where it looked or the file.
add_test(NAME cli.render_module_missing_or_foreign_exits_74
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli.sh module_missing_or_foreign_exits_74 $<TARGET_FILE:xquad>
          ${CMAKE_CURRENT_BINARY_DIR}/render_module_missing $<TARGET_FILE:no_entry_plugin>
          $<TARGET_FILE:wrong_abi_render_module> ${CMAKE_INSTALL_LIBDIR})

# The tests added by add_test above get the sanitizer environment too (the discovered ones got it from PROPERTIES).
if(XQUAD_SANITIZE)
  get_property(XQUAD_CLI_TESTS DIRECTORY PROPERTY TESTS)
  set_tests_properties(${XQUAD_CLI_TESTS} PROPERTIES ENVIRONMENT "${XQUAD_SANITIZER_ENV}")
endif()
