// Forward shading pass (hair_ribbon.vert + hair_depth.frag for the optional depth pre-pass, hair_forward.frag,
// xu or reference): the strands shaded per fragment into the MSAA colour target, resolved into the linear image.
#pragma once
#include "gpu/lazy_program.h"
#include "gpu/pass_timer.h"
#include "render/frame_context.h"
#include "render/frame_targets.h"
#include "render/gpu_scene.h"
#include "render/passes/shading_methods.h"

namespace hairshade {

class ForwardShadingPass {
public:
    // After BackgroundPass, into the same MSAA target.
    void run(FrameContext& f, const FrameTargets& targets, const GpuScene& scene);
    PassTimer prepass_timer, resolve_timer; // stats.prepass_ms, part of stats.resolve_ms
    ShadingSlices slices;                   // stats.shading_ms

private:
    LazyProgram depth_only_{"hair_ribbon.vert", "hair_depth.frag"};
    MethodPrograms programs_{"hair_ribbon.vert", "hair_forward.frag"};
};

} // namespace hairshade
