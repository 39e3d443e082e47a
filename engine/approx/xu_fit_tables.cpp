// Builds the fit tables of glsl/hs_xu_fits.glsl and defines the mirror's node values (memoised per thread).
#include "approx/xu_fit_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <array>
#include <optional>
#include <unordered_map>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

#include "constants.h"
#include "glsl_mirror.h"

namespace hairshade {

namespace {

sl::HsFiber fibre_of(const sl::XuFitKey& k, const glm::vec3& sigma_a) {
    sl::HsFiber f{};
    f.eta = k.eta;
    f.alpha_R = 0.0f; // the fits do not read the longitudinal parameters
    f.beta_R = 1.0f;
    f.sigma_a = sigma_a;
    f.eccentricity = k.eccentricity;
    f.w_c = k.w_c;
    f.delta_eta = k.delta_eta;
    f.k_G = k.k_G;
    f.delta_h_M = k.delta_h_M;
    return f;
}

// Three sigma_a nodes at once, one a channel (the fits are per channel).
void tt_nodes(const sl::XuFitKey& k, int j, const glm::vec3& sigma, glm::vec2 out[3]) {
    sl::HsTtFit t = sl::hs_xu_tt_fit(fibre_of(k, sigma), sl::hs_fit_theta_at(j));
    for (int c = 0; c < 3; ++c) out[c] = glm::vec2(t.amplitude[c], t.width[c]);
}

void trt_nodes(const sl::XuFitKey& k, int j, const glm::vec3& sigma, int l, int cos2_size, glm::vec4 out[3]) {
    float eta = cos2_size > 1 ? sl::hs_eta_star(k.eta, k.eccentricity, sl::hs_fit_cos2_at(l, cos2_size)) : k.eta;
    sl::HsTrtFit t = sl::hs_xu_trt_fit(fibre_of(k, sigma), eta, sl::hs_fit_trt_theta_at(j, sl::hs_fit_trt_split(eta)));
    for (int c = 0; c < 3; ++c) out[c] = glm::vec4(t.b1[c], t.e2[c], t.width_c[c], t.phi_star);
}

// The pedestal lobe's energy over its peak, int_{-H}^{H} (g - g_H) / (1 - g_H) with g = e^{(cos psi - 1)/s^2}
// (20-point Gauss-Legendre: the integrand is smooth and positive).
double pedestal_ratio(double s, double half_width) {
    double k = 1.0 / (s * s), edge = std::exp(k * (std::cos(half_width) - 1.0));
    double area = 2.0 * boost::math::quadrature::gauss<double, 20>::integrate(
                            [&](double psi) { return std::exp(k * (std::cos(psi) - 1.0)); }, 0.0, half_width);
    return (area - 2.0 * half_width * edge) / std::max(1.0 - edge, 1e-300);
}

// The width s whose pedestal ratio is q, for one half range H: q(s) on a grid of log s over [1e-3, 20], inverted
// by interpolation in (log q, log s) and polished by one Newton step (q grows with s).
struct PedestalInverse {
    static constexpr int kSize = 96;
    static constexpr double kLo = -6.907755278982137, kHi = 2.995732273553991; // log 1e-3, log 20
    double half_width = 0.0;
    std::array<double, kSize> log_q{};
    explicit PedestalInverse(double h) : half_width(h) {
        for (int k = 0; k < kSize; ++k) log_q[size_t(k)] = std::log(pedestal_ratio(std::exp(u_at(k)), h));
    }
    static double u_at(int k) { return kLo + (kHi - kLo) * double(k) / double(kSize - 1); }
    double width(double q) const {
        double lq = std::log(q);
        if (lq >= log_q.back()) return std::exp(kHi);
        if (lq <= log_q.front()) return std::exp(kLo);
        size_t k = size_t(std::upper_bound(log_q.begin(), log_q.end(), lq) - log_q.begin());
        double t = (lq - log_q[k - 1]) / (log_q[k] - log_q[k - 1]);
        double u = u_at(int(k) - 1) + t * (u_at(int(k)) - u_at(int(k) - 1));
        double f = std::log(pedestal_ratio(std::exp(u), half_width)) - lq;
        double d = (std::log(pedestal_ratio(std::exp(u + 1e-4), half_width)) - lq - f) / 1e-4;
        if (d > 0.0) u = std::clamp(u - f / d, u_at(int(k) - 1), u_at(int(k)));
        return std::exp(u);
    }
};

// A lobe's energy as a function of sigma_a: sum_i weight_i e^{-sigma rate_i}, the nodes of a Gauss-Legendre rule
// in h (32 points a piece on [0, 1], split at the breaks; the integrands are even in h) with everything but the
// absorption folded into the weights, so that every sigma_a node of a theta_d costs a sum of exponentials.
struct AbsorptionSum {
    std::vector<double> weight, rate;
    double constant = 0.0, constant_rate = 0.0; // one more term (TRT's glints)
    glm::dvec3 at(const glm::vec3& sigma) const {
        glm::dvec3 e(0.0);
        for (int c = 0; c < 3; ++c) {
            double sum = constant * std::exp(-double(sigma[c]) * constant_rate);
            for (size_t i = 0; i < weight.size(); ++i) sum += weight[i] * std::exp(-double(sigma[c]) * rate[i]);
            e[c] = sum;
        }
        return e;
    }
};

// w(h) returns (the integrand without absorption, its absorption rate).
template <class W>
AbsorptionSum absorption_sum(W w, std::vector<double> breaks) {
    breaks.push_back(0.0);
    breaks.push_back(1.0);
    std::sort(breaks.begin(), breaks.end());
    const auto& x = boost::math::quadrature::gauss<double, 32>::abscissa();
    const auto& wt = boost::math::quadrature::gauss<double, 32>::weights();
    AbsorptionSum out;
    for (size_t s = 0; s + 1 < breaks.size(); ++s) {
        double a = breaks[s], b = breaks[s + 1];
        if (!(b > a) || a < 0.0 || b > 1.0) continue;
        double c = 0.5 * (a + b), h = 0.5 * (b - a);
        for (size_t i = 0; i < x.size(); ++i)
            for (int side = -1; side <= 1; side += 2) {
                if (x[i] == 0.0 && side > 0) continue;
                glm::dvec2 v = w(c + side * h * x[i]);
                out.weight.push_back(wt[i] * h * v.x);
                out.rate.push_back(v.y);
            }
    }
    return out;
}

// The chord's optical depth per unit sigma_a at h: 2 cos gamma_t / cos theta_t (hs_absorption's exponent).
double chord(float eta, float sin_td, float eta1, double h) {
    return double(sl::hs_absorption_path(glm::vec3(1.0f), eta, sin_td).x) *
           std::sqrt(std::max(0.0, 1.0 - h * h / (double(eta1) * eta1)));
}

// TT's exact energy (1/2) int A(1, h) dh (split at the Fresnel kink h = eta'' when eta'' < 1).
AbsorptionSum tt_energy_terms(float eta, float theta_d) {
    float sin_td = std::sin(theta_d);
    float eta1 = sl::hs_bravais_eta1(eta, sin_td), eta2 = sl::hs_bravais_eta2(eta, sin_td);
    return absorption_sum(
        [&](double h) {
            return glm::dvec2(sl::hs_attenuation(1, float(h), eta1, eta2, glm::vec3(1.0f)).x,
                              chord(eta, sin_td, eta1, h));
        },
        {eta2 < 1.0f ? double(eta2) : 1.0});
}

// The exact energy of N_TRT with Marschner's glint rule (glsl/hs_marschner.glsl hs_azimuthal_trt) for index eta:
// (1/2) int A(2, h) keep(phi(2, h)) dh, with the caustic neighbourhood's keep factor, plus the glints' own
// 2 t k_G A(2, h_c) dh_c (each a unit-area wrapped Gaussian of width w_c). Split at the caustic h_c and at the
// Fresnel kink h = eta''. The keep factor and the glints do not depend on sigma_a.
// With second_moment, the same with each term times phi^2 (the glints' at phi_c^2): int phi^2 N_TRT dphi.
AbsorptionSum trt_energy_terms(const sl::XuFitKey& k, float eta, float theta_d, bool second_moment = false) {
    sl::HsFiber f = fibre_of(k, glm::vec3(0.0f));
    float sin_td = std::sin(theta_d);
    float eta1 = sl::hs_bravais_eta1(eta, sin_td), eta2 = sl::hs_bravais_eta2(eta, sin_td);
    sl::HsCaustic c = sl::hs_caustic(eta1, f);
    auto integrand = [&](double h) {
        double a = sl::hs_attenuation(2, float(h), eta1, eta2, glm::vec3(1.0f)).x;
        double phi = sl::hs_wrap(sl::hs_psi(2, float(h), eta1));
        double y_minus = 0.5 * std::pow(double(sl::hs_wrap(float(phi - c.phi))) / f.w_c, 2.0);
        double y_plus = 0.5 * std::pow(double(sl::hs_wrap(float(phi + c.phi))) / f.w_c, 2.0);
        double keep = ((1.0 - c.t) + c.t * -std::expm1(-y_minus)) * ((1.0 - c.t) + c.t * -std::expm1(-y_plus));
        return glm::dvec2(a * keep * (second_moment ? phi * phi : 1.0), 2.0 * chord(eta, sin_td, eta1, h));
    };
    std::vector<double> breaks;
    if (eta1 < 2.0f) breaks.push_back(double(c.h));
    if (eta2 < 1.0f) breaks.push_back(double(eta2));
    AbsorptionSum e = absorption_sum(integrand, breaks);
    double glint_mass = std::erf(kPi / (std::sqrt(2.0) * f.w_c)); // each glint's Gaussian within one period
    e.constant = 2.0 * c.t * f.k_G * c.dh * glint_mass * sl::hs_attenuation(2, c.h, eta1, eta2, glm::vec3(1.0f)).x *
                 (second_moment ? double(c.phi) * c.phi : 1.0);
    e.constant_rate = 2.0 * chord(eta, sin_td, eta1, double(c.h));
    return e;
}

// xu's improved TT node (glsl/hs_xu_improved.glsl): a' (g^c(psi; 0, s^-2) - g^c(H; 0, s^-2)) on |psi| < H through
// the exact peak N_TT(pi) and the exact energy, per channel; the energy terms and the width's inverse of this
// theta_d node when the caller has them.
void tt_nodes_improved(const sl::XuFitKey& k, int j, const glm::vec3& sigma, glm::vec2 out[3],
                       const AbsorptionSum* terms = nullptr, const PedestalInverse* inverse = nullptr) {
    sl::HsFiber f = fibre_of(k, sigma);
    float theta_d = sl::hs_fit_theta_at(j), sin_td = std::sin(theta_d);
    float eta1 = sl::hs_bravais_eta1(f.eta, sin_td), eta2 = sl::hs_bravais_eta2(f.eta, sin_td);
    glm::vec3 peak = sl::hs_root_contribution(1, 0.0f, eta1, eta2, f.sigma_a, f.eta, sin_td);
    glm::dvec3 energy = (terms ? *terms : tt_energy_terms(f.eta, theta_d)).at(sigma);
    std::optional<PedestalInverse> own;
    if (!inverse) inverse = &own.emplace(sl::hs_tt_lobe_half_range(eta1));
    for (int c = 0; c < 3; ++c) {
        if (!(peak[c] > 0.0f) || !(energy[c] > 0.0)) {
            out[c] = glm::vec2(0.0f, 1.0f);
            continue;
        }
        double s = inverse->width(energy[c] / double(peak[c]));
        double edge = std::exp((std::cos(inverse->half_width) - 1.0) / (s * s));
        out[c] = glm::vec2(float(double(peak[c]) / std::max(1.0 - edge, 1e-12)), float(s));
    }
}

// The TRT layer's index eta* (eta for circular fibres) and its theta_d node.
float trt_layer_eta(const sl::XuFitKey& k, int l, int cos2_size) {
    return cos2_size > 1 ? sl::hs_eta_star(k.eta, k.eccentricity, sl::hs_fit_cos2_at(l, cos2_size)) : k.eta;
}

// xu's improved TRT node: the seed's fit through the exact energy; where eta' > 2 (no caustic) its centre lobe's
// width the exact lobe's standard deviation instead of the width through its peak at phi = 0 (blended in as
// the glints fade, over eta' in [2, 2 + delta_eta], as the seed's width is). There phi(h) is monotone and N_TRT
// spans |phi| <= pi - 4 asin(1/eta') with a sharp peak at 0 and broad shoulders, which the width through the
// peak and energy left at 0.04x the exact 55 degrees out (docs/rendering.md, the improved variant).
void trt_nodes_improved(const sl::XuFitKey& k, int j, const glm::vec3& sigma, int l, int cos2_size, glm::vec4 out[3],
                        const AbsorptionSum* terms = nullptr, const AbsorptionSum* moments = nullptr) {
    float eta = trt_layer_eta(k, l, cos2_size);
    float theta_d = sl::hs_fit_trt_theta_at(j, sl::hs_fit_trt_split(eta));
    sl::HsFiber f = fibre_of(k, sigma);
    glm::dvec3 energy = (terms ? *terms : trt_energy_terms(k, eta, theta_d)).at(sigma);
    sl::HsTrtFit t = sl::hs_xu_trt_fit_energy(f, eta, theta_d, glm::vec3(energy));
    float eta1 = sl::hs_bravais_eta1(eta, std::sin(theta_d));
    if (eta1 >= 2.0f) {
        glm::dvec3 m2 = (moments ? *moments : trt_energy_terms(k, eta, theta_d, true)).at(sigma);
        for (int c = 0; c < 3; ++c)
            if (energy[c] > 0.0 && m2[c] > 0.0)
                t.width_c[c] = sl::hs_xu_trt_centre_width(f, eta1, float(std::sqrt(m2[c] / energy[c])));
    }
    for (int c = 0; c < 3; ++c) out[c] = glm::vec4(t.b1[c], t.e2[c], t.width_c[c], t.phi_star);
}

sl::XuFitKey key_of(const FiberParams& p) { return sl::hs_xu_fit_key(sl::hs_fiber_from(p)); }

// The mirror's node values for one key (and cos 2 phi_h node count), computed on first use.
template <class V>
struct NodeMemo {
    bool valid = false;
    sl::XuFitKey key{};
    int cos2_size = 0;
    std::unordered_map<uint64_t, V> values;

    // The node's value, computed (three sigma nodes at once, the first kept) on first use.
    template <class Compute>
    V get(const sl::XuFitKey& k, int n, uint64_t id, Compute compute) {
        auto& v = for_key(k, n);
        auto it = v.find(id);
        if (it != v.end()) return it->second;
        V three[3];
        compute(three);
        v.emplace(id, three[0]);
        return three[0];
    }

    std::unordered_map<uint64_t, V>& for_key(const sl::XuFitKey& k, int n) {
        if (!valid || !(key == k) || cos2_size != n) {
            values.clear();
            key = k;
            cos2_size = n;
            valid = true;
        }
        return values;
    }
};

uint64_t node_id(int j, int i, int l) { return uint64_t(j) + 64u * (uint64_t(i) + 8192u * uint64_t(l)); }

} // namespace

namespace sl {

glm::vec2 xu_fit_node_TT(const XuFitKey& key, int j, int i) {
    thread_local NodeMemo<glm::vec2> memo;
    return memo.get(key, 1, node_id(j, i, 0),
                    [&](glm::vec2 v[3]) { tt_nodes(key, j, glm::vec3(hs_fit_sigma_at(i)), v); });
}

glm::vec2 xu_fit_node_TT_improved(const XuFitKey& key, int j, int i) {
    thread_local NodeMemo<glm::vec2> memo;
    return memo.get(key, 1, node_id(j, i, 0),
                    [&](glm::vec2 v[3]) { tt_nodes_improved(key, j, glm::vec3(hs_fit_sigma_at(i)), v); });
}

glm::vec4 xu_fit_node_TRT(const XuFitKey& key, int j, int i, int l, int cos2_size) {
    thread_local NodeMemo<glm::vec4> memo;
    return memo.get(key, cos2_size, node_id(j, i, l),
                    [&](glm::vec4 v[3]) { trt_nodes(key, j, glm::vec3(hs_fit_sigma_at(i)), l, cos2_size, v); });
}

glm::vec4 xu_fit_node_TRT_improved(const XuFitKey& key, int j, int i, int l, int cos2_size) {
    thread_local NodeMemo<glm::vec4> memo;
    return memo.get(key, cos2_size, node_id(j, i, l), [&](glm::vec4 v[3]) {
        trt_nodes_improved(key, j, glm::vec3(hs_fit_sigma_at(i)), l, cos2_size, v);
    });
}

} // namespace sl

glm::ivec2 xu_fit_sigma_nodes(const FiberParams& p, const glm::vec3& scale_min, const glm::vec3& scale_max) {
    float lo = INFINITY, hi = 0.0f;
    for (int c = 0; c < 3; ++c) {
        lo = std::min(lo, float(p.sigma_a[size_t(c)]) * std::max(scale_min[c], 0.0f));
        hi = std::max(hi, float(p.sigma_a[size_t(c)]) * std::max(scale_max[c], 0.0f));
    }
    int first = std::max(0, int(std::floor(sl::hs_fit_sigma_index(lo))));
    int last = std::max(first + 1, int(std::ceil(sl::hs_fit_sigma_index(hi))));
    last = std::min(last, sl::kMirrorFitSigmaSize - 1);
    first = std::min(first, last - 1);
    return glm::ivec2(first, last - first + 1);
}

XuFitTables build_xu_fit_tables(const FiberParams& p, const glm::vec3& scale_min, const glm::vec3& scale_max) {
    XuFitTables t;
    glm::ivec2 nodes = xu_fit_sigma_nodes(p, scale_min, scale_max);
    t.sigma_first = nodes.x;
    t.sigma_size = nodes.y;
    t.cos2_size = p.eccentricity != 1.0 ? sl::HS_FIT_COS2_SIZE : 1;
    sl::HsFiber f = sl::hs_fiber_from(p);
    for (int l = 0; l < t.cos2_size; ++l) t.split.push_back(sl::hs_xu_fit_split(f, l));
    sl::XuFitKey key = key_of(p);
    const int nt = sl::HS_FIT_THETA_SIZE, ns = t.sigma_size;
    t.tt.resize(size_t(nt) * ns);
    t.tt_improved.resize(size_t(nt) * ns);
    t.trt.resize(size_t(nt) * ns * t.cos2_size);
    t.trt_improved.resize(size_t(nt) * ns * t.cos2_size);
    // the improved nodes' sigma-independent parts, once a theta_d node (and layer)
    std::vector<AbsorptionSum> tt_terms, trt_terms, trt_moments;
    std::vector<PedestalInverse> tt_inverse;
    for (int j = 0; j < nt; ++j) {
        float theta_d = sl::hs_fit_theta_at(j);
        tt_terms.push_back(tt_energy_terms(key.eta, theta_d));
        tt_inverse.emplace_back(sl::hs_tt_lobe_half_range(sl::hs_bravais_eta1(key.eta, std::sin(theta_d))));
        for (int l = 0; l < t.cos2_size; ++l) {
            float eta = trt_layer_eta(key, l, t.cos2_size);
            float trt_theta = sl::hs_fit_trt_theta_at(j, sl::hs_fit_trt_split(eta));
            trt_terms.push_back(trt_energy_terms(key, eta, trt_theta));
            trt_moments.push_back(sl::hs_bravais_eta1(eta, std::sin(trt_theta)) >= 2.0f
                                      ? trt_energy_terms(key, eta, trt_theta, true)
                                      : AbsorptionSum{});
        }
    }
    for (int i = 0; i < ns; i += 3) {
        int count = std::min(3, ns - i);
        glm::vec3 sigma;
        for (int c = 0; c < 3; ++c) sigma[c] = sl::hs_fit_sigma_at(t.sigma_first + i + std::min(c, count - 1));
        for (int j = 0; j < nt; ++j) {
            glm::vec2 tt[3];
            tt_nodes(key, j, sigma, tt);
            for (int c = 0; c < count; ++c) t.tt[size_t(i + c) * nt + j] = tt[c];
            tt_nodes_improved(key, j, sigma, tt, &tt_terms[size_t(j)], &tt_inverse[size_t(j)]);
            for (int c = 0; c < count; ++c) t.tt_improved[size_t(i + c) * nt + j] = tt[c];
            for (int l = 0; l < t.cos2_size; ++l) {
                glm::vec4 trt[3];
                trt_nodes(key, j, sigma, l, t.cos2_size, trt);
                for (int c = 0; c < count; ++c) t.trt[(size_t(l) * ns + i + c) * nt + j] = trt[c];
                trt_nodes_improved(key, j, sigma, l, t.cos2_size, trt, &trt_terms[size_t(j) * t.cos2_size + l],
                                   &trt_moments[size_t(j) * t.cos2_size + l]);
                for (int c = 0; c < count; ++c) t.trt_improved[(size_t(l) * ns + i + c) * nt + j] = trt[c];
            }
        }
    }
    return t;
}

} // namespace hairshade
