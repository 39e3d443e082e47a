// CPU mirror of the fragment shading: the same hs_shading.glsl functions the shaders call.
#include "render/cpu_shading.h"

#include "glsl_mirror.h"

namespace hairshade {

glm::vec3 shade_xu_cpu(const FiberParams& p, const SampleGeometry& g, const std::vector<SrbfLight>& lights,
                       const glm::vec3& gains, int m, XuVariant variant) {
    sl::HsFiber f = sl::hs_strand_fiber(sl::hs_fiber_from(p), g.modifiers);
    sl::HsFrame fr = sl::hs_fiber_frame(g.tangent, g.major_axis);
    glm::vec3 sum(0.0f);
    for (const SrbfLight& l : lights)
        sum += variant == XuVariant::Improved ? sl::hs_shade_srbf_xu_improved(f, fr, g.wo, l.xi, l.lambda, l.L, gains)
                                              : sl::hs_shade_srbf_xu(f, fr, g.wo, l.xi, l.lambda, l.L, gains, m);
    return sum;
}

glm::vec3 shade_table_cpu(const ConvolutionTable& table, const FiberParams& p, const SampleGeometry& g,
                          const std::vector<SrbfLight>& lights, const glm::vec3& gains, int m, XuVariant variant) {
    if (p.eccentricity != 1.0 || g.modifiers != glm::vec4(1.0f)) return shade_xu_cpu(p, g, lights, gains, m, variant);
    BoundConvolutionTable bound(table);
    sl::HsFrame fr = sl::hs_fiber_frame(g.tangent, g.major_axis);
    glm::vec3 wo = sl::hs_to_fiber(fr, g.wo), sum(0.0f);
    for (const SrbfLight& l : lights)
        sum += sl::hs_shade_srbf_table(wo, sl::hs_to_fiber(fr, l.xi), l.lambda, l.L, gains);
    return sum;
}

glm::vec3 shade_dual_cpu(const FiberParams& p, const SampleGeometry& g, const std::vector<SrbfLight>& lights,
                         const std::vector<float>& direct, const std::vector<float>& n) {
    sl::HsFiber f = sl::hs_strand_fiber(sl::hs_fiber_from(p), g.modifiers);
    sl::HsFrame fr = sl::hs_fiber_frame(g.tangent, g.major_axis);
    glm::vec3 sum(0.0f);
    for (size_t j = 0; j < lights.size(); ++j)
        sum += sl::hs_shade_srbf_dual(f, fr, g.wo, lights[j].xi, lights[j].lambda, lights[j].L, direct.at(j), n.at(j));
    return sum;
}

glm::vec3 shade_reference_cpu(const FiberParams& p, const SampleGeometry& g, const std::vector<EnvDirection>& dirs,
                              const glm::vec3& gains) {
    sl::HsFiber f = sl::hs_strand_fiber(sl::hs_fiber_from(p), g.modifiers);
    sl::HsFrame fr = sl::hs_fiber_frame(g.tangent, g.major_axis);
    glm::vec3 sum(0.0f);
    for (const EnvDirection& d : dirs)
        sum += sl::hs_shade_direction_exact(f, fr, g.wo, d.direction, d.radiance_solid_angle, gains);
    return sum;
}

glm::vec3 display_encode_cpu(const glm::vec3& linear, float exposure, int tone_curve) {
    return sl::hs_display_encode(linear, exposure, tone_curve);
}

} // namespace hairshade
