// hairshade_fibre_axis_sweep: the improved xu variant against the reference with the viewer near the fibre axis
// (scripts/stability_analysis.md, "the finer sweep"): default fibre, theta_o 70-89.9 degrees x theta_xi -90..89 x
// dphi 0/90/180 x lambda 0.1/0.3/1. Prints every cell beyond 10% and, per theta_o, the worst and the mean error.
// Usage: hairshade_fibre_axis_sweep
#include <cmath>
#include <cstdio>

#include "approx/xu.h"
#include "constants.h"
#include "reference/convolution.h"
#include "scattering/marschner.h"

using namespace hairshade;

int main() {
    const FiberParams p;
    auto rad = [](double d) { return d * kPi / 180.0; };
    std::printf("# improved xu against the reference, relative error of the total (green channel)\n");
    for (double theta_o : {70.0, 80.0, 85.0, 88.0, 89.0, 89.9}) {
        double worst = 0.0, sum = 0.0;
        int n = 0;
        for (double theta_xi : {-90.0, -60.0, -30.0, 0.0, 30.0, 60.0, 89.0})
            for (double dphi : {0.0, 90.0, 180.0})
                for (double lambda : {0.1, 0.3, 1.0}) {
                    const glm::dvec3 wo = fiber_direction(rad(theta_o), 0.3);
                    const glm::dvec3 xi = fiber_direction(rad(theta_xi), 0.3 + rad(dphi));
                    const double y = convolve_xu_improved(p, wo, xi, lambda).total().y;
                    const double y_ref = convolve_reference(p, wo, xi, lambda).lobes.total().y;
                    const double e = (y - y_ref) / std::max(y_ref, 1e-12);
                    if (std::abs(e) > std::abs(worst)) worst = e;
                    sum += std::abs(e);
                    ++n;
                    if (std::abs(e) > 0.1)
                        std::printf("  theta_o %5.1f theta_xi %5.1f dphi %5.1f lambda %.1f: %+.3f\n", theta_o, theta_xi,
                                    dphi, lambda, e);
                }
        std::printf("theta_o %5.1f: worst %+.3f, mean |error| %.4f over %d cells\n", theta_o, worst, sum / n, n);
        std::fflush(stdout);
    }
    return 0;
}
