# hairshade: interactive hair appearance editing (Marschner 2003 fibres under Gaussian SRBF environment light).
cmake_minimum_required(VERSION 3.22)
project(hairshade VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HAIRSHADE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HAIRSHADE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HAIRSHADE_BUILD_TOOLS "Build the data-making tools (tools/)" ON)
option(HAIRSHADE_WERROR "Treat compiler warnings as errors (the ci preset, which CI builds with)" OFF)
option(HAIRSHADE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (the asan preset)" OFF)
option(HAIRSHADE_FUZZ "Build the libFuzzer targets of tests/fuzz with clang, ASan and UBSan (the fuzz preset)" OFF)
option(HAIRSHADE_BUILD_PYTHON "Build the Python module hairshade (app/python; pybind11 for Debian's Python 3)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIO CMake config names optional tools and OpenCV paths; its pkg-config file does not.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(OpenGL REQUIRED COMPONENTS EGL)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(glfw3 3.3 REQUIRED)
find_package(Ceres REQUIRED)
# The path tracer's ray tracing (engine/pathtrace): Debian's libembree-dev (Embree 3).
find_package(embree 3 QUIET)
if(NOT embree_FOUND)
  message(FATAL_ERROR "Embree 3 not found: the path tracer needs it (Debian: apt-get install libembree-dev; "
                      "scripts/install_deps.sh installs it)")
endif()
# The head's OBJ files (issue 13): Debian's libtinyobjloader-dev.
find_package(tinyobjloader CONFIG QUIET)
if(NOT tinyobjloader_FOUND)
  message(FATAL_ERROR "tinyobjloader not found: install Debian's libtinyobjloader-dev (scripts/install_deps.sh)")
endif()

# The Python module links the engine's static libraries into a shared object: they (glad, engine/, app/'s
# hairshade_scene_frames) are position-independent, and the program links the same ones, so that both run the
# same code. The executables stay as they were (app/CMakeLists.txt and below turn it off again).
if(HAIRSHADE_BUILD_PYTHON AND (HAIRSHADE_SANITIZE OR HAIRSHADE_FUZZ))
  # an instrumented module cannot be loaded into Debian's uninstrumented python3
  message(STATUS "hairshade: the Python module is not built with sanitizers (HAIRSHADE_BUILD_PYTHON off)")
  set(HAIRSHADE_BUILD_PYTHON OFF)
endif()
if(HAIRSHADE_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/glad.cmake)

add_compile_options(-Wall -Wextra)
if(HAIRSHADE_WERROR)
  add_compile_options(-Werror)
endif()
if(HAIRSHADE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(HAIRSHADE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HAIRSHADE_FUZZ needs clang with libFuzzer (the fuzz preset uses clang++-14; Debian: "
                        "clang-14 libfuzzer-14-dev, scripts/install_deps.sh with HAIRSHADE_FUZZ_DEPS=1)")
  endif()
  add_link_options(-fsanitize=address,undefined) # the instrumented targets: tests/fuzz/CMakeLists.txt
endif()

add_subdirectory(engine)
add_subdirectory(app)
unset(CMAKE_POSITION_INDEPENDENT_CODE)
if(HAIRSHADE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(HAIRSHADE_FUZZ)
  add_subdirectory(tests/fuzz) # only the fuzz targets: `ninja -C build-fuzz fuzz_targets` (scripts/fuzz.sh)
elseif(HAIRSHADE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
