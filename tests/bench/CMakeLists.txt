# hairshade_bench: speed of the exact model, Xu's convolution, the reference and the table build.
find_package(benchmark REQUIRED)
add_executable(hairshade_bench bench_main.cpp)
target_link_libraries(hairshade_bench PRIVATE hairshade_engine benchmark::benchmark)

# hairshade_table_study: interpolation error of the tables at several resolutions (how they were chosen).
add_executable(hairshade_table_study table_study.cpp)
target_link_libraries(hairshade_table_study PRIVATE hairshade_engine)

# hairshade_render_bench: GPU frame time per pass, layering, reference against xu.
add_executable(hairshade_render_bench render_bench.cpp)
target_link_libraries(hairshade_render_bench PRIVATE hairshade_engine CLI11::CLI11)
