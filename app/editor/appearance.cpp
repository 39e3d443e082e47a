// Appearance comparison and defaults.
#include "appearance.h"

namespace hairshade {

glm::vec3 Appearance::effective_lobe_gains() const {
    return {lobe_on[0] ? lobe_gains.x : 0.0f, lobe_on[1] ? lobe_gains.y : 0.0f, lobe_on[2] ? lobe_gains.z : 0.0f};
}

bool same_params(const FiberParams& a, const FiberParams& b) {
    return a.eta == b.eta && a.alpha_R_deg == b.alpha_R_deg && a.beta_R_deg == b.beta_R_deg && a.sigma_a == b.sigma_a &&
           a.eccentricity == b.eccentricity && a.w_c_deg == b.w_c_deg && a.delta_eta == b.delta_eta && a.k_G == b.k_G &&
           a.delta_h_M == b.delta_h_M;
}

bool operator==(const Appearance& a, const Appearance& b) {
    return same_params(a.params, b.params) && a.lobe_gains == b.lobe_gains && a.lobe_on == b.lobe_on &&
           a.exposure == b.exposure && a.modifiers == b.modifiers;
}

std::shared_ptr<const std::vector<glm::vec4>> unpainted_modifiers(size_t strands) {
    return std::make_shared<const std::vector<glm::vec4>>(strands, glm::vec4(1.0f));
}

} // namespace hairshade
