# The Python module hairshade (pybind11, Debian's pybind11-dev), built for Debian's Python 3 into build/python/:
# PYTHONPATH=build/python /usr/bin/python3 -c "import hairshade". -DHAIRSHADE_BUILD_PYTHON=OFF skips it.
set(HAIRSHADE_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "The Python 3 the module is built for and its tests run with (Debian's, which has numpy)")
if(NOT EXISTS ${HAIRSHADE_PYTHON_EXECUTABLE})
  message(FATAL_ERROR "Python ${HAIRSHADE_PYTHON_EXECUTABLE} not found: the Python module is built for Debian's "
                      "python3 (scripts/install_deps.sh installs it); set HAIRSHADE_PYTHON_EXECUTABLE, or configure "
                      "with -DHAIRSHADE_BUILD_PYTHON=OFF to skip the module")
endif()
set(PYTHON_EXECUTABLE ${HAIRSHADE_PYTHON_EXECUTABLE})
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 not found: the Python module needs Debian's pybind11-dev and python3-dev "
                      "(scripts/install_deps.sh installs them), or configure with -DHAIRSHADE_BUILD_PYTHON=OFF to "
                      "skip the module")
endif()

# NO_EXTRAS: no link-time optimisation or stripping, so that the module runs the same code as the program
pybind11_add_module(hairshade_python MODULE NO_EXTRAS
  module.cpp
  py_assets.cpp
  py_convert.cpp
  py_queries.cpp
  py_renderer.cpp
)
set_target_properties(hairshade_python PROPERTIES OUTPUT_NAME hairshade
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(hairshade_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hairshade_python PRIVATE hairshade_scene_frames hairshade_engine)

# `cmake --install build` puts the module where Debian's python3 finds it (/usr/local/lib/python3.X/dist-packages);
# it reads the shaders and data from this checkout, as the program does.
execute_process(COMMAND ${HAIRSHADE_PYTHON_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HAIRSHADE_PYTHON_INSTALL_DIR ${python_platlib} CACHE PATH "Where cmake --install puts the Python module")
install(TARGETS hairshade_python LIBRARY DESTINATION ${HAIRSHADE_PYTHON_INSTALL_DIR})
