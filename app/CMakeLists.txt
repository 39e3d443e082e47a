# The hairshade executable: subcommands over the engine.
add_executable(hairshade
  main.cpp
  eval_command.cpp
  fit_env_command.cpp
  glfw_context.cpp
  render_command.cpp
)
target_link_libraries(hairshade PRIVATE hairshade_engine CLI11::CLI11 glfw)
