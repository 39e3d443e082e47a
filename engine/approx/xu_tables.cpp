// Builds and samples the tables of Xu's approximation; defines the mirror's host table lookups.
#include "approx/xu_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include <boost/math/quadrature/gauss.hpp>

#include "glsl_mirror.h"
#include "constants.h"

namespace hairshade {

namespace {

using Gauss32 = boost::math::quadrature::gauss<double, 32>;

// Integral of f over [a, b] by 32-point Gauss-Legendre.
template <class F>
auto gauss32(F f, double a, double b) {
    return Gauss32::integrate(f, a, b);
}

template <class T>
T lerp(const T& a, const T& b, float t) {
    return a + (b - a) * t;
}

// GL_LINEAR on an nx x ny texel grid (x fastest) with clamp-to-edge.
template <class T>
T bilinear(const T* data, int nx, int ny, glm::vec2 uv) {
    int x0, x1, y0, y1;
    float wx, wy;
    linear_taps(uv.x, nx, x0, x1, wx);
    linear_taps(uv.y, ny, y0, y1, wy);
    T a = lerp(data[y0 * nx + x0], data[y0 * nx + x1], wx);
    T b = lerp(data[y1 * nx + x0], data[y1 * nx + x1], wx);
    return lerp(a, b, wy);
}

// (K_0, K_2, K_4) of integrand(h) = weight(h) h^k over [-1, 1], by symmetry 2 x [0, 1], split at the
// Fresnel kink and mapped by h = sin(gamma). The only kink is the external parallel term's total
// reflection at h = eta'' when eta'' < 1; internal total reflection would need h >= eta'/eta'' >= 1.
template <class W>
glm::dvec3 k_moments(W weight, double eta2) {
    double breaks[3] = {0.0, 1.0, 1.0};
    int n = 1;
    if (eta2 < 1.0) breaks[n++] = eta2;
    breaks[n++] = 1.0;
    glm::dvec3 sum(0.0);
    for (int s = 0; s + 1 < n; ++s) {
        double g0 = std::asin(breaks[s]);
        double g1 = std::asin(breaks[s + 1]);
        if (g1 <= g0) continue;
        for (int c = 0; c < 3; ++c) {
            sum[c] += gauss32(
                [&](double g) {
                    double h = std::sin(g);
                    return weight(h) * std::pow(h, 2 * c) * std::cos(g);
                },
                g0, g1);
        }
    }
    return 2.0 * sum;
}

glm::dvec3 k_direct(double eta, double theta_d, bool trt) {
    float sin_td = float(std::sin(theta_d));
    float eta1 = sl::hs_bravais_eta1(float(eta), sin_td);
    float eta2 = sl::hs_bravais_eta2(float(eta), sin_td);
    // A(p, h) without absorption: (1 - F)^2, times F_inner for TRT
    auto weight = [&](double h) {
        return double(sl::hs_attenuation(trt ? 2 : 1, float(h), eta1, eta2, glm::vec3(1.0f)).x);
    };
    return k_moments(weight, eta2);
}

} // namespace

void linear_taps(float u, int size, int& i0, int& i1, float& w) {
    float x = u * float(size) - 0.5f;
    float fl = std::floor(x);
    w = x - fl;
    i0 = std::min(std::max(int(fl), 0), size - 1);
    i1 = std::min(std::max(int(fl) + 1, 0), size - 1);
}

double ck_kappa_at_node(int i) {
    double t = double(i) / double(sl::HS_CK_SIGMA_SIZE - 1);
    if (i == 0) return std::numeric_limits<double>::infinity();
    double sigma = std::tan(0.5 * kPi * t);
    return i == sl::HS_CK_SIGMA_SIZE - 1 ? 0.0 : 1.0 / (sigma * sigma);
}

double ck_phi_at_node(int j) { return kPi * double(j) / double(sl::HS_CK_PHI_SIZE - 1); }

double k_eta_at_node(int i) {
    return sl::HS_K_ETA_MIN + (sl::HS_K_ETA_MAX - sl::HS_K_ETA_MIN) * double(i) / double(sl::HS_K_ETA_SIZE - 1);
}

double k_theta_at_node(int j) { return sl::HS_K_THETA_MAX * double(j) / double(sl::HS_K_THETA_SIZE - 1); }

double ck_direct(int k, double kappa, double phi) {
    if (std::isinf(kappa)) return std::pow(std::abs(std::cos(0.5 * phi)), k);
    // The kernel is negligible beyond 12 standard deviations; the integrand has a kink where
    // cos((Phi - x)/2) = 0, at x = Phi -/+ pi.
    double half = kappa > 0.0 ? std::min(kPi, 12.0 / std::sqrt(kappa)) : kPi;
    double kink = std::remainder(phi - kPi, 2.0 * kPi);
    double pieces[3] = {-half, half, half};
    int n = 2;
    if (kink > -half && kink < half) {
        pieces[1] = kink;
        pieces[2] = half;
        n = 3;
    }
    double num = 0.0;
    double den = 0.0;
    for (int s = 0; s + 1 < n; ++s) {
        num += gauss32(
            [&](double x) {
                return std::pow(std::abs(std::cos(0.5 * (phi - x))), k) * std::exp(kappa * (std::cos(x) - 1.0));
            },
            pieces[s], pieces[s + 1]);
        den += gauss32([&](double x) { return std::exp(kappa * (std::cos(x) - 1.0)); }, pieces[s], pieces[s + 1]);
    }
    return num / den;
}

void r_fit_direct(double eta, double theta_d, double c[6]) {
    float sin_td = float(std::sin(theta_d));
    float eta1 = sl::hs_bravais_eta1(float(eta), sin_td);
    float eta2 = sl::hs_bravais_eta2(float(eta), sin_td);
    // normal equations of min int (x F - x P(x))^2 dphi, 256 midpoints in phi
    double a[6][7] = {};
    const int n = 256;
    for (int i = 0; i < n; ++i) {
        double phi = (i + 0.5) * kPi / n;
        double x = std::cos(0.5 * phi);
        double f = sl::hs_fresnel(eta1, eta2, float(std::sin(0.5 * phi)));
        double pw[6] = {1.0};
        for (int j = 1; j < 6; ++j) pw[j] = pw[j - 1] * x;
        for (int r = 0; r < 6; ++r) {
            a[r][6] += x * x * pw[r] * f;
            for (int q = 0; q < 6; ++q) a[r][q] += x * x * pw[r] * pw[q];
        }
    }
    for (int col = 0; col < 6; ++col) { // Gaussian elimination with partial pivoting
        int piv = col;
        for (int r = col + 1; r < 6; ++r)
            if (std::abs(a[r][col]) > std::abs(a[piv][col])) piv = r;
        for (int q = 0; q < 7; ++q) std::swap(a[col][q], a[piv][q]);
        for (int r = col + 1; r < 6; ++r) {
            double m = a[r][col] / a[col][col];
            for (int q = col; q < 7; ++q) a[r][q] -= m * a[col][q];
        }
    }
    for (int r = 5; r >= 0; --r) {
        double v = a[r][6];
        for (int q = r + 1; q < 6; ++q) v -= a[r][q] * c[q];
        c[r] = v / a[r][r];
    }
}

double vm_partial_direct(double kappa, double x) {
    if (std::isinf(kappa)) return x > 0.0 ? 0.5 : 0.0;
    double total = kappa > 0.0
                       ? 2.0 * gauss32([&](double t) { return std::exp(kappa * (std::cos(t) - 1.0)); }, 0.0, kPi)
                       : 2.0 * kPi;
    // the kernel is negligible beyond 12 standard deviations
    double end = kappa > 0.0 ? std::min(x, 12.0 / std::sqrt(kappa)) : x;
    double part = 0.0;
    const int pieces = 8;
    for (int s = 0; s < pieces; ++s)
        part += gauss32([&](double t) { return std::exp(kappa * (std::cos(t) - 1.0)); }, end * s / pieces,
                        end * (s + 1) / pieces);
    return part / total;
}

glm::dvec3 k_tt_direct(double eta, double theta_d) { return k_direct(eta, theta_d, false); }
glm::dvec3 k_trt_direct(double eta, double theta_d) { return k_direct(eta, theta_d, true); }

XuTables build_xu_tables() {
    XuTables t;
    const int ns = sl::HS_CK_SIGMA_SIZE, np = sl::HS_CK_PHI_SIZE, nk = sl::HS_CK_ORDERS;
    t.ck.resize(size_t(ns) * np * nk);
    std::fill(t.ck.begin(), t.ck.begin() + size_t(ns) * np, 1.0f); // k = 0: the mean of 1
    for (int k = 1; k < nk; ++k)
        for (int j = 0; j < np; ++j)
            for (int i = 0; i < ns; ++i)
                t.ck[(size_t(k) * np + j) * ns + i] = float(ck_direct(k, ck_kappa_at_node(i), ck_phi_at_node(j)));
    const int ne = sl::HS_K_ETA_SIZE, nt = sl::HS_K_THETA_SIZE;
    t.k_tt.resize(size_t(ne) * nt);
    t.k_trt.resize(size_t(ne) * nt);
    for (int j = 0; j < nt; ++j)
        for (int i = 0; i < ne; ++i) {
            t.k_tt[size_t(j) * ne + i] = glm::vec3(k_tt_direct(k_eta_at_node(i), k_theta_at_node(j)));
            t.k_trt[size_t(j) * ne + i] = glm::vec3(k_trt_direct(k_eta_at_node(i), k_theta_at_node(j)));
        }
    t.r_fit.resize(2 * size_t(ne) * nt);
    for (int j = 0; j < nt; ++j)
        for (int i = 0; i < ne; ++i) {
            double c[6];
            r_fit_direct(k_eta_at_node(i), k_theta_at_node(j), c);
            t.r_fit[size_t(j) * ne + i] = glm::vec4(c[0], c[1], c[2], c[3]);
            t.r_fit[size_t(ne) * nt + size_t(j) * ne + i] = glm::vec4(c[4], c[5], 0.0, 0.0);
        }
    t.vm_partial.resize(size_t(ns) * np);
    for (int j = 0; j < np; ++j)
        for (int i = 0; i < ns; ++i)
            t.vm_partial[size_t(j) * ns + i] = float(vm_partial_direct(ck_kappa_at_node(i), ck_phi_at_node(j)));
    return t;
}

const XuTables& xu_tables() {
    static std::once_flag once;
    static XuTables tables;
    std::call_once(once, [] { tables = build_xu_tables(); });
    return tables;
}

float sample_ck(const XuTables& t, int k, glm::vec2 uv) {
    const int ns = sl::HS_CK_SIGMA_SIZE, np = sl::HS_CK_PHI_SIZE;
    return bilinear(t.ck.data() + size_t(k) * np * ns, ns, np, uv);
}

glm::vec3 sample_k(const std::vector<glm::vec3>& table, glm::vec2 uv) {
    return bilinear(table.data(), sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE, uv);
}

namespace sl {

float hs_table_C(int k, glm::vec2 uv) { return sample_ck(xu_tables(), k, uv); }
glm::vec4 hs_table_C4(int group, glm::vec2 uv) {
    glm::vec4 v(0.0f);
    for (int c = 0; c < 4; ++c) {
        int k = 4 * group + c + 1;
        if (k < HS_CK_ORDERS) v[c] = sample_ck(xu_tables(), k, uv);
    }
    return v;
}
glm::vec3 hs_table_K_TT(glm::vec2 uv) { return sample_k(xu_tables().k_tt, uv); }
glm::vec3 hs_table_K_TRT(glm::vec2 uv) { return sample_k(xu_tables().k_trt, uv); }
glm::vec4 hs_table_R_fit(int group, glm::vec2 uv) {
    const size_t layer = size_t(HS_K_ETA_SIZE) * HS_K_THETA_SIZE * size_t(group);
    return bilinear(xu_tables().r_fit.data() + layer, HS_K_ETA_SIZE, HS_K_THETA_SIZE, uv);
}
float hs_table_vm_partial(glm::vec2 uv) {
    return bilinear(xu_tables().vm_partial.data(), HS_CK_SIGMA_SIZE, HS_CK_PHI_SIZE, uv);
}

} // namespace sl

} // namespace hairshade
