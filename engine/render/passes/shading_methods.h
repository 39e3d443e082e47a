// What the shading passes share across the methods (xu, reference): a program variant a method, the
// method's uniforms, and the additive slices of its SRBF lights or environment directions.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/gpu_scene.h"

namespace hairshade {

// One program of a pass's shaders for each method: the reference's built with HS_REFERENCE, the table's
// with HS_TABLE, and with HS_TABLE_XU too where the scene has strands the table does not hold
// (GpuScene::table_needs_xu: painted strands, eccentric fibres), which that variant shades by xu.
class MethodPrograms {
public:
    MethodPrograms(const std::string& vertex_file, const std::string& fragment_file)
        : xu_(vertex_file, fragment_file), reference_(vertex_file, fragment_file, {"HS_REFERENCE"}),
          table_(vertex_file, fragment_file, {"HS_TABLE"}),
          table_xu_(vertex_file, fragment_file, {"HS_TABLE", "HS_TABLE_XU"}) {}
    GlProgram& get(ShadingMethod m, bool table_needs_xu = false) {
        if (m == ShadingMethod::Reference) return reference_.get();
        if (m == ShadingMethod::Table) return table_needs_xu ? table_xu_.get() : table_.get();
        return xu_.get();
    }

private:
    LazyProgram xu_, reference_, table_, table_xu_;
};

// The uniforms of glsl/hair_radiance.glsl besides the view's and the slice's: lobe gains, m, shadows,
// view, the transmittance view's normalisation and the shadow textures' placement. The table method's
// convolution table is built here when a parameter edit left it stale.
void set_method_uniforms(GlProgram& p, const FrameContext& f, const GpuScene& scene);

class ShadingSlices {
public:
    // Runs the slices of the frame's method with draw(slice), each within the loop budget
    // (loop_budget_items) for `shades` shades an invocation; slices after the first add to the target.
    // Times each slice, reports the reference's progress, sets stats.shading_passes.
    void run(GlProgram& p, FrameContext& f, const GpuScene& scene, int shades, const std::function<void(int)>& draw);
    double take_ms(); // the slices' GPU time

private:
    std::vector<PassTimer> timers_;
};

} // namespace hairshade
