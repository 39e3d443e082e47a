// Appearance comparison and defaults.
#include "appearance.h"

namespace hairshade {

glm::vec3 Appearance::effective_lobe_gains() const {
    return {lobe_on[0] ? lobe_gains.x : 0.0f, lobe_on[1] ? lobe_gains.y : 0.0f, lobe_on[2] ? lobe_gains.z : 0.0f};
}

bool operator==(const Appearance& a, const Appearance& b) {
    return same_params(a.params, b.params) && a.lobe_gains == b.lobe_gains && a.lobe_on == b.lobe_on &&
           a.exposure == b.exposure && a.modifiers == b.modifiers && a.paint == b.paint;
}

std::shared_ptr<const std::vector<glm::vec4>> unpainted_modifiers(size_t strands) {
    return std::make_shared<const std::vector<glm::vec4>>(strands, glm::vec4(1.0f));
}

std::shared_ptr<const std::vector<glm::vec4>> initial_paint(const std::vector<glm::vec4>& scene_paint, size_t points) {
    if (!scene_paint.empty()) return std::make_shared<const std::vector<glm::vec4>>(scene_paint);
    return std::make_shared<const std::vector<glm::vec4>>(points, glm::vec4(1.0f));
}

} // namespace hairshade
