// What the shading passes share across the methods (xu, reference): a program variant a method, the
// method's uniforms, and the additive slices of its SRBF lights or environment directions.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "approx/xu.h"
#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/gpu_scene.h"

namespace hairshade {

// One program of a pass's shaders for each method, each compiled on first use: the reference's built with
// HS_REFERENCE; xu's one for each m (HS_XU_M, so that its loops unroll); the table's with HS_TABLE, and with
// HS_TABLE_XU and HS_XU_M too where the scene has strands the table does not hold (GpuScene::table_needs_xu:
// painted strands, eccentric fibres), which that variant shades by xu. Each of xu's and the table's also with
// HS_DUAL (shading.multiple_scattering: dual scattering after the lobes); without it that code is compiled out.
// xu's improved variant (xu.variant) is HS_XU_IMPROVED instead of HS_XU_M. The baselines' are HS_DIRECTIONAL (with
// HS_DUAL too where multiple scattering is on) and HS_KAJIYA_KAY (never HS_DUAL: its diffuse term stands for it).
class MethodPrograms {
public:
    MethodPrograms(const std::string& vertex_file, const std::string& fragment_file)
        : vertex_(vertex_file), fragment_(fragment_file), reference_(vertex_file, fragment_file, {"HS_REFERENCE"}),
          kajiya_kay_(vertex_file, fragment_file, {"HS_KAJIYA_KAY"}) {}
    GlProgram& get(ShadingMethod m, int quadrature_intervals, bool table_needs_xu = false, bool dual = false,
                   XuVariant variant = XuVariant::Seed);

private:
    std::string vertex_, fragment_;
    // [dual][m], m = 0 for the improved variant (HS_XU_IMPROVED), which has no m
    std::array<std::array<std::unique_ptr<LazyProgram>, kMaxQuadratureIntervals + 1>, 2> xu_, table_xu_;
    LazyProgram reference_;
    std::array<std::unique_ptr<LazyProgram>, 2> table_, directional_; // [dual]
    LazyProgram kajiya_kay_;
};

// The uniforms of glsl/hair_radiance.glsl besides the view's and the slice's: lobe gains, m, shadows,
// view, the transmittance view's normalisation and the shadow textures' placement. The table method's
// convolution table is built here when a parameter edit left it stale.
void set_method_uniforms(GlProgram& p, const FrameContext& f, const GpuScene& scene);

class ShadingSlices {
public:
    // Runs the slices of the frame's method with draw(slice), each within the loop budget
    // (loop_budget_items) for `shades` shades an invocation; slices after the first add to the target.
    // Times each slice, reports the progress (the reference's directions, or the lights when they take more than
    // one pass), sets stats.shading_passes.
    void run(GlProgram& p, FrameContext& f, const GpuScene& scene, int shades, const std::function<void(int)>& draw);
    double take_ms(); // the slices' GPU time

    // How run() slices the frame's method: its items (the lights, or the reference's directions) and the
    // items a slice. Progressive frames (HairRenderer::begin_refinement) shade these ranges one at a time.
    struct Plan {
        bool lights = true; // the SRBF lights; false: the reference's environment directions
        int total = 0;      // items
        int chunk = 1;      // items a slice at most (the loop budget's)
    };
    static Plan plan(const FrameContext& f, const GpuScene& scene, int shades);
    // The uniforms of one slice: items [first, first + count).
    static void set_range(GlProgram& p, const Plan& plan, int first, int count);

private:
    std::vector<PassTimer> timers_;
};

} // namespace hairshade
