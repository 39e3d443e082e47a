# The engine as link targets along its folders, each depending only on those below it (README, "How the
# code is laid out"; tests/unit/test_layering.cpp checks the includes against this order):
#   base   input_error.h, the include roots (engine/, glsl/)
#   math   scattering/ srbf/ approx/ reference/, glsl_mirror.h, lobes.h   -> base
#   assets io/ image/ hair/                                              -> math
#   fit    fit/ (Ceres)                                                  -> assets
#   pathtrace pathtrace/ (Embree 3: the CPU path tracer)                 -> assets
#   gpu    gpu/ (GL contexts, programs, resources)                       -> base
#   render render/                                                       -> gpu, fit
#   scene  scene/                                                        -> render
# No windowing (GLFW, ImGui) anywhere in the engine.

add_library(hairshade_base INTERFACE)
target_include_directories(hairshade_base INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/glsl)
target_link_libraries(hairshade_base INTERFACE glm::glm)

# math: the exact fibre model, SRBF math and lights, Xu's approximation and the reference convolution.
add_library(hairshade_math STATIC
  scattering/fiber_params.cpp
  scattering/marschner.cpp
  srbf/srbf.cpp
  srbf/srbf_lights.cpp
  approx/xu_tables.cpp
  approx/xu.cpp
  approx/xu_fit_tables.cpp
  approx/dual_scattering_tables.cpp
  approx/convolution_table.cpp
  reference/convolution.cpp
)
target_link_libraries(hairshade_math PUBLIC hairshade_base nlohmann_json::nlohmann_json Boost::headers
  Threads::Threads)

# assets: images and environment maps (OpenImageIO), hair files and styles, density and transmittance.
add_library(hairshade_assets STATIC
  io/atomic_file.cpp
  io/file_names.cpp
  image/image.cpp
  image/env_map.cpp
  image/env_sampling.cpp
  hair/strands.cpp
  hair/procedural.cpp
  hair/density_volume.cpp
  hair/transmittance.cpp
  hair/hair_file.cpp
  hair/head.cpp
  hair/head_obj.cpp
  hair/head_density.cpp
  hair/seating.cpp
  hair/children.cpp
  hair/variation.cpp
  hair/point_modifiers.cpp
  hair/melanin.cpp
)
target_link_libraries(hairshade_assets PUBLIC hairshade_math PkgConfig::OIIO tinyobjloader::tinyobjloader)

# fit: Gaussian SRBF lights fitted to an environment map (Ceres), and the fit cache.
add_library(hairshade_fit STATIC
  fit/fit.cpp
  fit/fit_cache.cpp
)
target_link_libraries(hairshade_fit PUBLIC hairshade_assets Ceres::ceres)

# pathtrace: the ground truth, a CPU path tracer over the real fibres (Embree 3 round curves) with the exact
# model, the environment map as its light; knows nothing of GL, the camera comes as a matrix.
add_library(hairshade_pathtrace STATIC
  pathtrace/fibre_sampling.cpp
  pathtrace/env_light.cpp
  pathtrace/ray_scene.cpp
  pathtrace/path_tracer.cpp
)
target_link_libraries(hairshade_pathtrace PUBLIC hairshade_assets PRIVATE embree)

# gpu: OpenGL 4.3 contexts (EGL, OSMesa), shader programs and GL resources; knows nothing of hair.
add_library(hairshade_gpu STATIC
  gpu/shader_source.cpp
  gpu/gl_context.cpp
  gpu/sanitizer_driver_pins.cpp
  gpu/egl_context.cpp
  gpu/osmesa_context.cpp
  gpu/gl_program.cpp
  gpu/gl_buffers.cpp
  gpu/gl_textures.cpp
  gpu/gl_framebuffers.cpp
  gpu/gl_readback.cpp
  gpu/gl_driver.cpp
  gpu/pass_timer.cpp
)
target_link_libraries(hairshade_gpu PUBLIC hairshade_base hairshade_glad OpenGL::EGL PkgConfig::OSMESA
  ${CMAKE_DL_LIBS})
target_compile_definitions(hairshade_gpu PRIVATE HAIRSHADE_GLSL_DIR="${PROJECT_SOURCE_DIR}/glsl")

# render: the camera, the renderer and its passes, self-shadowing, and the light-count choice (it renders).
add_library(hairshade_render STATIC
  render/camera.cpp
  render/hair_renderer.cpp
  render/convolution_table_texture.cpp
  render/cpu_shading.cpp
  render/choose_lights.cpp
  render/self_shadowing.cpp
  render/setting_spec.cpp
  render/render_settings.cpp
  render/shadow_options.cpp
  render/frame_checks.cpp
  render/frame_context.cpp
  render/frame_targets.cpp
  render/hair_buffers.cpp
  render/head_buffers.cpp
  render/light_buffers.cpp
  render/fibre_block.cpp
  render/shading_textures.cpp
  render/shadow_textures.cpp
  render/gpu_scene.cpp
  render/passes/shading_methods.cpp
  render/passes/visibility_pass.cpp
  render/passes/deferred_shading_pass.cpp
  render/passes/background_pass.cpp
  render/passes/forward_shading_pass.cpp
  render/passes/display_pass.cpp
  render/passes/picking_pass.cpp
  render/passes/row_work_pass.cpp
  render/refinement_band.cpp
)
target_link_libraries(hairshade_render PUBLIC hairshade_gpu hairshade_fit)

# scene: scene files (JSON) with overrides, and handing a built scene to the renderer.
add_library(hairshade_scene STATIC
  scene/params_json.cpp
  scene/settings_json.cpp
  scene/scene.cpp
  scene/scene_upload.cpp
  scene/budget_settings.cpp
  scene/error_budget.cpp
)
target_link_libraries(hairshade_scene PUBLIC hairshade_render)
target_compile_definitions(hairshade_scene PRIVATE HAIRSHADE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# hairshade_engine: all of it, for the program and the tests.
add_library(hairshade_engine INTERFACE)
target_link_libraries(hairshade_engine INTERFACE hairshade_scene hairshade_pathtrace)
