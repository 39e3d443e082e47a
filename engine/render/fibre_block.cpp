// FibreBlock: sl::hs_fiber_from (the mirror's conversion) copied into the std140 record of gpu_layout.h.
#include "render/fibre_block.h"

#include "glsl_mirror.h"
#include "gpu/gl_buffers.h"
#include "render/gpu_layout.h"

namespace hairshade {

void FibreBlock::set(const FiberParams& p) {
    validate(p);
    sl::HsFiber f = sl::hs_fiber_from(p);
    gpu::FiberBlock b{};
    b.eta = f.eta, b.alpha_R = f.alpha_R, b.beta_R = f.beta_R;
    b.sigma_a = f.sigma_a, b.eccentricity = f.eccentricity;
    b.w_c = f.w_c, b.delta_eta = f.delta_eta, b.k_G = f.k_G, b.delta_h_M = f.delta_h_M;
    upload_ubo(buffer_, b);
}

} // namespace hairshade
