// FibreBlock: sl::hs_fiber_from (the mirror's conversion) copied into the std140 record of gpu_layout.h, and
// the fit tables of approx/xu_fit_tables.h uploaded as the textures glsl/hs_tables_gl.glsl samples.
#include "render/fibre_block.h"

#include <algorithm>
#include <chrono>

#include "approx/dual_scattering_tables.h"
#include "approx/xu_fit_tables.h"
#include "glsl_mirror.h"
#include "gpu/gl_buffers.h"
#include "gpu/gl_textures.h"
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
    params_ = p;
    rebuild_fits();
}

void FibreBlock::set_strand_modifiers(const std::vector<glm::vec4>& modifiers) {
    glm::vec3 lo(1.0f), hi(1.0f);
    if (!modifiers.empty()) lo = hi = glm::vec3(modifiers[0]);
    for (const glm::vec4& m : modifiers) {
        lo = glm::min(lo, glm::vec3(m));
        hi = glm::max(hi, glm::vec3(m));
    }
    set_sigma_scale_range(lo, hi);
}

void FibreBlock::set_sigma_scale_range(const glm::vec3& lo, const glm::vec3& hi) {
    glm::ivec2 want = xu_fit_sigma_nodes(params_, lo, hi);
    scale_min_ = lo, scale_max_ = hi;
    int first = int(fit_axes_.x), last = first + int(fit_axes_.y) - 1;
    if (want.x < first || want.x + want.y - 1 > last) rebuild_fits();
}

void FibreBlock::rebuild_fits() {
    auto start = std::chrono::steady_clock::now();
    XuFitTables t = build_xu_fit_tables(params_, scale_min_, scale_max_);
    fit_tt_ = texture_2d(GL_RG32F, sl::HS_FIT_THETA_SIZE, t.sigma_size, {GL_RG, GL_FLOAT, t.tt.data()});
    fit_tt_improved_ =
        texture_2d(GL_RG32F, sl::HS_FIT_THETA_SIZE, t.sigma_size, {GL_RG, GL_FLOAT, t.tt_improved.data()});
    fit_trt_ = texture_2d_array(GL_RGBA32F, sl::HS_FIT_THETA_SIZE, t.sigma_size, t.cos2_size,
                                {GL_RGBA, GL_FLOAT, t.trt.data()});
    fit_trt_improved_ = texture_2d_array(GL_RGBA32F, sl::HS_FIT_THETA_SIZE, t.sigma_size, t.cos2_size,
                                         {GL_RGBA, GL_FLOAT, t.trt_improved.data()});
    fit_split_ = t.split;
    fit_axes_ = glm::vec3(float(t.sigma_first), float(t.sigma_size), float(t.cos2_size));
    // the dual-scattering table, on the same sigma_a nodes; it does not depend on alpha_R, beta_R or the
    // eccentricity, whose edits keep it
    const FiberParams& d0 = dual_params_;
    bool same = dual_built_ && d0.eta == params_.eta && d0.sigma_a == params_.sigma_a &&
                d0.w_c_deg == params_.w_c_deg && d0.delta_eta == params_.delta_eta && d0.k_G == params_.k_G &&
                d0.delta_h_M == params_.delta_h_M && dual_sigma_nodes_ == glm::ivec2(t.sigma_first, t.sigma_size);
    if (!same) {
        auto dual_start = std::chrono::steady_clock::now();
        DualScatteringTables d = build_dual_scattering_tables(params_, scale_min_, scale_max_);
        dual_ =
            texture_2d_array(GL_RGBA32F, sl::HS_DS_THETA_SIZE, d.sigma_size, 2, {GL_RGBA, GL_FLOAT, d.texels.data()});
        dual_built_ = true, dual_params_ = params_, dual_sigma_nodes_ = glm::ivec2(t.sigma_first, t.sigma_size);
        dual_build_ms_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - dual_start).count();
    }
    fit_build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

} // namespace hairshade
