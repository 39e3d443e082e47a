// The exact Marschner model: DESIGN §4 oracle values, root finding, energy, shifts, reciprocity,
// absorption, glints, eccentricity, and NaN-free sweeps through the extremes.
#include <gtest/gtest.h>

#include <cmath>

#include "mirror_test_util.h"
#include "scattering/marschner.h"

namespace hairshade {
namespace {

using test::deg;
using test::integrate;

TEST(Oracle, BravaisEtaPrime) {
    const double theta_d[] = {0, 30, 45, 60, 75};
    const double expected[] = {1.5500, 1.6941, 1.9506, 2.5710, 4.6837};
    for (int i = 0; i < 5; ++i)
        EXPECT_NEAR(sl::hs_bravais_eta1(1.55f, float(std::sin(deg(theta_d[i])))), expected[i], 2e-4) << theta_d[i];
    // eta' reaches 2 at theta_d = 46.86 degrees
    EXPECT_LT(sl::hs_bravais_eta1(1.55f, float(std::sin(deg(46.80)))), 2.0f);
    EXPECT_GT(sl::hs_bravais_eta1(1.55f, float(std::sin(deg(46.92)))), 2.0f);
}

TEST(Oracle, CausticPositionAndAzimuth) {
    const float eta1[] = {1.55f, 1.7f, 1.9f};
    const double hc[] = {0.7297, 0.6083, 0.3606};
    const double phic_deg[] = {18.62, 8.93, 1.49};
    for (int i = 0; i < 3; ++i) {
        float h = sl::hs_caustic_h(eta1[i]);
        EXPECT_NEAR(h, hc[i], 1e-4);
        EXPECT_NEAR(std::abs(sl::hs_dphi_dh(2, h, eta1[i])), 0.0, 1e-4); // it is the caustic
        EXPECT_NEAR(sl::hs_psi(2, h, eta1[i]) * 180.0 / kPi, phic_deg[i], 0.01);
    }
}

TEST(Azimuth, DerivativesMatchFiniteDifferences) {
    for (int p = 0; p <= 2; ++p)
        for (float h : {-0.9f, -0.3f, 0.1f, 0.6f})
            for (float eta1 : {1.55f, 2.4f}) {
                double e = 1e-3;
                double d1 = (sl::hs_psi(p, h + float(e), eta1) - sl::hs_psi(p, h - float(e), eta1)) / (2 * e);
                double d2 = (sl::hs_dphi_dh(p, h + float(e), eta1) - sl::hs_dphi_dh(p, h - float(e), eta1)) / (2 * e);
                EXPECT_NEAR(sl::hs_dphi_dh(p, h, eta1), d1, 2e-3 * std::max(1.0, std::abs(d1)));
                EXPECT_NEAR(sl::hs_d2phi_dh2(p, h, eta1), d2, 5e-3 * std::max(1.0, std::abs(d2)));
            }
}

// N_p(phi) from the root finder against a brute-force scan for roots of phi(p, h) = phi over h.
glm::dvec3 scan_roots(int p, double phi, float eta1, float eta2, glm::vec3 sigma_a, float eta, float sin_td, int& n) {
    const int steps = 40000;
    glm::dvec3 sum(0.0);
    n = 0;
    float target = sl::hs_wrap(float(phi - p * kPi));
    for (int i = 0; i < steps; ++i) {
        float a = -1.0f + 2.0f * float(i) / steps, b = -1.0f + 2.0f * float(i + 1) / steps;
        float fa = sl::hs_psi(p, a, eta1) - target, fb = sl::hs_psi(p, b, eta1) - target;
        if ((fa <= 0) != (fb <= 0) && std::abs(fa - fb) < 1.0f) {
            float h = a - fa * (b - a) / (fb - fa);
            sum += glm::dvec3(sl::hs_root_contribution(p, h, eta1, eta2, sigma_a, eta, sin_td));
            ++n;
        }
    }
    return sum;
}

TEST(Azimuth, RootFinderFindsEveryRoot) {
    glm::vec3 sigma(0.2f, 0.5f, 1.0f);
    for (float sin_td : {0.0f, 0.4f, 0.75f}) {
        float eta1 = sl::hs_bravais_eta1(1.55f, sin_td), eta2 = sl::hs_bravais_eta2(1.55f, sin_td);
        for (int p = 1; p <= 2; ++p)
            for (double phi = -3.1; phi < 3.1; phi += 0.137) {
                int n = 0;
                glm::dvec3 scan = scan_roots(p, phi, eta1, eta2, sigma, 1.55f, sin_td, n);
                glm::dvec3 found(sl::hs_azimuthal_exact(p, float(phi), eta1, eta2, sigma, 1.55f, sin_td));
                EXPECT_NEAR(found.y, scan.y, 2e-3 * std::max(1e-3, scan.y)) << "p " << p << " phi " << phi;
            }
    }
    // TRT has three roots at phi = 0 for sqrt(2) < eta' < 2, one for eta' > 2
    int n = 0;
    scan_roots(2, 0.0, 1.55f, 1.55f, sigma, 1.55f, 0.0f, n);
    EXPECT_EQ(n, 3);
    scan_roots(2, 0.0, 2.3f, 2.3f, sigma, 1.55f, 0.0f, n);
    EXPECT_EQ(n, 1);
}

// The one-solve N_TRT(0) that Xu's TRT fit uses equals the three-interval root sum, and the scan.
TEST(Azimuth, TrtForwardShortcutEqualsEveryRootSum) {
    glm::vec3 sigma(0.2f, 0.5f, 1.0f);
    for (float eta : {1.2f, 1.41f, 1.55f, 1.8f, 1.99f, 2.0f, 2.3f, 2.8f})
        for (float sin_td : {0.0f, 0.3f, 0.6f, 0.85f}) {
            float eta1 = sl::hs_bravais_eta1(eta, sin_td), eta2 = sl::hs_bravais_eta2(eta, sin_td);
            glm::vec3 all = sl::hs_azimuthal_exact(2, 0.0f, eta1, eta2, sigma, eta, sin_td);
            glm::vec3 one = sl::hs_azimuthal_trt_forward(eta1, eta2, sigma, eta, sin_td);
            int n = 0;
            glm::dvec3 scan = scan_roots(2, 0.0, eta1, eta2, sigma, eta, sin_td, n);
            for (int c = 0; c < 3; ++c) {
                EXPECT_NEAR(one[c], all[c], 1e-5f * std::max(all[c], 1e-6f)) << "eta " << eta << " sin_td " << sin_td;
                // (at eta' = 2 the root h = 0 is the caustic: N is singular and the scan's value is its own)
                if (std::abs(eta1 - 2.0f) > 0.02f) {
                    EXPECT_NEAR(one[c], scan[c], 2e-3 * std::max(1e-3, scan[c]))
                        << "eta " << eta << " sin_td " << sin_td;
                }
            }
        }
}

// The integral of N_p over phi equals (1/2) the integral of A(p, h) over h (change of variables, every root).
TEST(Azimuth, EnergyOfEachLobeIsHalfTheAttenuationIntegral) {
    glm::vec3 sigma(0.0f, 0.3f, 1.5f);
    for (float sin_td : {0.0f, 0.5f, 0.8f}) {
        float eta1 = sl::hs_bravais_eta1(1.55f, sin_td), eta2 = sl::hs_bravais_eta2(1.55f, sin_td);
        for (int p = 0; p <= 2; ++p)
            for (int c = 0; c < 3; ++c) {
                // split at TRT's caustics, where N has integrable 1/sqrt singularities
                double pc = p == 2 && eta1 < 2.0f ? std::abs(sl::hs_psi(2, sl::hs_caustic_h(eta1), eta1)) : 1.0;
                auto n = [&](double phi) {
                    return double(sl::hs_azimuthal_exact(p, float(phi), eta1, eta2, sigma, 1.55f, sin_td)[c]);
                };
                double over_phi =
                    integrate(n, -kPi, -pc, 1e-6) + integrate(n, -pc, pc, 1e-6) + integrate(n, pc, kPi, 1e-6);
                double over_h = 0.5 * integrate(
                                          [&](double h) {
                                              glm::vec3 t1 = sl::hs_absorption(sigma, 1.55f, sin_td, float(h), eta1);
                                              return double(sl::hs_attenuation(p, float(h), eta1, eta2, t1)[c]);
                                          },
                                          -1.0, 1.0, 1e-9);
                EXPECT_NEAR(over_phi / over_h, 1.0, 3e-3) << "p " << p << " sin_td " << sin_td << " c " << c;
            }
    }
}

TEST(Physics, FresnelAndAbsorptionBasics) {
    // normal incidence at theta_d = 0: ((eta - 1)/(eta + 1))^2
    EXPECT_NEAR(sl::hs_fresnel(1.55f, 1.55f, 0.0f), std::pow(0.55 / 2.55, 2), 1e-6);
    // the parallel term reflects totally when eta'' < 1 (|theta_d| > 57.2 degrees at eta = 1.55)
    float s = float(std::sin(deg(60.0)));
    float eta2 = sl::hs_bravais_eta2(1.55f, s);
    EXPECT_LT(eta2, 1.0f);
    EXPECT_EQ(sl::hs_fresnel_par(eta2, 0.99f), 1.0f);
    EXPECT_GT(sl::hs_bravais_eta2(1.55f, float(std::sin(deg(57.0)))), 1.0f);
    // absorption is the chord: 2 radii through the centre at theta_d = 0
    glm::vec3 t = sl::hs_absorption(glm::vec3(0.5f), 1.55f, 0.0f, 0.0f, 1.55f);
    EXPECT_NEAR(t.x, std::exp(-1.0), 1e-6);
    // and shorter off centre: chord 2 cos gamma_t
    glm::vec3 t_off = sl::hs_absorption(glm::vec3(0.5f), 1.55f, 0.0f, 0.9f, 1.55f);
    EXPECT_NEAR(t_off.x, std::exp(-0.5 * 2.0 * std::sqrt(1.0 - std::pow(0.9 / 1.55, 2))), 1e-6);
}

// theta_i of the largest lobe value for theta_o, with the light at phi_i = 0 and the viewer at phi_o.
double argmax_theta_i(int lobe, const FiberParams& p, double theta_o, double phi_o) {
    double best = -1.0, arg = 0.0;
    for (double t = -1.5; t <= 1.5; t += 0.001) {
        double v = marschner_S(p, fiber_direction(t, 0.0), fiber_direction(theta_o, phi_o)).lobe(lobe).g;
        if (v > best) best = v, arg = t;
    }
    return arg;
}

// u = +x points root to tip: R's highlight lies toward the root (theta_h = alpha_R < 0), TRT's toward
// the tip (DESIGN §3 pins this).
TEST(Physics, RShiftsTowardRootTrtTowardTip) {
    FiberParams p;
    double r = argmax_theta_i(0, p, 0.0, 0.3), trt = argmax_theta_i(2, p, 0.0, 0.3);
    EXPECT_NEAR(0.5 * r, deg(p.alpha_R_deg), deg(0.6));
    EXPECT_LT(r, 0.0);
    EXPECT_GT(trt, 0.0);
    EXPECT_NEAR(0.5 * trt, -1.5 * deg(p.alpha_R_deg), deg(1.5));
    EXPECT_GT(argmax_theta_i(1, p, 0.0, kPi), 0.0); // TT at -alpha_R/2
}

TEST(Physics, ReciprocityHolds) {
    FiberParams p;
    p.eccentricity = 0.9;
    for (double ti : {-1.2, -0.3, 0.4})
        for (double to : {-0.7, 0.1, 1.3})
            for (double pi : {-2.0, 0.3})
                for (double po : {-0.2, 2.8}) {
                    glm::dvec3 wi = fiber_direction(ti, pi), wo = fiber_direction(to, po);
                    glm::dvec3 a = marschner_S(p, wi, wo).total(), b = marschner_S(p, wo, wi).total();
                    EXPECT_NEAR(a.g, b.g, 1e-4 * std::max(1e-3, a.g));
                }
}

// The lobes' energies at theta_d = 0 behave as Marschner's model says: R is Fresnel only (independent
// of absorption, about the mean reflectance), TT and TRT fall with absorption, TT dominates clear hair,
// and with no absorption the three lobes carry less than all the light.
TEST(Physics, LobeEnergiesBehave) {
    auto energy = [](int p, float sigma) {
        return integrate(
            [&](double phi) {
                return double(sl::hs_azimuthal_exact(p, float(phi), 1.55f, 1.55f, glm::vec3(sigma), 1.55f, 0.0f).x);
            },
            -kPi, kPi, 1e-7);
    };
    double r0 = energy(0, 0.0f), r1 = energy(0, 2.0f);
    EXPECT_NEAR(r0, r1, 1e-9);
    EXPECT_GT(r0, 0.04);
    EXPECT_LT(r0, 0.12);
    double tt0 = energy(1, 0.0f), tt1 = energy(1, 0.5f), tt2 = energy(1, 2.0f);
    double trt0 = energy(2, 0.0f), trt1 = energy(2, 0.5f);
    EXPECT_GT(tt0, tt1);
    EXPECT_GT(tt1, tt2);
    EXPECT_GT(trt0, trt1);
    EXPECT_GT(tt0, trt0);
    EXPECT_GT(tt0, r0);
    EXPECT_LT(r0 + tt0 + trt0, 1.0);
    EXPECT_GT(r0 + tt0 + trt0, 0.8);
}

TEST(Glint, CausticRemovedAndGlintScalesWithKG) {
    FiberParams p;
    sl::HsFiber f = sl::hs_fiber_from(p);
    float phi_c = sl::hs_caustic(1.55f, f).phi;
    glm::vec3 at_c = sl::hs_azimuthal_trt(phi_c, 1.55f, 0.0f, f);
    EXPECT_TRUE(test::finite(at_c));
    f.k_G = 3.0f;
    glm::vec3 at_c3 = sl::hs_azimuthal_trt(phi_c, 1.55f, 0.0f, f);
    EXPECT_NEAR(at_c3.x / at_c.x, 3.0, 0.05); // the singular part is removed: what is left is the glint
    f.k_G = 0.0f;
    EXPECT_LT(sl::hs_azimuthal_trt(phi_c, 1.55f, 0.0f, f).x, 1e-3f * at_c.x);
}

// The glint fades out as eta' crosses 2 .. 2 + delta_eta and stays continuous at eta' = 2.
TEST(Glint, FadesAcrossEtaPrimeTwo) {
    FiberParams p;
    sl::HsFiber f = sl::hs_fiber_from(p);
    EXPECT_EQ(sl::hs_caustic(1.9f, f).t, 1.0f);
    EXPECT_NEAR(sl::hs_caustic(2.0f + 0.5f * f.delta_eta, f).t, 0.5f, 1e-6);
    EXPECT_EQ(sl::hs_caustic(2.0f + f.delta_eta, f).t, 0.0f);
    // N_TRT near phi = 0 just below and just above eta' = 2 (at theta_d with eta'(theta_d) = 2 -/+ eps)
    auto n_trt = [&](float eta1_target) {
        // eta such that eta'(theta_d = 0) = target
        return sl::hs_azimuthal_trt(0.05f, eta1_target, 0.0f, f).x;
    };
    EXPECT_NEAR(n_trt(1.999f) / n_trt(2.001f), 1.0, 0.05);
}

TEST(Eccentricity, OnlyTrtChangesAndRoundFibreIsEta) {
    EXPECT_FLOAT_EQ(sl::hs_eta_star(1.55f, 1.0f, 0.3f), 1.55f);
    EXPECT_NEAR(sl::hs_eta_star(1.55f, 0.85f, 1.0f), 2 * 0.55 * 0.85 * 0.85 - 1.55 + 2, 1e-6);
    FiberParams round, oval;
    oval.eccentricity = 0.85;
    glm::dvec3 wi = fiber_direction(0.2, 0.4), wo = fiber_direction(-0.1, 2.9);
    Lobes a = marschner_S(round, wi, wo), b = marschner_S(oval, wi, wo);
    EXPECT_EQ(a.R, b.R);
    EXPECT_EQ(a.TT, b.TT);
    EXPECT_NE(a.TRT, b.TRT);
}

// No NaN or Inf anywhere in a sweep through the extremes (DESIGN §4.10).
TEST(Sweep, ExactModelIsFiniteAtTheExtremes) {
    const double thetas[] = {-kPi / 2, -1.5707, -1.55, -0.8, 0.0, 0.81, 1.55, 1.5707, kPi / 2};
    const double phis[] = {-kPi, -3.0, -0.3, 0.0, 1e-6, 0.32, kPi};
    for (double beta : {1.0, 20.0})
        for (double sigma : {0.0, 20.0})
            for (double a : {0.85, 1.15})
                for (double eta : {1.2, 2.0}) {
                    FiberParams p;
                    p.beta_R_deg = beta;
                    p.sigma_a = {sigma, sigma, sigma};
                    p.eccentricity = a;
                    p.eta = eta;
                    for (double ti : thetas)
                        for (double to : thetas)
                            for (double phi : phis) {
                                Lobes s = marschner_S(p, fiber_direction(ti, 0.0), fiber_direction(to, phi));
                                ASSERT_TRUE(test::finite(s.total()))
                                    << "beta " << beta << " sigma " << sigma << " a " << a << " eta " << eta << " ti "
                                    << ti << " to " << to << " phi " << phi;
                                ASSERT_GE(s.total().x, 0.0);
                            }
                }
}

} // namespace
} // namespace hairshade
