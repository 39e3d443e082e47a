// Measures the interpolation error of Xu's tables at several resolutions, to choose them (docs/measurements.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "approx/xu_tables.h"
#include "constants.h"
#include "glsl_mirror.h"

namespace {

using hairshade::kPi;

// Worst error at cell centres of bilinear interpolation between direct values on an nx x ny grid over
// [0, 1]^2 (in the table's own axes), relative to scale(x, y).
double worst_centre_error(int nx, int ny, const std::function<double(double, double)>& f,
                          const std::function<double(double, double)>& scale) {
    std::vector<double> node(size_t(nx) * ny);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) node[size_t(j) * nx + i] = f(double(i) / (nx - 1), double(j) / (ny - 1));
    double worst = 0.0;
    for (int j = 0; j + 1 < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
            double x = (i + 0.5) / (nx - 1), y = (j + 0.5) / (ny - 1);
            double interp = 0.25 * (node[size_t(j) * nx + i] + node[size_t(j) * nx + i + 1] +
                                    node[size_t(j + 1) * nx + i] + node[size_t(j + 1) * nx + i + 1]);
            worst = std::max(worst, std::abs(interp - f(x, y)) / scale(x, y));
        }
    return worst;
}

// The C_k table's width axis t in [0, 1] to kappa' (engine/approx/xu_tables.cpp's node mapping).
double kappa_of(double t) {
    if (t <= 0.0) return INFINITY;
    if (t >= 1.0) return 0.0;
    double sigma = std::tan(0.5 * kPi * t);
    return 1.0 / (sigma * sigma);
}

} // namespace

int main() {
    using namespace hairshade;
    std::printf("C_k means (values in [0, 1]): worst absolute error at cell centres over k = 0..6\n");
    std::printf("| sigma nodes | Phi nodes | worst |\n|---:|---:|---:|\n");
    for (int ns : {24, 48, 96})
        for (int np : {48, 96, 192}) {
            double worst = 0.0;
            for (int k = 0; k < 7; ++k)
                worst =
                    std::max(worst, worst_centre_error(
                                        ns, np, [&](double t, double u) { return ck_direct(k, kappa_of(t), kPi * u); },
                                        [](double, double) { return 1.0; }));
            std::printf("| %d | %d | %.2e |\n", ns, np, worst);
        }
    // the K tables' eta axis; theta_d up to 85 degrees (beyond, K drops to 0 within a cell: docs/measurements.md)
    const double eta_min = hairshade::sl::HS_K_ETA_MIN, eta_max = hairshade::sl::HS_K_ETA_MAX;
    const double theta_max = 85.0 * kPi / 180.0;
    std::printf("\nK^TT and K^TRT (eta %.2f..%.2f, theta_d 0..85 deg on this study's grid): worst error relative "
                "to max(K_0 there, K_0 at theta_d = 0)\n",
                eta_min, eta_max);
    std::printf("| eta nodes | theta_d nodes | TT | TRT |\n|---:|---:|---:|---:|\n");
    for (int ne : {24, 48, 96})
        for (int nt : {32, 64, 128}) {
            double worst[2] = {0.0, 0.0};
            for (int which = 0; which < 2; ++which)
                for (int k = 0; k < 3; ++k) {
                    auto value = [&](double x, double y) {
                        glm::dvec3 v = which == 0 ? k_tt_direct(eta_min + x * (eta_max - eta_min), y * theta_max)
                                                  : k_trt_direct(eta_min + x * (eta_max - eta_min), y * theta_max);
                        return v[k];
                    };
                    auto scale = [&](double x, double y) {
                        double eta = eta_min + x * (eta_max - eta_min);
                        glm::dvec3 here =
                            which == 0 ? k_tt_direct(eta, y * theta_max) : k_trt_direct(eta, y * theta_max);
                        glm::dvec3 normal = which == 0 ? k_tt_direct(eta, 0.0) : k_trt_direct(eta, 0.0);
                        return std::max(here.x, normal.x);
                    };
                    worst[which] = std::max(worst[which], worst_centre_error(ne, nt, value, scale));
                }
            std::printf("| %d | %d | %.2e | %.2e |\n", ne, nt, worst[0], worst[1]);
        }
    return 0;
}
