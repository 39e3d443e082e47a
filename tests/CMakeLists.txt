# The GoogleTest suite in four binaries, one a CTest label, so that a developer can run one group
# (`ctest -L unit`): unit (no GL), gpu (GL contexts on llvmpipe), cli (the hairshade program), editor
# (the editor window under Xvfb). Google Benchmark programs in bench/.
find_package(GTest REQUIRED)
include(GoogleTest)

# golden-image assertions, shared by the unit tests of the comparison and the GPU tests that use them
add_library(hairshade_test_support STATIC gpu/golden.cpp)
target_link_libraries(hairshade_test_support PUBLIC hairshade_assets GTest::gtest)
target_compile_definitions(hairshade_test_support PRIVATE
  HAIRSHADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAIRSHADE_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Each test's time limit: 300 s, longer in a sanitized build (the asan preset sets 1500).
set(HAIRSHADE_TEST_TIMEOUT 300 CACHE STRING "Time limit of each test, seconds")

function(hairshade_test_binary name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hairshade_engine hairshade_test_support GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HAIRSHADE_BIN="$<TARGET_FILE:hairshade>"
    HAIRSHADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HAIRSHADE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(${name} hairshade)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${HAIRSHADE_TEST_TIMEOUT} LABELS ${label})
endfunction()

hairshade_test_binary(hairshade_unit_tests unit
  unit/test_special.cpp
  unit/test_gaussian.cpp
  unit/test_circular.cpp
  unit/test_srbf.cpp
  unit/test_srbf_fit.cpp
  unit/test_params.cpp
  unit/test_marschner.cpp
  unit/test_xu_tables.cpp
  unit/test_xu.cpp
  unit/test_xu_fit_tables.cpp
  unit/test_xu_improved.cpp
  unit/test_baselines.cpp
  unit/test_dual_scattering.cpp
  unit/test_convolution_table.cpp
  unit/test_reference.cpp
  unit/test_transmittance.cpp
  unit/test_glsl.cpp
  unit/test_display_and_scene.cpp
  unit/test_settings_spec.cpp
  unit/test_image.cpp
  unit/test_env_map.cpp
  unit/test_hair_file.cpp
  unit/test_hairstyles.cpp
  unit/test_layering.cpp
  unit/test_progress.cpp
  unit/test_fibre_sampling.cpp
  unit/test_pathtrace.cpp
  unit/test_head.cpp
  unit/test_seating.cpp
  unit/test_children.cpp
  unit/test_hair_options.cpp
  unit/test_variation.cpp
  unit/test_band_planner.cpp
  unit/test_stability_sweep.cpp
  unit/test_stability_regions.cpp
  unit/test_extremes_sweep.cpp
  unit/test_fuzz_findings.cpp
  unit/test_point_modifiers.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/band_planner.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/hair_options.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/brush.cpp
)
target_include_directories(hairshade_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/editor)

hairshade_test_binary(hairshade_gpu_tests gpu
  gpu/test_transmittance_gpu.cpp
  gpu/test_contexts.cpp
  gpu/test_gl_program.cpp
  gpu/test_environment_lights.cpp
  gpu/test_loop_budget.cpp
  gpu/test_level_of_detail.cpp
  gpu/test_shadows.cpp
  gpu/test_gpu_matches_mirror.cpp
  gpu/test_golden.cpp
  gpu/test_backends_agree.cpp
  gpu/test_bindings.cpp
  gpu/test_frame_timing.cpp
  gpu/test_frame_reuse.cpp
  gpu/test_pathtrace_vs_reference.cpp
  gpu/test_head_gpu.cpp
  gpu/test_error_budget.cpp
)

hairshade_test_binary(hairshade_cli_tests cli
  cli/test_eval_cli.cpp
  cli/test_render_cli.cpp
  cli/test_fit_env_cli.cpp
  cli/test_hair_cli.cpp
  cli/test_pathtrace_cli.cpp
  faults/test_killed_writes.cpp
  cli/test_colour_cli.cpp
  cli/test_baseline_methods_cli.cpp
)

# a process that rewrites one file for ever, for the tests that kill writers mid-write
add_executable(hairshade_write_loop faults/write_loop.cpp)
target_link_libraries(hairshade_write_loop PRIVATE hairshade_engine)
add_dependencies(hairshade_cli_tests hairshade_write_loop)
target_compile_definitions(hairshade_cli_tests PRIVATE HAIRSHADE_WRITE_LOOP="$<TARGET_FILE:hairshade_write_loop>")

hairshade_test_binary(hairshade_editor_tests editor
  cli/test_editor.cpp
)

# a 30 s random editor session (scripts/editor_soak.sh; the report's runs are longer): the window answers, and
# memory and GL objects do not grow
add_test(NAME EditorSoak.ThirtySeconds COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/editor_soak.sh 0.5 --seed 7)
set_tests_properties(EditorSoak.ThirtySeconds PROPERTIES LABELS editor TIMEOUT ${HAIRSHADE_TEST_TIMEOUT}
  ENVIRONMENT "HAIRSHADE_BIN=$<TARGET_FILE:hairshade>")

# the fuzz targets (tests/fuzz), each replaying its committed corpus
add_subdirectory(fuzz)

# the Python module's tests (tests/python, pytest), when the module is built
if(HAIRSHADE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(HAIRSHADE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
