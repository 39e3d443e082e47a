# Fuzz targets for every reader of outside input (issue 18). Two builds of the same sources:
# - HAIRSHADE_FUZZ (the fuzz preset, clang): libFuzzer executables fuzz_<name> under ASan + UBSan
#   (scripts/fuzz.sh builds and runs them);
# - otherwise (the normal build): fuzz_replay_<name>, the same target with tests/fuzz/replay_main.cpp,
#   a ctest that replays tests/fuzz/corpus/<name>/ (the seeds and every crash found), label unit.

# The readers that live in the program rather than the engine: eval requests, presets, editor scripts.
add_library(hairshade_fuzz_app_readers STATIC
  ${PROJECT_SOURCE_DIR}/app/eval_command.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/appearance.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/presets.cpp
  ${PROJECT_SOURCE_DIR}/app/editor/script.cpp
)
target_include_directories(hairshade_fuzz_app_readers PUBLIC ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/app/editor)
target_link_libraries(hairshade_fuzz_app_readers PUBLIC hairshade_scene)

# Fuzz build: the readers' libraries with coverage, ASan and UBSan (asserts on: a failed one is a finding);
# the GL, fit and path-tracing libraries, which no reader reaches, unoptimised and uninstrumented, to keep
# the build short on a small machine.
if(HAIRSHADE_FUZZ)
  set(fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  foreach(lib hairshade_math hairshade_assets hairshade_render hairshade_scene hairshade_fuzz_app_readers)
    target_compile_options(${lib} PRIVATE ${fuzz_flags})
  endforeach()
  foreach(lib hairshade_gpu hairshade_fit hairshade_glad)
    target_compile_options(${lib} PRIVATE -O0 -g0)
  endforeach()
endif()

set(HAIRSHADE_FUZZ_TARGETS hair_file data_file scene eval preset script lights env_map)
if(HAIRSHADE_FUZZ)
  add_custom_target(fuzz_targets)
endif()
foreach(name IN LISTS HAIRSHADE_FUZZ_TARGETS)
  if(HAIRSHADE_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_compile_options(fuzz_${name} PRIVATE ${fuzz_flags})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_targets fuzz_${name})
    set(target fuzz_${name})
  else()
    add_executable(fuzz_replay_${name} fuzz_${name}.cpp replay_main.cpp)
    add_test(NAME FuzzReplay.${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(FuzzReplay.${name} PROPERTIES LABELS unit TIMEOUT 120)
    set(target fuzz_replay_${name})
  endif()
  target_link_libraries(${target} PRIVATE hairshade_fuzz_app_readers)
endforeach()
