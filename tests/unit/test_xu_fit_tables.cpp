// The per-edit tables of Xu's TT and TRT fits (glsl/hs_xu_fits.glsl): the tabulated lobes against the direct
// fits between the nodes, the built tables against the mirror's node values, and the sigma_a range they cover.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "approx/xu_fit_tables.h"
#include "mirror_test_util.h"

namespace hairshade {
namespace {

struct Worst {
    double error = 0.0;
    double mean = 0.0;
    int count = 0;
};

// Azimuthal integrals of TT and TRT, tabulated against direct, at |theta_d| and sigma_a half-way between
// nodes (and cos 2 phi_h between layers when eccentric), under narrow to flat lights at azimuths over the
// circle. Errors relative to the largest direct value over the azimuths (the lobe's scale at that sample).
Worst lobe_errors(const FiberParams& p, int lobe) {
    sl::HsFiber base = sl::hs_fiber_from(p);
    Worst w;
    double sum = 0.0;
    int layers = p.eccentricity != 1.0 ? sl::HS_FIT_COS2_SIZE : 1;
    // TRT's nodes in theta_d split where eta' = 2 (circular: one split, eta's)
    glm::vec2 split = lobe == 2 && layers == 1 ? sl::hs_fit_trt_split(base.eta) : glm::vec2(0.0f);
    for (int j = 0; j + 1 < sl::HS_FIT_THETA_SIZE; ++j) {
        float theta_d = 0.5f * (sl::hs_fit_trt_theta_at(j, split) + sl::hs_fit_trt_theta_at(j + 1, split));
        if (split.y > 0.0f && j == int(split.y) - 1) continue; // the 2e-5 wide cell at the split
        if (theta_d > 1.4835299f) continue; // 85 degrees: beyond it the model is unreliable (DESIGN §4.10)
        for (int i = 0; i < 120; i += 5) {
            float sigma = sl::hs_fit_sigma_at(i) + 0.5f * (sl::hs_fit_sigma_at(i + 1) - sl::hs_fit_sigma_at(i));
            for (float kappa : {0.0f, 2.0f, 20.0f, 300.0f})
                for (int l = 0; l < std::max(1, layers - 1); ++l) {
                    sl::HsFiber f = base;
                    f.sigma_a = glm::vec3(sigma, 0.5f * sigma, 2.0f * sigma);
                    double scale = 0.0, errors[25];
                    for (int k = 0; k < 25; ++k) {
                        sl::HsAzimuthalSample a;
                        a.kappa = kappa;
                        a.phi = -kPi + 2.0 * kPi * (k + 0.5) / 25.0;
                        a.theta_d = (k % 2 ? -1.0f : 1.0f) * theta_d; // even in theta_d
                        a.phi_sum = 0.0f; // circular: unused; eccentric: cos 2 phi_h is set mid-layer below
                        glm::vec3 direct, tab;
                        if (lobe == 1) {
                            direct = sl::hs_xu_azimuthal_TT(f, a);
                            tab = sl::hs_xu_azimuthal_TT_tabulated(f, a);
                        } else {
                            if (layers > 1) {
                                float c2 = sl::hs_fit_cos2_at(l, layers) + 1.0f / float(layers - 1); // mid-layer
                                float eta = sl::hs_eta_star(f.eta, f.eccentricity, c2);
                                direct =
                                    sl::hs_xu_trt_apply(sl::hs_xu_trt_fit(f, eta, a.theta_d), f.w_c, a.kappa, a.phi);
                                tab = sl::hs_xu_trt_apply(sl::hs_xu_trt_tabulated(f, a.theta_d, c2, false), f.w_c,
                                                          a.kappa, a.phi);
                            } else {
                                direct = sl::hs_xu_azimuthal_TRT(f, a);
                                tab = sl::hs_xu_azimuthal_TRT_tabulated(f, a);
                            }
                        }
                        for (int c = 0; c < 3; ++c) scale = std::max(scale, double(direct[c]));
                        errors[k] = 0.0;
                        for (int c = 0; c < 3; ++c)
                            errors[k] = std::max(errors[k], double(std::abs(tab[c] - direct[c])));
                    }
                    if (scale < 1e-6) continue; // a lobe absorbed to nothing
                    for (int k = 0; k < 25; ++k) {
                        w.error = std::max(w.error, errors[k] / scale);
                        sum += errors[k] / scale;
                        ++w.count;
                    }
                }
        }
    }
    w.mean = w.count > 0 ? sum / w.count : 0.0;
    return w;
}

TEST(XuFitTables, TabulatedTTMatchesDirectBetweenNodes) {
    Worst w = lobe_errors(FiberParams{}, 1);
    std::printf("[ fit table ] TT %d thetas: worst mid-node error %.2e, mean %.2e of the lobe's peak (%d values)\n",
                sl::HS_FIT_THETA_SIZE, w.error, w.mean, w.count);
    EXPECT_GT(w.count, 1000);
    // measured 9.2e-2 worst (sigma_a above 10, where the amplitude falls steeply between sigma nodes), 3.1e-3 mean
    EXPECT_LT(w.error, 0.1);
    EXPECT_LT(w.mean, 4e-3);
}

TEST(XuFitTables, TabulatedTRTMatchesDirectBetweenNodes) {
    Worst w = lobe_errors(FiberParams{}, 2);
    std::printf("[ fit table ] TRT circular: worst mid-node error %.2e, mean %.2e of the lobe's peak (%d values)\n",
                w.error, w.mean, w.count);
    EXPECT_GT(w.count, 1000);
    // measured 6.3e-2 worst (just past eta' = 2, in the blend over delta_eta), 2.3e-3 mean
    EXPECT_LT(w.error, 0.07);
    EXPECT_LT(w.mean, 3e-3);
}

TEST(XuFitTables, TabulatedTRTMatchesDirectBetweenNodesEccentric) {
    FiberParams p;
    p.eccentricity = 0.85;
    Worst w = lobe_errors(p, 2);
    std::printf("[ fit table ] TRT a = 0.85: worst mid-node error %.2e, mean %.2e of the lobe's peak (%d values)\n",
                w.error, w.mean, w.count);
    EXPECT_GT(w.count, 1000);
    // measured 1.26 worst: between two cos 2 phi_h layers on either side of eta*' = 2 (the theta_d split is
    // per layer, so a cell between layers can straddle it), under the narrowest light (kappa' 300); 8.6e-3 mean
    EXPECT_LT(w.error, 1.3);
    EXPECT_LT(w.mean, 1e-2);
}

// What the GPU samples is the mirror's node values: the built table's texels are those nodes exactly.
TEST(XuFitTables, BuiltTablesHoldTheMirrorsNodes) {
    for (double a : {1.0, 0.9}) {
        FiberParams p;
        p.eccentricity = a;
        XuFitTables t = build_xu_fit_tables(p, glm::vec3(0.5f, 1.0f, 0.8f), glm::vec3(1.5f, 1.0f, 2.0f));
        ASSERT_EQ(t.cos2_size, a == 1.0 ? 1 : sl::HS_FIT_COS2_SIZE);
        sl::XuFitKey key = sl::hs_xu_fit_key(sl::hs_fiber_from(p));
        const int nt = sl::HS_FIT_THETA_SIZE;
        for (int i = 0; i < t.sigma_size; i += 5)
            for (int j = 0; j < nt; j += 3) {
                EXPECT_EQ(t.tt[size_t(i) * nt + j], sl::xu_fit_node_TT(key, j, t.sigma_first + i));
                for (int l = 0; l < t.cos2_size; ++l) {
                    EXPECT_EQ(t.trt[(size_t(l) * t.sigma_size + i) * nt + j],
                              sl::xu_fit_node_TRT(key, j, t.sigma_first + i, l, t.cos2_size));
                }
            }
    }
}

// The table covers every channel's sigma_a times the painted scales, on whole nodes of the fixed grid.
TEST(XuFitTables, SigmaNodesCoverThePaintedRange) {
    FiberParams p;
    p.sigma_a = {0.2, 0.0, 3.0};
    glm::ivec2 n = xu_fit_sigma_nodes(p, glm::vec3(0.5f), glm::vec3(2.0f));
    EXPECT_EQ(n.x, 0); // sigma_a 0 is node 0
    EXPECT_GE(sl::hs_fit_sigma_at(n.x + n.y - 1), 6.0f * 0.9999f);
    EXPECT_LT(sl::hs_fit_sigma_at(n.x + n.y - 2), 6.0f);
    p.sigma_a = {1.0, 1.0, 1.0};
    n = xu_fit_sigma_nodes(p, glm::vec3(1.0f), glm::vec3(1.0f));
    EXPECT_GE(n.y, 2);
    EXPECT_LE(sl::hs_fit_sigma_at(n.x), 1.0f);
    EXPECT_GE(sl::hs_fit_sigma_at(n.x + n.y - 1), 1.0f);
}

// The rebuild each parameter edit pays, printed (it is timed in the renderer too: FibreBlock::fit_build_ms).
TEST(XuFitTables, RebuildTimePrinted) {
    for (double a : {1.0, 0.9}) {
        FiberParams p;
        p.eccentricity = a;
        build_xu_fit_tables(p); // the K tables' first use
        auto start = std::chrono::steady_clock::now();
        XuFitTables t = build_xu_fit_tables(p, glm::vec3(0.5f), glm::vec3(1.5f));
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::printf("[ fit table ] a = %.2f: %d x %d x %d nodes built in %.2f ms\n", a, sl::HS_FIT_THETA_SIZE,
                    t.sigma_size, t.cos2_size, ms);
        EXPECT_EQ(t.tt.size(), size_t(sl::HS_FIT_THETA_SIZE) * size_t(t.sigma_size));
    }
}

} // namespace
} // namespace hairshade
