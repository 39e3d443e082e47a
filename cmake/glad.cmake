# Generates the glad2 OpenGL 4.3 core loader at build time (DESIGN §2) as the static library hairshade_glad.
# Debian's python runs glad (python3-glad); --reproducible keeps it offline.
set(HAIRSHADE_GLAD_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter that has the glad module")
set(glad_dir ${CMAKE_BINARY_DIR}/glad)
set(glad_outputs ${glad_dir}/include/glad/gl.h ${glad_dir}/include/KHR/khrplatform.h ${glad_dir}/src/gl.c)
add_custom_command(
  OUTPUT ${glad_outputs}
  COMMAND ${HAIRSHADE_GLAD_PYTHON} -m glad --quiet --api gl:core=4.3 --extensions GL_KHR_debug
          --out-path ${glad_dir} --reproducible c
  COMMENT "Generating the glad OpenGL 4.3 core loader"
  VERBATIM)
add_library(hairshade_glad STATIC ${glad_dir}/src/gl.c)
target_include_directories(hairshade_glad PUBLIC ${glad_dir}/include)
set_target_properties(hairshade_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
