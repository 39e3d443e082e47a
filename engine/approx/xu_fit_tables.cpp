// Builds the fit tables of glsl/hs_xu_fits.glsl and defines the mirror's node values (memoised per thread).
#include "approx/xu_fit_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// The pedestal lobe's energy over its peak, int_{-H}^{H} (g - g_H) / (1 - g_H) with g = e^{(cos psi - 1)/s^2}.
double pedestal_ratio(double s, double half_width) {
    double k = 1.0 / (s * s), edge = std::exp(k * (std::cos(half_width) - 1.0));
    double area = 2.0 * boost::math::quadrature::gauss<double, 32>::integrate(
                            [&](double psi) { return std::exp(k * (std::cos(psi) - 1.0)); }, 0.0, half_width);
    return (area - 2.0 * half_width * edge) / std::max(1.0 - edge, 1e-300);
}

// xu's improved TT node (glsl/hs_xu_improved.glsl): a' (g^c(psi; 0, s^-2) - g^c(H; 0, s^-2)) on |psi| < H through
// the exact peak N_TT(pi) and the exact energy (1/2) int A(1, h) dh (64-point Gauss-Legendre in h, split at the
// Fresnel kink h = eta'' when eta'' < 1), per channel.
void tt_nodes_improved(const sl::XuFitKey& k, int j, const glm::vec3& sigma, glm::vec2 out[3]) {
    sl::HsFiber f = fibre_of(k, sigma);
    float theta_d = sl::hs_fit_theta_at(j), sin_td = std::sin(theta_d);
    float eta1 = sl::hs_bravais_eta1(f.eta, sin_td), eta2 = sl::hs_bravais_eta2(f.eta, sin_td);
    glm::vec3 peak = sl::hs_root_contribution(1, 0.0f, eta1, eta2, f.sigma_a, f.eta, sin_td);
    glm::dvec3 energy(0.0);
    double kink = eta2 < 1.0f ? double(eta2) : 1.0;
    for (double lo_hi : {0.0, 1.0}) {
        double a = lo_hi == 0.0 ? 0.0 : kink, b = lo_hi == 0.0 ? kink : 1.0;
        if (b <= a) continue;
        for (int c = 0; c < 3; ++c)
            energy[c] += boost::math::quadrature::gauss<double, 64>::integrate(
                [&](double h) {
                    glm::vec3 t1 = sl::hs_absorption(f.sigma_a, f.eta, sin_td, float(h), eta1);
                    return double(sl::hs_attenuation(1, float(h), eta1, eta2, t1)[c]);
                },
                a, b); // (1/2) int_{-1}^{1} = int_0^1 (A is even in h)
    }
    double half_width = sl::hs_tt_half_range(eta1);
    for (int c = 0; c < 3; ++c) {
        if (!(peak[c] > 0.0f) || !(energy[c] > 0.0)) {
            out[c] = glm::vec2(0.0f, 1.0f);
            continue;
        }
        double q = energy[c] / double(peak[c]);
        double lo = 1e-3, hi = 20.0; // the ratio grows with s; bisection in log s
        for (int it = 0; it < 30; ++it) {
            double mid = std::sqrt(lo * hi);
            (pedestal_ratio(mid, half_width) < q ? lo : hi) = mid;
        }
        double s = std::sqrt(lo * hi);
        double edge = std::exp((std::cos(half_width) - 1.0) / (s * s));
        out[c] = glm::vec2(float(double(peak[c]) / std::max(1.0 - edge, 1e-12)), float(s));
    }
}

// The exact energy of N_TRT with Marschner's glint rule (glsl/hs_marschner.glsl hs_azimuthal_trt) for index eta:
// (1/2) int A(2, h) keep(phi(2, h)) dh, with the caustic neighbourhood's keep factor, plus the glints' own
// 2 t k_G A(2, h_c) dh_c (each a unit-area wrapped Gaussian of width w_c). The integrand is even in h;
// 64-point Gauss-Legendre on [0, h_c] and [h_c, 1], each split again at the Fresnel kink h = eta''.
glm::dvec3 trt_energy_exact(const sl::HsFiber& f, float eta, float theta_d) {
    float sin_td = std::sin(theta_d);
    float eta1 = sl::hs_bravais_eta1(eta, sin_td), eta2 = sl::hs_bravais_eta2(eta, sin_td);
    sl::HsCaustic c = sl::hs_caustic(eta1, f);
    auto integrand = [&](double h, int ch) {
        glm::vec3 t1 = sl::hs_absorption(f.sigma_a, eta, sin_td, float(h), eta1);
        double a = sl::hs_attenuation(2, float(h), eta1, eta2, t1)[ch];
        double phi = sl::hs_wrap(sl::hs_psi(2, float(h), eta1));
        double y_minus = 0.5 * std::pow(double(sl::hs_wrap(float(phi - c.phi))) / f.w_c, 2.0);
        double y_plus = 0.5 * std::pow(double(sl::hs_wrap(float(phi + c.phi))) / f.w_c, 2.0);
        double keep = ((1.0 - c.t) + c.t * -std::expm1(-y_minus)) * ((1.0 - c.t) + c.t * -std::expm1(-y_plus));
        return a * keep;
    };
    std::vector<double> breaks = {0.0, 1.0};
    if (eta1 < 2.0f) breaks.push_back(double(c.h));
    if (eta2 < 1.0f) breaks.push_back(double(eta2));
    std::sort(breaks.begin(), breaks.end());
    glm::dvec3 e(0.0);
    for (size_t s = 0; s + 1 < breaks.size(); ++s) {
        if (breaks[s + 1] <= breaks[s]) continue;
        for (int ch = 0; ch < 3; ++ch)
            e[ch] += boost::math::quadrature::gauss<double, 64>::integrate([&](double h) { return integrand(h, ch); },
                                                                           breaks[s], breaks[s + 1]);
    }
    glm::vec3 a_c = sl::hs_caustic_attenuation(c, eta1, eta2, eta, sin_td, f);
    double glint_mass = std::erf(kPi / (std::sqrt(2.0) * f.w_c)); // each glint's Gaussian within one period
    for (int ch = 0; ch < 3; ++ch) e[ch] += 2.0 * c.t * f.k_G * a_c[ch] * c.dh * glint_mass;
    return e;
}

void trt_nodes_improved(const sl::XuFitKey& k, int j, const glm::vec3& sigma, int l, int cos2_size, glm::vec4 out[3]) {
    float eta = cos2_size > 1 ? sl::hs_eta_star(k.eta, k.eccentricity, sl::hs_fit_cos2_at(l, cos2_size)) : k.eta;
    float theta_d = sl::hs_fit_trt_theta_at(j, sl::hs_fit_trt_split(eta));
    sl::HsFiber f = fibre_of(k, sigma);
    sl::HsTrtFit t = sl::hs_xu_trt_fit_energy(f, eta, theta_d, glm::vec3(trt_energy_exact(f, eta, theta_d)));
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
    auto& values = memo.for_key(key, 1);
    auto it = values.find(node_id(j, i, 0));
    if (it != values.end()) return it->second;
    glm::vec2 v[3];
    tt_nodes(key, j, glm::vec3(hs_fit_sigma_at(i)), v);
    values.emplace(node_id(j, i, 0), v[0]);
    return v[0];
}

glm::vec2 xu_fit_node_TT_improved(const XuFitKey& key, int j, int i) {
    thread_local NodeMemo<glm::vec2> memo;
    auto& values = memo.for_key(key, 1);
    auto it = values.find(node_id(j, i, 0));
    if (it != values.end()) return it->second;
    glm::vec2 v[3];
    tt_nodes_improved(key, j, glm::vec3(hs_fit_sigma_at(i)), v);
    values.emplace(node_id(j, i, 0), v[0]);
    return v[0];
}

glm::vec4 xu_fit_node_TRT_improved(const XuFitKey& key, int j, int i, int l, int cos2_size) {
    thread_local NodeMemo<glm::vec4> memo;
    auto& values = memo.for_key(key, cos2_size);
    auto it = values.find(node_id(j, i, l));
    if (it != values.end()) return it->second;
    glm::vec4 v[3];
    trt_nodes_improved(key, j, glm::vec3(hs_fit_sigma_at(i)), l, cos2_size, v);
    values.emplace(node_id(j, i, l), v[0]);
    return v[0];
}

glm::vec4 xu_fit_node_TRT(const XuFitKey& key, int j, int i, int l, int cos2_size) {
    thread_local NodeMemo<glm::vec4> memo;
    auto& values = memo.for_key(key, cos2_size);
    auto it = values.find(node_id(j, i, l));
    if (it != values.end()) return it->second;
    glm::vec4 v[3];
    trt_nodes(key, j, glm::vec3(hs_fit_sigma_at(i)), l, cos2_size, v);
    values.emplace(node_id(j, i, l), v[0]);
    return v[0];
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
    for (int i = 0; i < ns; i += 3) {
        int count = std::min(3, ns - i);
        glm::vec3 sigma;
        for (int c = 0; c < 3; ++c) sigma[c] = sl::hs_fit_sigma_at(t.sigma_first + i + std::min(c, count - 1));
        for (int j = 0; j < nt; ++j) {
            glm::vec2 tt[3];
            tt_nodes(key, j, sigma, tt);
            for (int c = 0; c < count; ++c) t.tt[size_t(i + c) * nt + j] = tt[c];
            tt_nodes_improved(key, j, sigma, tt);
            for (int c = 0; c < count; ++c) t.tt_improved[size_t(i + c) * nt + j] = tt[c];
            for (int l = 0; l < t.cos2_size; ++l) {
                glm::vec4 trt[3];
                trt_nodes(key, j, sigma, l, t.cos2_size, trt);
                for (int c = 0; c < count; ++c) t.trt[(size_t(l) * ns + i + c) * nt + j] = trt[c];
                trt_nodes_improved(key, j, sigma, l, t.cos2_size, trt);
                for (int c = 0; c < count; ++c) t.trt_improved[(size_t(l) * ns + i + c) * nt + j] = trt[c];
            }
        }
    }
    return t;
}

} // namespace hairshade
