# The hairshade executable: subcommands over the engine, and the editor (GLFW + Dear ImGui, app/editor/).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# What the program's render command and the Python module (app/python) share: a built scene's GL frame and
# the path tracer's run of a scene (no windowing).
add_library(hairshade_scene_frames STATIC scene_frame.cpp pathtrace_scene.cpp)
target_include_directories(hairshade_scene_frames PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairshade_scene_frames PUBLIC hairshade_engine)
unset(CMAKE_POSITION_INDEPENDENT_CODE) # the libraries above are (for app/python), the program need not be

add_executable(hairshade
  main.cpp
  eval_command.cpp
  fit_env_command.cpp
  glfw_context.cpp
  render_command.cpp
  pathtrace_command.cpp
  edit_command.cpp
  editor/appearance.cpp
  editor/band_planner.cpp
  editor/brush.cpp
  editor/editor.cpp
  editor/budget_control.cpp
  editor/editor_frame.cpp
  editor/editor_progressive.cpp
  editor/editor_scene.cpp
  editor/editor_window.cpp
  editor/false_colour.cpp
  editor/hair_options.cpp
  editor/image_texture.cpp
  editor/imgui_session.cpp
  editor/orbit_controls.cpp
  editor/panel.cpp
  editor/presets.cpp
  editor/scene_parts.cpp
  editor/script.cpp
  editor/script_runner.cpp
  editor/viewport_input.cpp
  editor/window_capture.cpp
)
target_include_directories(hairshade PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairshade PRIVATE hairshade_scene_frames hairshade_engine CLI11::CLI11 glfw PkgConfig::IMGUI ${CMAKE_DL_LIBS})

if(HAIRSHADE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
