# hairshade_engine: the exact model, SRBF math, Xu's approximation and the reference; no windowing.
add_library(hairshade_engine STATIC
  scattering/fiber_params.cpp
  scattering/marschner.cpp
  srbf/srbf.cpp
  srbf/fit.cpp
  approx/xu_tables.cpp
  approx/xu.cpp
  reference/convolution.cpp
  scene/params_json.cpp
  gpu/shader_source.cpp
  gpu/gl_context.cpp
  gpu/egl_context.cpp
  gpu/osmesa_context.cpp
  io/atomic_file.cpp
  image/image.cpp
  image/env_map.cpp
  gpu/gl_program.cpp
  gpu/gl_buffers.cpp
  gpu/gl_textures.cpp
  gpu/gl_framebuffers.cpp
  gpu/gl_readback.cpp
  gpu/gl_driver.cpp
  gpu/pass_timer.cpp
  hair/strands.cpp
  hair/procedural.cpp
  hair/density_volume.cpp
  hair/transmittance.cpp
  hair/hair_file.cpp
  render/environment.cpp
  srbf/fit_cache.cpp
  render/camera.cpp
  render/hair_renderer.cpp
  render/frame_checks.cpp
  render/frame_context.cpp
  render/frame_targets.cpp
  render/hair_buffers.cpp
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
  render/cpu_shading.cpp
  render/scene_upload.cpp
  render/choose_lights.cpp
  render/self_shadowing.cpp
  scene/scene.cpp
)
target_include_directories(hairshade_engine PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/glsl)
target_link_libraries(hairshade_engine PUBLIC glm::glm nlohmann_json::nlohmann_json Boost::headers Threads::Threads
  hairshade_glad PkgConfig::OIIO OpenGL::EGL PkgConfig::OSMESA Ceres::ceres ${CMAKE_DL_LIBS})
target_compile_definitions(hairshade_engine PUBLIC HAIRSHADE_GLSL_DIR="${PROJECT_SOURCE_DIR}/glsl"
  HAIRSHADE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
