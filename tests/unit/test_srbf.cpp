// Gaussian SRBF identities of seed §1 and §3 (with DESIGN §4's corrections) against direct integration.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "mirror_test_util.h"
#include "reference/adaptive_quadrature.h"
#include "reference/convolution.h"
#include "srbf/srbf.h"

namespace hairshade {
namespace {

// Integral over the sphere of f by nested adaptive quadrature in (theta, phi), break points at the lights.
template <class F>
double sphere_integral(F f, std::vector<double> theta_breaks) {
    QuadratureSettings s;
    s.rel_tol = 1e-8;
    s.max_pieces = 200;
    auto outer = [&](double theta) {
        auto inner = [&](double phi) {
            glm::dvec3 w(std::sin(theta), std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi));
            return Values<1>{f(w) * std::cos(theta)};
        };
        return integrate_adaptive<1>(inner, -kPi, kPi, {-0.5, 0.0, 0.5}, s);
    };
    return integrate_adaptive<1>(outer, -kPi / 2, kPi / 2, theta_breaks, s)[0];
}

TEST(Srbf, SphereVolumeAndHarmonicDimensionCorrected) {
    EXPECT_NEAR(sphere_volume(1), 2.0 * kPi, 1e-12);
    EXPECT_NEAR(sphere_volume(2), 4.0 * kPi, 1e-12); // the seed's (2 pi)^{3/2}/Gamma(3/2) gives 17.77
    EXPECT_NEAR(sphere_volume(3), 2.0 * kPi * kPi, 1e-12);
    for (int l = 0; l < 12; ++l) {
        EXPECT_NEAR(harmonic_dimension(2, l), 2.0 * l + 1.0, 1e-9);
        EXPECT_NEAR(harmonic_dimension(1, l), l == 0 ? 1.0 : 2.0, 1e-9);
        EXPECT_NEAR(harmonic_dimension(3, l), (l + 1.0) * (l + 1.0), 1e-9);
    }
}

TEST(Srbf, LeadingSignDecaysAwayFromCentre) {
    glm::dvec3 xi(0.0, 1.0, 0.0);
    EXPECT_NEAR(srbf_eval(xi, xi, 0.3), 1.0, 1e-7);
    EXPECT_LT(srbf_eval(glm::dvec3(0.0, 0.0, 1.0), xi, 0.3), 1e-9);
}

TEST(Srbf, IntegralMatchesQuadrature) {
    for (double lambda : {0.05, 0.2, 0.7, 2.0}) {
        glm::dvec3 xi = glm::normalize(glm::dvec3(0.3, 0.8, -0.5));
        double theta = std::asin(xi.x);
        double numeric = sphere_integral([&](const glm::dvec3& w) { return srbf_eval(w, xi, lambda); },
                                         {theta - lambda, theta, theta + lambda});
        EXPECT_NEAR(srbf_integral(lambda) / numeric, 1.0, 1e-5) << lambda;
    }
}

TEST(Srbf, ProductIsScaledSrbf) {
    glm::dvec3 a = glm::normalize(glm::dvec3(0.2, 1.0, 0.1)), b = glm::normalize(glm::dvec3(-0.4, 0.6, 0.7));
    SrbfProduct p = srbf_product(a, 0.4, b, 0.7);
    for (double t = -1.2; t < 1.2; t += 0.3) {
        glm::dvec3 w = glm::normalize(glm::dvec3(std::sin(t), std::cos(t), 0.3));
        double lhs = srbf_eval(w, a, 0.4) * srbf_eval(w, b, 0.7);
        // float mirror: exponents of order 10 carry ~1e-6 relative rounding
        EXPECT_NEAR(lhs, p.amplitude * srbf_eval(w, p.xi, p.lambda), 4e-6 * std::max(lhs, 1e-3));
    }
}

// seed §1's closed form (with the e^{-(k1+k2)} prefactor the seed drops, DESIGN §4.3), its Legendre
// series, and direct quadrature all agree.
TEST(Srbf, ConvolutionClosedFormSeriesAndQuadratureAgree) {
    struct Case {
        glm::dvec3 a, b;
        double la, lb;
    };
    const Case cases[] = {{{0, 1, 0}, {0, 1, 0}, 0.5, 0.5},
                          {{0, 1, 0}, glm::normalize(glm::dvec3(0.5, 0.5, 0.7)), 0.6, 0.9},
                          {{1, 0, 0}, glm::normalize(glm::dvec3(0.9, 0.1, 0.0)), 0.3, 1.5},
                          {{0, 1, 0}, {0, -1, 0}, 1.0, 2.0}};
    for (const Case& c : cases) {
        double closed = srbf_convolution(c.a, c.la, c.b, c.lb);
        double series = srbf_convolution_legendre(c.a, c.la, c.b, c.lb, 60);
        double ta = std::asin(c.a.x), tb = std::asin(c.b.x);
        double numeric =
            sphere_integral([&](const glm::dvec3& w) { return srbf_eval(w, c.a, c.la) * srbf_eval(w, c.b, c.lb); },
                            {ta - 0.3, ta, ta + 0.3, tb - 0.3, tb, tb + 0.3});
        EXPECT_NEAR(closed / numeric, 1.0, 2e-5);
        EXPECT_NEAR(series / numeric, 1.0, 1e-5);
        // the seed's printed form 4 pi sinh|r| / |r| without the prefactor is off by orders of magnitude
        double k1 = 2.0 / (c.la * c.la), k2 = 2.0 / (c.lb * c.lb);
        double r = glm::length(k1 * c.a + k2 * c.b);
        EXPECT_GT(4.0 * kPi * std::sinh(r) / r / numeric, 10.0);
    }
}

TEST(Srbf, ReferenceSphereIntegratorHandlesNarrowLightsAndPoles) {
    for (double lambda : {0.05, 0.1, 0.5, 1.0, 2.0})
        for (glm::dvec3 xi :
             {glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0.95, 0.2, 0.1), glm::dvec3(-0.3, -0.7, 0.6)})
            EXPECT_NEAR(reference_srbf_integral(xi, lambda, 1e-7) / srbf_integral(lambda), 1.0, 2e-6)
                << "lambda " << lambda << " xi.x " << xi.x;
}

} // namespace
} // namespace hairshade
