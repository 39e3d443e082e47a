# One GoogleTest binary (unit + CLI tests) run by ctest, and the Google Benchmark programs.
find_package(GTest REQUIRED)

add_executable(hairshade_tests
  unit/test_special.cpp
  unit/test_gaussian.cpp
  unit/test_circular.cpp
  unit/test_srbf.cpp
  unit/test_srbf_fit.cpp
  unit/test_params.cpp
  unit/test_marschner.cpp
  unit/test_xu_tables.cpp
  unit/test_xu.cpp
  unit/test_reference.cpp
  unit/test_transmittance.cpp
  gpu/test_transmittance_gpu.cpp
  unit/test_glsl.cpp
  unit/test_display_and_scene.cpp
  unit/test_image.cpp
  unit/test_env_map.cpp
  unit/test_hair_file.cpp
  unit/test_hairstyles.cpp
  gpu/golden.cpp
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
  cli/test_eval_cli.cpp
  cli/test_render_cli.cpp
  cli/test_fit_env_cli.cpp
  cli/test_hair_cli.cpp
  cli/test_editor.cpp
)
target_link_libraries(hairshade_tests PRIVATE hairshade_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(hairshade_tests PRIVATE
  HAIRSHADE_BIN="$<TARGET_FILE:hairshade>"
  HAIRSHADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HAIRSHADE_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(hairshade_tests hairshade)

include(GoogleTest)
gtest_discover_tests(hairshade_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

if(HAIRSHADE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
