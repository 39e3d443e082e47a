// Importance sampling of the exact Marschner S cos theta_i: lobe by attenuation, theta from M_p, phi by h.
#include "pathtrace/fibre_sampling.h"

#include <algorithm>
#include <cmath>

#include "glsl_mirror.h"

namespace hairshade {

namespace {

using sl::HsFiber;

constexpr float kPiF = 3.14159265358979f;
constexpr float kTwoPiF = 6.28318530717959f;

HsFiber strand_fiber(const FiberParams& p, const glm::vec4& modifiers) {
    return sl::hs_strand_fiber(sl::hs_fiber_from(p), modifiers);
}

float gaussian(float x, float sd) { return std::exp(-0.5f * x * x / (sd * sd)) / (sl::HS_SQRT_TWO_PI * sd); }

// A Gaussian of width sd wrapped on the circle (the nearest three periods), at x.
float wrapped_gaussian(float x, float sd) {
    float d = sl::hs_wrap(x);
    return gaussian(d, sd) + gaussian(d - kTwoPiF, sd) + gaussian(d + kTwoPiF, sd);
}

float standard_normal(Rng& rng) {
    float u1 = rng.uniform(), u2 = rng.uniform();
    return std::sqrt(-2.0f * std::log(1.0f - u1)) * std::cos(kTwoPiF * u2);
}

// Density in phi = phi_o - phi_i of h uniform on [-1, 1] mapped to phi = p pi + psi_p(h): the sum over the
// roots h of 1 / |2 dphi/dh| (seed §3.1's change of variables, Marschner 2003 eq. 8 without A).
float offset_density(int p, float phi, float eta1) {
    if (p == 0) return std::max(std::cos(0.5f * sl::hs_wrap(phi)), 0.0f) * 0.25f;
    const float target = sl::hs_wrap(phi - float(p) * kPiF);
    auto interval = [&](float a, float b) {
        float pa = sl::hs_psi(p, a, eta1), pb = sl::hs_psi(p, b, eta1);
        if (a >= b || target < std::min(pa, pb) || target > std::max(pa, pb)) return 0.0f;
        float h = sl::hs_solve_monotone(p, eta1, target, a, b);
        return 1.0f / std::max(std::abs(2.0f * sl::hs_dphi_dh(p, h, eta1)), 1e-4f);
    };
    if (p == 1 || eta1 >= 2.0f) return interval(-1.0f, 1.0f);
    const float hc = sl::hs_caustic_h(eta1);
    return interval(-1.0f, -hc) + interval(-hc, hc) + interval(hc, 1.0f);
}

// Density of the lobe's azimuthal mixture at phi.
float azimuth_density(int p, float phi, float eta1, const HsFiber& f) {
    const AzimuthMixture m = FibreScattering::mixture(p);
    float pdf = m.uniform / kTwoPiF + m.offset * offset_density(p, phi, eta1);
    if (m.glint > 0.0f) {
        const float phi_c = sl::hs_caustic(eta1, f).phi;
        pdf += m.glint * 0.5f * (wrapped_gaussian(phi - phi_c, f.w_c) + wrapped_gaussian(phi + phi_c, f.w_c));
    }
    return pdf;
}

float sample_azimuth(int p, float eta1, const HsFiber& f, Rng& rng) {
    const AzimuthMixture m = FibreScattering::mixture(p);
    const float pick = rng.uniform();
    if (pick < m.offset) {
        const float h = 2.0f * rng.uniform() - 1.0f;
        if (p == 0) return -2.0f * sl::hs_safe_asin(h);
        return sl::hs_wrap(float(p) * kPiF + sl::hs_psi(p, h, eta1));
    }
    if (pick < m.offset + m.glint) {
        const float phi_c = sl::hs_caustic(eta1, f).phi;
        const float centre = rng.uniform() < 0.5f ? phi_c : -phi_c;
        return sl::hs_wrap(centre + f.w_c * standard_normal(rng));
    }
    return (2.0f * rng.uniform() - 1.0f) * kPiF;
}

} // namespace

AzimuthMixture FibreScattering::mixture(int p) {
    AzimuthMixture m;
    if (p == 2) {
        m.offset = 0.7f;
        m.glint = 0.25f;
        m.uniform = 0.05f;
    }
    return m;
}

FibreScattering::FibreScattering(const FiberParams& params, const glm::vec4& modifiers, const glm::vec3& gains,
                                 const glm::vec3& tangent, const glm::vec3& major_axis, const glm::vec3& wo)
    : params_(params), modifiers_(modifiers), gains_(gains) {
    const sl::HsFrame fr = sl::hs_fiber_frame(tangent, major_axis);
    u_ = fr.u, v_ = fr.v, w_ = fr.w;
    wo_local_ = to_local(wo);
    theta_o_ = sl::hs_theta(wo_local_);
    phi_o_ = sl::hs_phi(wo_local_);

    // choose p by its attenuation: the mean of A(p, h) over h at theta_d ~ theta_o (pbrt's ComputeApPdf)
    const HsFiber f = strand_fiber(params_, modifiers_);
    const float sin_td = std::sin(theta_o_);
    const float eta1 = sl::hs_bravais_eta1(f.eta, sin_td), eta2 = sl::hs_bravais_eta2(f.eta, sin_td);
    float w[3] = {0.0f, 0.0f, 0.0f};
    constexpr int kSteps = 8; // a heuristic (the pdf is exact whatever the shares): 8 offsets suffice
    for (int i = 0; i < kSteps; ++i) {
        const float h = -1.0f + (float(i) + 0.5f) * (2.0f / float(kSteps));
        const glm::vec3 t1 = sl::hs_absorption(f.sigma_a, f.eta, sin_td, h, eta1);
        for (int p = 0; p < 3; ++p) w[p] += sl::hs_luminance(sl::hs_attenuation(p, h, eta1, eta2, t1)) / float(kSteps);
    }
    float top = 0.0f;
    for (int p = 0; p < 3; ++p) top = std::max(top, w[p] *= std::max(gains_[p], 0.0f));
    float sum = 0.0f;
    for (int p = 0; p < 3; ++p) {
        if (gains_[p] > 0.0f) w[p] = std::max(w[p], 0.02f * top + 1e-12f); // every lit lobe stays reachable
        sum += w[p];
    }
    for (int p = 0; p < 3; ++p) lobe_prob_[p] = sum > 0.0f ? w[p] / sum : 1.0f / 3.0f;
}

glm::vec3 FibreScattering::to_local(const glm::vec3& w) const {
    return glm::vec3(glm::dot(w, u_), glm::dot(w, v_), glm::dot(w, w_));
}

glm::vec3 FibreScattering::to_world(const glm::vec3& w) const { return w.x * u_ + w.y * v_ + w.z * w_; }

glm::vec3 FibreScattering::eval(const glm::vec3& wi_world) const {
    const HsFiber f = strand_fiber(params_, modifiers_);
    const glm::vec3 wi = to_local(wi_world);
    const float cos_i = sl::hs_safe_sqrt(1.0f - wi.x * wi.x);
    return cos_i * sl::hs_weighted_lobes(sl::hs_marschner(wi, wo_local_, f), gains_); // DESIGN §3
}

float FibreScattering::pdf_local(const glm::vec3& wi) const {
    const HsFiber f = strand_fiber(params_, modifiers_);
    const float theta_i = sl::hs_theta(wi);
    const float cos_i = std::cos(theta_i);
    if (!(cos_i > 1e-6f)) return 0.0f;
    const float phi = sl::hs_wrap(phi_o_ - sl::hs_phi(wi));
    const float theta_h = 0.5f * (theta_i + theta_o_);
    const float eta1 = sl::hs_bravais_eta1(f.eta, std::sin(0.5f * (theta_o_ - theta_i)));
    float pdf = 0.0f;
    for (int p = 0; p < 3; ++p) {
        if (lobe_prob_[p] <= 0.0f) continue;
        // theta_i = 2 theta_h - theta_o with theta_h ~ M_p: density M_p / 2 in theta_i
        const float pdf_theta = 0.5f * sl::hs_longitudinal(theta_h, sl::hs_lobe_alpha(f, p), sl::hs_lobe_beta(f, p));
        pdf += lobe_prob_[p] * pdf_theta * azimuth_density(p, phi, eta1, f);
    }
    return pdf / cos_i; // d omega = cos theta dtheta dphi
}

float FibreScattering::pdf(const glm::vec3& wi_world) const { return pdf_local(to_local(wi_world)); }

bool FibreScattering::sample(Rng& rng, FibreSample& out) const {
    const HsFiber f = strand_fiber(params_, modifiers_);
    const float pick = rng.uniform();
    const int p = pick < lobe_prob_[0] ? 0 : (pick < lobe_prob_[0] + lobe_prob_[1] ? 1 : 2);
    const float theta_h = sl::hs_lobe_alpha(f, p) + sl::hs_lobe_beta(f, p) * standard_normal(rng);
    const float theta_i = 2.0f * theta_h - theta_o_;
    if (!(std::abs(theta_i) < 0.5f * kPiF)) return false;
    const float eta1 = sl::hs_bravais_eta1(f.eta, std::sin(0.5f * (theta_o_ - theta_i)));
    const float phi_i = phi_o_ - sample_azimuth(p, eta1, f, rng);
    const float cos_i = std::cos(theta_i);
    const glm::vec3 wi(std::sin(theta_i), cos_i * std::cos(phi_i), cos_i * std::sin(phi_i));
    out.pdf = pdf_local(wi);
    if (!(out.pdf > 0.0f) || !std::isfinite(out.pdf)) return false;
    out.wi = glm::normalize(to_world(wi));
    const glm::vec3 s = cos_i * sl::hs_weighted_lobes(sl::hs_marschner(wi, wo_local_, f), gains_);
    out.weight = s / out.pdf;
    return true;
}

glm::dvec3 fibre_albedo(const FiberParams& params, double theta_o, const glm::vec3& gains, int samples) {
    const glm::vec3 wo(float(std::sin(theta_o)), float(std::cos(theta_o)), 0.0f);
    const FibreScattering fs(params, glm::vec4(1.0f), gains, glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f),
                             wo);
    Rng rng(0x5eed, 11);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < samples; ++i) {
        FibreSample s;
        if (fs.sample(rng, s)) sum += glm::dvec3(s.weight);
    }
    return sum / double(std::max(samples, 1));
}

} // namespace hairshade
