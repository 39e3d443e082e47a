// The brute-force reference converges: its default tolerance agrees with a 100x tighter run to 1e-4.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "mirror_test_util.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"

namespace hairshade {
namespace {

using test::deg;

// How we know the reference is converged to 1e-4 relative: for lights from lambda = 0.05 to 2 and
// viewers across the sphere, each lobe at the default tolerance (1e-5) matches a run at 1e-7 to 1e-4 of
// the total, and every piece met its tolerance.
TEST(Reference, ConvergedToOneInTenThousand) {
    FiberParams p;
    p.sigma_a = {0.2, 0.4, 0.8};
    struct Case {
        double to, po, tj, pj, lambda;
    };
    const Case cases[] = {{0, 0, 10, 180, 0.05},    {20, 40, -30, -120, 0.1}, {-45, 90, 30, 60, 0.5},
                          {70, -30, -60, 150, 1.0}, {5, 170, 85, 0, 2.0},     {-80, 10, 0, 10, 0.3}};
    for (const Case& c : cases) {
        glm::dvec3 wo = fiber_direction(deg(c.to), deg(c.po)), xi = fiber_direction(deg(c.tj), deg(c.pj));
        ReferenceResult normal = convolve_reference(p, wo, xi, c.lambda);
        ReferenceSettings tight;
        tight.rel_tol = 1e-7;
        tight.max_evaluations = 1L << 40; // the tolerance alone ends it
        ReferenceResult fine = convolve_reference(p, wo, xi, c.lambda, tight);
        EXPECT_TRUE(normal.converged);
        double total = fine.lobes.total().g;
        ASSERT_GT(total, 0.0);
        for (int l = 0; l < 3; ++l)
            EXPECT_NEAR(normal.lobes.lobe(l).g, fine.lobes.lobe(l).g, 1e-4 * total)
                << lobe_name(l) << " lambda " << c.lambda;
    }
}

// The budget of evaluations ends a quadrature that cannot converge: a viewer 0.01 degree from the fibre
// axis under the widest light from the other pole took 10^8 evaluations (166 s) before its piece limits
// ended it, unconverged. With the default budget it stops at about 2 x 10^6, says it did not converge,
// and its value is finite: its total was within 2e-5 of the unbudgeted one's (in 9 such extreme samples within
// 3e-4; measured 2026-12-17 with a scratch program, as the unbudgeted runs take minutes).
TEST(Reference, TheBudgetEndsAQuadratureThatCannotConverge) {
    FiberParams p;
    p.eta = 1.45552;
    p.alpha_R_deg = 10.5063;
    p.beta_R_deg = 4.77623;
    p.sigma_a = {0.0, 20.0, 7.2217};
    const glm::dvec3 wo = fiber_direction(deg(-89.99), 0.3), xi = fiber_direction(deg(89.99), 0.3);
    ReferenceResult r = convolve_reference(p, wo, xi, 2.0);
    EXPECT_FALSE(r.converged);
    EXPECT_LE(r.evaluations, 2'100'000);
    EXPECT_GT(r.evaluations, 1'000'000);
    for (int l = 0; l < 3; ++l) {
        ASSERT_TRUE(test::finite(r.lobes.lobe(l))) << lobe_name(l);
        EXPECT_GE(r.lobes.lobe(l).x, 0.0) << lobe_name(l);
    }
}

// No NaN or Inf at the extremes: viewer and light at the poles, the narrowest and widest lights,
// dark and clear hair, narrow and wide lobes, oval fibres (DESIGN §4.10).
TEST(Reference, FiniteAtTheExtremes) {
    const double pole = kPi / 2;
    for (double lambda : {0.05, 2.0})
        for (double to : {-pole, 0.3, pole})
            for (double tj : {-pole, pole}) {
                FiberParams p;
                p.beta_R_deg = lambda < 1.0 ? 1.0 : 20.0;
                p.sigma_a = {lambda < 1.0 ? 0.0 : 20.0, 0.5, 5.0};
                p.eccentricity = lambda < 1.0 ? 0.85 : 1.15;
                ReferenceResult r = convolve_reference(p, fiber_direction(to, 0.2), fiber_direction(tj, 1.0), lambda);
                for (int l = 0; l < 3; ++l) {
                    ASSERT_TRUE(test::finite(r.lobes.lobe(l))) << lobe_name(l) << " lambda " << lambda << " to " << to;
                    EXPECT_GE(r.lobes.lobe(l).x, 0.0);
                }
            }
}

TEST(Reference, ZeroWhereTheLightIsNegligible) {
    // a very narrow light far from every lobe gives (almost) nothing, and no NaN
    FiberParams p;
    p.beta_R_deg = 2.0;
    ReferenceResult r = convolve_reference(p, fiber_direction(deg(-80), 0.0), fiber_direction(deg(-80), 0.0), 0.05);
    EXPECT_TRUE(std::isfinite(r.lobes.total().x));
    EXPECT_GE(r.lobes.total().x, 0.0);
    EXPECT_LT(r.lobes.total().x, 1e-30); // TT and TRT point away from a light behind the viewer's own lobe
}

} // namespace
} // namespace hairshade
