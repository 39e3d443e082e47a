// The two cheap baselines of glsl/hs_baselines.glsl through the CPU mirror: directional lights through the exact S
// (the reference's convolution in the limit of a narrow light) and Kajiya-Kay (finite, non-negative, normalised,
// darker with absorption).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <glm/geometric.hpp>

#include "glsl_mirror_baselines.h"
#include "mirror_test_util.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"

namespace hairshade {
namespace {

using test::deg;

const sl::HsFrame kFibreFrame{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}; // fibre frame = world

double luminance(const glm::dvec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// A directional light of the SRBF's power is the limit of the convolution I(wo; xi, lambda) as lambda -> 0: against the
// reference's adaptive quadrature the relative difference falls as lambda^2 and is small for a narrow light.
TEST(Baselines, DirectionalIsTheReferenceInTheLimitOfANarrowLight) {
    FiberParams p; // the defaults: brown hair
    sl::HsFiber f = sl::hs_fiber_from(p);
    struct Geometry {
        double theta_o, phi_o, theta_xi, phi_xi;
    };
    // R near its peak, TT from behind, TRT at the side, a grazing view
    const Geometry cases[] = {
        {0.3, 0.2, -0.45, 0.9}, {0.1, 0.0, -0.2, 3.0}, {-0.2, 1.2, 0.1, -0.6}, {0.8, 0.4, -0.5, 2.0}};
    for (const Geometry& g : cases) {
        glm::dvec3 wo = fiber_direction(g.theta_o, g.phi_o), xi = fiber_direction(g.theta_xi, g.phi_xi);
        double previous = 1e30;
        for (double lambda : {0.4, 0.1, 0.03}) {
            glm::dvec3 ref = convolve_reference(p, wo, xi, lambda).lobes.total();
            glm::dvec3 dir = glm::dvec3(sl::hs_shade_srbf_directional(f, kFibreFrame, glm::vec3(wo), glm::vec3(xi),
                                                                      float(lambda), glm::vec3(1.0f), glm::vec3(1.0f)));
            double error = std::abs(luminance(dir) - luminance(ref)) / luminance(ref);
            std::printf(
                "[ baselines ] theta_o %.2f xi (%.2f, %.2f) lambda %.2f: reference %.4g directional %.4g (%.2f%%)\n",
                g.theta_o, g.theta_xi, g.phi_xi, lambda, luminance(ref), luminance(dir), 100.0 * error);
            ASSERT_TRUE(test::finite(dir));
            if (lambda < 0.05) { // measured 0.27% .. 2.1% (the TT lobe from behind, 3.75 deg wide, the largest)
                EXPECT_LT(error, 0.025) << "a narrow light is a directional one";
                // the difference falls as lambda^2 (0.09 from 0.1 to 0.03; measured 0.09 .. 0.13)
                EXPECT_LT(error, 0.2 * previous) << "the difference does not vanish with the light's width";
            }
            previous = error;
        }
    }
}

// The directional baseline is the reference's shading of one direction carrying the light's power (the same exact S).
TEST(Baselines, DirectionalIsTheExactSOfThePower) {
    sl::HsFiber f = sl::hs_fiber_from(FiberParams{});
    glm::vec3 wo = glm::normalize(glm::vec3(0.2f, 0.9f, 0.3f)), xi = glm::normalize(glm::vec3(-0.3f, -0.5f, 0.8f));
    glm::vec3 L(1.0f, 0.5f, 0.25f);
    for (float lambda : {0.1f, 0.5f, 2.0f}) {
        glm::vec3 d = sl::hs_shade_srbf_directional(f, kFibreFrame, wo, xi, lambda, L, glm::vec3(1.0f));
        glm::vec3 e =
            sl::hs_shade_direction_exact(f, kFibreFrame, wo, xi, L * sl::hs_srbf_integral(lambda), glm::vec3(1.0f));
        for (int c = 0; c < 3; ++c) {
            EXPECT_FLOAT_EQ(d[c], e[c]);
        }
        EXPECT_GT(d.x, 0.0f);
    }
}

// Kajiya-Kay over random directions, lights and parameters: finite, never negative.
TEST(Baselines, KajiyaKayIsFiniteAndNonNegative) {
    std::mt19937 rng(16);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), beta(1.0f, 20.0f), sigma(0.0f, 50.0f), lam(0.01f, 8.0f);
    for (int i = 0; i < 20000; ++i) {
        FiberParams p;
        p.beta_R_deg = beta(rng);
        p.alpha_R_deg = 20.0f * u(rng);
        p.sigma_a = {sigma(rng), sigma(rng), sigma(rng)};
        p.eta = 1.6 + 0.4 * u(rng);
        sl::HsFiber f = sl::hs_fiber_from(p);
        glm::vec3 wo(u(rng), u(rng), u(rng)), xi(u(rng), u(rng), u(rng));
        if (glm::length(wo) < 1e-3f || glm::length(xi) < 1e-3f) continue;
        wo = glm::normalize(wo), xi = glm::normalize(xi);
        glm::vec3 c = sl::hs_shade_srbf_kajiya_kay(f, kFibreFrame, wo, xi, lam(rng), glm::vec3(1.0f), glm::vec3(1.0f));
        ASSERT_TRUE(test::finite(c)) << i;
        ASSERT_GE(std::min(c.x, std::min(c.y, c.z)), 0.0f) << i;
    }
}

// The highlights have unit area in theta_h, as Marschner's M_p: integral of S_R over theta_i is 2 E_R / (2 pi), E_R = F0;
// the R highlight peaks at theta_i + theta_o = 2 alpha_R.
TEST(Baselines, KajiyaKayHighlightIsNormalisedAndShifted) {
    FiberParams p;
    sl::HsFiber f = sl::hs_fiber_from(p);
    const double f0 = std::pow((p.eta - 1.0) / (p.eta + 1.0), 2.0), theta_o = 0.2;
    glm::vec3 wo(glm::dvec3(fiber_direction(theta_o, 0.0)));
    auto r_lobe = [&](double theta_i) {
        glm::vec3 wi(glm::dvec3(fiber_direction(theta_i, 1.0)));
        return double(sl::hs_kajiya_kay_lobes(f, wi, wo, 1e-3f, glm::vec3(1, 0, 0)).x);
    };
    double area = test::integrate(r_lobe, -0.5 * kPi, 0.5 * kPi, 1e-8);
    double best = -1.0, best_theta = 0.0;
    for (double theta_i = -1.5; theta_i <= 1.5; theta_i += 1e-3)
        if (r_lobe(theta_i) > best) best = r_lobe(theta_i), best_theta = theta_i;
    EXPECT_NEAR(area * kPi / f0, 1.0, 0.01);
    EXPECT_NEAR(best_theta + theta_o, 2.0 * deg(p.alpha_R_deg), deg(0.5));
}

// Its diffuse colour comes from the absorption: under one light from behind-side, blond > brown > black, and the
// blue channel of brown hair darkest (its sigma_a largest).
TEST(Baselines, KajiyaKayDarkensWithAbsorption) {
    glm::vec3 wo = glm::normalize(glm::vec3(0.1f, 0.8f, 0.5f)), xi = glm::normalize(glm::vec3(-0.2f, -0.4f, 0.9f));
    double previous = 1e30;
    for (double eumelanin : {0.3, 1.3, 8.0}) {
        FiberParams p;
        const double k = eumelanin / 1.3;
        p.sigma_a = {0.54 * k, 0.91 * k, 1.78 * k};
        glm::vec3 c = sl::hs_shade_srbf_kajiya_kay(sl::hs_fiber_from(p), kFibreFrame, wo, xi, 0.3f, glm::vec3(1.0f),
                                                   glm::vec3(0, 1, 1));
        double y = luminance(glm::dvec3(c));
        EXPECT_LT(y, previous) << eumelanin;
        EXPECT_GT(c.x, c.z) << eumelanin;
        previous = y;
    }
}

} // namespace
} // namespace hairshade
