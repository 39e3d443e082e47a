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

# hairshade_env_study: SRBF fit error and hair image error against N (scripts/env_fit_report.py).
add_executable(hairshade_env_study env_study.cpp)
target_link_libraries(hairshade_env_study PRIVATE hairshade_engine CLI11::CLI11)

# hairshade_loop_budget: how many lights or directions one shading pass can take before llvmpipe's loop
# limit cuts it short (the basis of loop_budget_items in engine/render/render_settings.h).
add_executable(hairshade_loop_budget loop_budget.cpp)
target_link_libraries(hairshade_loop_budget PRIVATE hairshade_engine)

# hairshade_lod_study: strands drawn, time and image error of level of detail at shrinking image sizes.
add_executable(hairshade_lod_study lod_study.cpp)
target_link_libraries(hairshade_lod_study PRIVATE hairshade_engine)

# hairshade_transmittance_bench: time and memory of the density volume and effective transmittance (--study, --truth:
# the measurements behind the density resolution rule, the default extinction, the step budget and the cone width).
add_executable(hairshade_transmittance_bench transmittance_bench.cpp)
target_link_libraries(hairshade_transmittance_bench PRIVATE hairshade_engine CLI11::CLI11)

# hairshade_conv_table_study: the convolution table's error against its source and the reference, its memory
# and build time, by resolution (how HS_CT_* in glsl/hs_conv_table.glsl were chosen).
add_executable(hairshade_conv_table_study conv_table_study.cpp)
target_link_libraries(hairshade_conv_table_study PRIVATE hairshade_engine)


# hairshade_children_bench: build time and memory of child strands (hair.children.*) per child.
add_executable(hairshade_children_bench children_bench.cpp)
target_link_libraries(hairshade_children_bench PRIVATE hairshade_engine)

# hairshade_extremes_sweep: S, xu and table over 10^6 samples and the reference over 10^4, every parameter over its
# range and edges (issue 18; README, "Reliability"); the suite's 10^4 version is tests/unit/test_extremes_sweep.cpp.
add_executable(hairshade_extremes_sweep extremes_sweep.cpp)
target_link_libraries(hairshade_extremes_sweep PRIVATE hairshade_engine)
target_include_directories(hairshade_extremes_sweep PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)

# hairshade_fibre_axis_sweep: the improved xu variant against the reference with the viewer near the fibre axis
# (scripts/stability_analysis.md); a few minutes.
add_executable(hairshade_fibre_axis_sweep fibre_axis_sweep.cpp)
target_link_libraries(hairshade_fibre_axis_sweep PRIVATE hairshade_engine)
