# The data-making tools: they write the bundled data files, deterministically (data/*/README.md).

# hairshade_make_studio_map: writes the bundled environment map data/envmaps/studio.exr.
add_executable(hairshade_make_studio_map make_studio_map.cpp)
target_link_libraries(hairshade_make_studio_map PRIVATE hairshade_engine)

# hairshade_make_hair: writes the bundled hair data/hair/curly.hair (procedural curly).
add_executable(hairshade_make_hair make_hair.cpp)
target_link_libraries(hairshade_make_hair PRIVATE hairshade_engine)

foreach(tool hairshade_make_studio_map hairshade_make_hair)
  target_compile_definitions(${tool} PRIVATE HAIRSHADE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()

# hairshade_image_diff: relative L1 and RMS of one image against another (scripts/render_speed_report.sh).
add_executable(hairshade_image_diff image_diff.cpp)
target_link_libraries(hairshade_image_diff PRIVATE hairshade_engine)
