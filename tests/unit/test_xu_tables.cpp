// Xu's tables against direct integration between their nodes, the eccentricity average through C_2,
// and the Taylor expansions of T and T^2 where they are used (seed §3.1, §3.3-3.5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "approx/xu_tables.h"
#include "mirror_test_util.h"

namespace hairshade {
namespace {

using test::integrate;

TEST(XuTables, CkAtNodesIsExactAndDirectMatchesQuadrature) {
    const XuTables& t = xu_tables();
    // direct means against plain quadrature
    for (int k : {0, 1, 2, 5})
        for (double kappa : {0.0, 0.5, 30.0})
            for (double phi : {0.0, 1.0, 3.0}) {
                double num = integrate(
                    [&](double x) {
                        return std::pow(std::abs(std::cos(0.5 * (phi - x))), k) * std::exp(kappa * (std::cos(x) - 1.0));
                    },
                    -kPi, kPi);
                double den = integrate([&](double x) { return std::exp(kappa * (std::cos(x) - 1.0)); }, -kPi, kPi);
                EXPECT_NEAR(ck_direct(k, kappa, phi), num / den, 3e-6); // 32-point rule per piece
            }
    // the texel at a node returns the node's value
    float v = sample_ck(t, 3, sl::hs_ck_coord(float(ck_kappa_at_node(10)), float(ck_phi_at_node(20))));
    EXPECT_NEAR(v, ck_direct(3, ck_kappa_at_node(10), ck_phi_at_node(20)), 1e-5);
}

// The worst interpolation error half-way between nodes (in both axes), printed so that a change of
// resolution shows its effect; the bound is what the chosen resolution achieves.
TEST(XuTables, CkInterpolationErrorBetweenNodes) {
    const XuTables& t = xu_tables();
    double worst = 0.0;
    for (int k = 0; k < sl::HS_CK_ORDERS; ++k)
        for (int i = 0; i + 1 < sl::HS_CK_SIGMA_SIZE; ++i)
            for (int j = 0; j + 1 < sl::HS_CK_PHI_SIZE; ++j) {
                double tm = (i + 0.5) / (sl::HS_CK_SIGMA_SIZE - 1);
                double sigma = std::tan(0.5 * kPi * tm);
                double kappa = 1.0 / (sigma * sigma);
                double phi = kPi * (j + 0.5) / (sl::HS_CK_PHI_SIZE - 1);
                double table = sample_ck(t, k, sl::hs_ck_coord(float(kappa), float(phi)));
                worst = std::max(worst, std::abs(table - ck_direct(k, kappa, phi)));
            }
    std::printf("C_k table %dx%dx%d: worst mid-node error %.2e\n", sl::HS_CK_SIGMA_SIZE, sl::HS_CK_PHI_SIZE,
                sl::HS_CK_ORDERS, worst);
    EXPECT_LT(worst, 3e-3); // measured 2.6e-3: the kink of |cos|^k at Phi = pi under narrow lights
}

// Errors relative to max(K_0 here, K_0 at theta_d = 0), the scale of the lobe's energy: K^TT falls to
// 0 as theta_d -> 90 degrees, where a relative error of a vanishing value says nothing. The worst
// cells are K^TRT at eta* ~ 1.07 (eta = 1.2 with a = 0.85) and theta_d > 70 degrees, where internal
// total reflection makes K^TRT grow steeply. Beyond theta_d = 85 degrees (1/cos^2 > 130, where the
// model itself is unreliable, DESIGN §4.10) K drops to 0 within a cell and the error reaches 12%.
TEST(XuTables, KInterpolationErrorBetweenNodes) {
    const XuTables& t = xu_tables();
    double worst_tt = 0.0, worst_trt = 0.0;
    for (int i = 0; i + 1 < sl::HS_K_ETA_SIZE; i += 2)
        for (int j = 0; j + 1 < sl::HS_K_THETA_SIZE; j += 2) {
            double eta = 0.5 * (k_eta_at_node(i) + k_eta_at_node(i + 1));
            double td = 0.5 * (k_theta_at_node(j) + k_theta_at_node(j + 1));
            if (td > 85.0 * kPi / 180.0) continue; // see below
            glm::vec2 uv = sl::hs_k_coord(float(eta), float(td));
            glm::dvec3 tt = k_tt_direct(eta, td), trt = k_trt_direct(eta, td);
            double tt_scale = std::max(tt.x, k_tt_direct(eta, 0.0).x),
                   trt_scale = std::max(trt.x, k_trt_direct(eta, 0.0).x);
            glm::dvec3 st(sample_k(t.k_tt, uv)), sr(sample_k(t.k_trt, uv));
            for (int c = 0; c < 3; ++c) {
                worst_tt = std::max(worst_tt, std::abs(st[c] - tt[c]) / tt_scale);
                worst_trt = std::max(worst_trt, std::abs(sr[c] - trt[c]) / trt_scale);
            }
        }
    std::printf("K tables %dx%d: worst mid-node error relative to the lobe's K_0: TT %.2e, TRT %.2e\n",
                sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE, worst_tt, worst_trt);
    EXPECT_LT(worst_tt, 1.5e-2);
    EXPECT_LT(worst_trt, 4e-2);
}

TEST(XuTables, KMatchesTheDefinition) {
    // K^TT_0 at theta_d = 0 is the integral of (1 - F)^2 over h
    double eta = 1.55;
    double direct = integrate(
        [&](double h) {
            double f = sl::hs_fresnel(1.55f, 1.55f, float(h));
            return (1 - f) * (1 - f);
        },
        -1.0, 1.0, 1e-9);
    EXPECT_NEAR(k_tt_direct(eta, 0.0).x / direct, 1.0, 1e-5);
    // K^TRT_k at a tilted fibre: the integral of (1 - F)^2 F_inner h^k, F_inner at gamma_t with 1/eta', 1/eta''
    double td = 0.7;
    float s = float(std::sin(td));
    float e1 = sl::hs_bravais_eta1(1.55f, s), e2 = sl::hs_bravais_eta2(1.55f, s);
    for (int k = 0; k < 3; ++k) {
        double trt = integrate(
            [&](double h) {
                double f = sl::hs_fresnel_perp(e1, float(std::abs(h))) * 0.5 +
                           sl::hs_fresnel_par(e2, float(std::abs(h))) * 0.5;
                double sin_t = std::abs(h) / e1;
                double fi =
                    0.5 * (sl::hs_fresnel_perp(1.0f / e1, float(sin_t)) + sl::hs_fresnel_par(1.0f / e2, float(sin_t)));
                return (1 - f) * (1 - f) * fi * std::pow(h, 2 * k);
            },
            -1.0, 1.0, 1e-9);
        EXPECT_NEAR(k_trt_direct(1.55, td)[k] / trt, 1.0, 1e-4) << k;
    }
}

// seed §3.5: the light-averaged cos 2 phi_h from C_2 equals the closed form cos(Phi') I1(k)/I0(k).
TEST(XuTables, EccentricityAverageThroughC2) {
    for (double kappa : {0.05, 1.0, 10.0, 200.0})
        for (double phi_sum : {0.0, 0.8, 2.5, -1.7}) {
            float mean_c2 = sl::hs_table_C(2, sl::hs_ck_coord(float(kappa), float(phi_sum)));
            double closed = std::cos(phi_sum) * std::cyl_bessel_i(1.0, kappa) / std::cyl_bessel_i(0.0, kappa);
            EXPECT_NEAR(2.0 * mean_c2 - 1.0, closed, 2e-3) << kappa << " " << phi_sum;
        }
}

// The Taylor expansion of T (and T^2 with twice the path) in h, integrated against (1 - F)^2 as in
// the energy of seed §3.3: accurate while the optical depth s = 2 sigma_a / cos theta_t is small, and
// failing as it grows (the report shows where).
double taylor_energy_error(float s, float eta1) {
    glm::vec3 a0, a2, a4;
    sl::hs_absorption_taylor(glm::vec3(s), eta1, a0, a2, a4);
    auto w = [&](double h) {
        double f = sl::hs_fresnel(eta1, eta1, float(h));
        return (1 - f) * (1 - f);
    };
    double exact =
        integrate([&](double h) { return w(h) * std::exp(-s * std::sqrt(1 - h * h / (eta1 * eta1))); }, -1, 1);
    double taylor = integrate([&](double h) { return w(h) * (a0.x + a2.x * h * h + a4.x * h * h * h * h); }, -1, 1);
    return std::abs(taylor / exact - 1.0);
}

TEST(XuTables, TaylorExpansionsOfAbsorptionWhereUsed) {
    // measured: 1.5e-4, 1.4e-3, 5.0e-3, 2.2e-2 at s = 0.2, 1, 2, 4 (eta' = 1.55); 2.7e-4 at s = 2, eta' = 2.5
    EXPECT_LT(taylor_energy_error(0.2f, 1.55f), 3e-4);
    EXPECT_LT(taylor_energy_error(1.0f, 1.55f), 2e-3);
    EXPECT_LT(taylor_energy_error(2.0f, 1.55f), 7e-3);
    EXPECT_LT(taylor_energy_error(4.0f, 1.55f), 3e-2);
    EXPECT_LT(taylor_energy_error(2.0f, 2.5f), 5e-4);  // larger eta': shorter range of gamma_t
    EXPECT_GT(taylor_energy_error(10.0f, 1.55f), 0.1); // where it fails: dark hair (sigma_a >~ 5)
    // pointwise at the centre the expansion is exact
    glm::vec3 a0, a2, a4;
    sl::hs_absorption_taylor(glm::vec3(0.7f), 1.55f, a0, a2, a4);
    EXPECT_NEAR(a0.x, std::exp(-0.7), 1e-6);
}

} // namespace
} // namespace hairshade
