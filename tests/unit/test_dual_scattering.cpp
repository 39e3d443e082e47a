// Dual scattering (glsl/hs_dual_scattering.glsl): the table nodes against the exact model's azimuthal integrals,
// the table between its nodes, the per-light closed form against numerical integration of the same term,
// and what it does to blond, dark and painted hair.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "approx/dual_scattering_tables.h"
#include "hair/transmittance.h"
#include "mirror_test_util.h"
#include "render/cpu_shading.h"
#include "scattering/marschner.h"
#include "srbf/srbf_lights.h"

namespace hairshade {
namespace {

using test::integrate;

// eumelanin 0.3 (blond), 1.3 (the default brown), 8 (black): d'Eon et al. 2011's spectra (engine/hair/melanin.cpp)
FiberParams hair_of(double eumelanin) {
    FiberParams p;
    const double eu[3] = {0.419, 0.697, 1.37};
    for (int c = 0; c < 3; ++c) p.sigma_a[size_t(c)] = eumelanin * eu[c];
    return p;
}

// The energy of N_p (all three lobes, TRT with its glint rule) on the forward (|phi| > pi/2) and backward
// half circles by a midpoint rule over phi at 40,000 points (N's caustic singularities are integrable).
void half_energies(const sl::HsFiber& f, float theta_d, glm::dvec3& forward, glm::dvec3& backward) {
    float sin_td = std::sin(theta_d);
    float eta1 = sl::hs_bravais_eta1(f.eta, sin_td), eta2 = sl::hs_bravais_eta2(f.eta, sin_td);
    const int n = 40000;
    forward = backward = glm::dvec3(0.0);
    for (int k = 0; k < n; ++k) {
        double phi = -kPi + (k + 0.5) * 2.0 * kPi / n;
        glm::dvec3 v(sl::hs_azimuthal_exact(0, float(phi), eta1, eta2, f.sigma_a, f.eta, sin_td) +
                     sl::hs_azimuthal_exact(1, float(phi), eta1, eta2, f.sigma_a, f.eta, sin_td) +
                     sl::hs_azimuthal_trt(float(phi), f.eta, sin_td, f));
        (std::abs(phi) > kPi / 2 ? forward : backward) += v * (2.0 * kPi / n);
    }
}

// The h-integrated node (HS_DS_H_SAMPLES midpoints) against adaptive integration of N_p over phi.
TEST(DualScattering, NodeAttenuationsMatchTheExactAzimuthalIntegrals) {
    double worst = 0.0;
    for (double eu : {0.0, 0.3, 1.3, 8.0}) {
        sl::HsFiber f = sl::hs_fiber_from(hair_of(eu));
        for (float theta_d : {0.0f, 0.3f, 0.7f, 1.1f}) {
            sl::HsDualNode node = sl::hs_ds_node(f, theta_d);
            glm::dvec3 forward, backward;
            half_energies(f, theta_d, forward, backward);
            for (int c = 0; c < 3; ++c) {
                double af = forward[c], ab = backward[c];
                double err = std::max(std::abs(node.a_f[c] - af), std::abs(node.a_b[c] - ab)) / (af + ab);
                worst = std::max(worst, err);
                EXPECT_LT(err, 0.02) << "eumelanin " << eu << " theta_d " << theta_d << " c " << c << " a_f "
                                     << node.a_f[c] << " vs " << af << " a_b " << node.a_b[c] << " vs " << ab;
                // the glint rule adds energy (k_G): with no absorption the model's albedo passes 1 by 7e-4
                EXPECT_LT(node.a_f[c] + node.a_b[c], eu > 0.0 ? 1.0f : 1.001f);
            }
        }
    }
    std::printf("[ dual     ] node a_f, a_b against the exact integrals: worst %.2e of the albedo\n", worst);
    // blond passes most of the light on forwards, black almost none
    sl::HsDualNode blond = sl::hs_ds_node(sl::hs_fiber_from(hair_of(0.3)), 0.0f);
    sl::HsDualNode black = sl::hs_ds_node(sl::hs_fiber_from(hair_of(8.0)), 0.0f);
    std::printf("[ dual     ] theta_d 0: blond a_f %.3f %.3f %.3f a_b %.3f %.3f %.3f; black a_f %.4f a_b %.4f\n",
                blond.a_f.x, blond.a_f.y, blond.a_f.z, blond.a_b.x, blond.a_b.y, blond.a_b.z, black.a_f.x, black.a_b.x);
    EXPECT_GT(blond.a_f.x, 0.5f);
    EXPECT_LT(black.a_f.x, 0.05f);
}

// The table (the mirror's filtered nodes, as GL_LINEAR filters the GPU's) half-way between nodes in |theta_d|
// and sigma_a, against the node computed there; errors relative to that point's albedo a_f + a_b (a, A_b)
// and in radians (shifts and widths, with alpha_R = beta_R = 1).
TEST(DualScattering, TableReproducesTheNodesBetweenThem) {
    sl::HsFiber base = sl::hs_fiber_from(FiberParams{});
    base.alpha_R = 1.0f;
    base.beta_R = 1.0f;
    double worst_a = 0.0, mean_a = 0.0, worst_shape = 0.0, worst_Ab = 0.0;
    int count = 0;
    for (int j = 0; j + 1 < sl::HS_DS_THETA_SIZE; ++j) {
        float theta_d = 0.5f * (sl::hs_ds_theta_at(j) + sl::hs_ds_theta_at(j + 1));
        if (theta_d > 1.4835299f) continue; // 85 degrees (DESIGN §4.10)
        for (int i = 0; i < 120; i += 7) {
            float sigma = 0.5f * (sl::hs_fit_sigma_at(i) + sl::hs_fit_sigma_at(i + 1));
            sl::HsFiber f = base;
            f.sigma_a = glm::vec3(sigma);
            sl::HsDualNode exact = sl::hs_ds_node(f, theta_d);
            sl::HsDualNode table = sl::hs_ds_tabulated(f, theta_d);
            double albedo = exact.a_f.x + exact.a_b.x;
            double e = std::max(std::abs(table.a_f.x - exact.a_f.x), std::abs(table.a_b.x - exact.a_b.x)) / albedo;
            worst_a = std::max(worst_a, e);
            mean_a += e;
            sl::HsDualChannel ce = sl::hs_ds_channel(exact, 0, f), ct = sl::hs_ds_channel(table, 0, f);
            worst_Ab = std::max(worst_Ab, double(std::abs(ct.A_b - ce.A_b)) / albedo);
            for (double d :
                 {ct.alpha_f - ce.alpha_f, ct.alpha_b - ce.alpha_b, ct.beta_f - ce.beta_f, ct.beta_b - ce.beta_b})
                worst_shape = std::max(worst_shape, std::abs(d));
            ++count;
        }
    }
    mean_a /= count;
    std::printf("[ dual     ] table mid-cell over %d points: a_f, a_b worst %.2e mean %.2e of the albedo; A_b worst "
                "%.2e; shifts, widths worst %.2e (units of alpha_R, beta_R)\n",
                count, worst_a, mean_a, worst_Ab, worst_shape);
    EXPECT_LT(worst_a, 0.02);
    EXPECT_LT(mean_a, 0.003);
    EXPECT_LT(worst_Ab, 0.03);
    EXPECT_LT(worst_shape, 0.05);
}

// The built table equals the mirror's node values (what the GPU samples is what the mirror filters); its
// rebuild time is printed (an edit rebuilds it in FibreBlock).
TEST(DualScattering, BuiltTableEqualsTheMirrorsNodes) {
    for (double eu : {0.3, 1.3, 8.0}) {
        FiberParams p = hair_of(eu);
        auto start = std::chrono::steady_clock::now();
        DualScatteringTables t = build_dual_scattering_tables(p, glm::vec3(0.5f), glm::vec3(2.0f));
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::printf("[ dual     ] eumelanin %.1f: %d x %d nodes built in %.1f ms\n", eu, sl::HS_DS_THETA_SIZE,
                    t.sigma_size, ms);
        ASSERT_GE(t.sigma_size, 2);
        sl::XuFitKey key = sl::hs_xu_fit_key(sl::hs_fiber_from(p));
        for (int i = 0; i < t.sigma_size; i += 5)
            for (int j = 0; j < sl::HS_DS_THETA_SIZE; j += 7)
                for (int l = 0; l < 2; ++l) {
                    glm::vec4 want = sl::dual_scattering_node(key, j, t.sigma_first + i, l);
                    glm::vec4 got = t.texels[(size_t(l) * t.sigma_size + size_t(i)) * sl::HS_DS_THETA_SIZE + size_t(j)];
                    EXPECT_EQ(got, want) << "node " << j << " " << i << " layer " << l;
                }
    }
}

// The closed form per light (hs_shade_srbf_dual) against the numerical integral over the sphere of
// L G(wi) F(wi, wo) cos theta_i, F = hs_ds_pointwise (the same expression pointwise): lights narrow to wide,
// views around the fibre, with and without forward scattering (n = 0, 4). Error relative to the largest
// value of each light's sweep over the views.
TEST(DualScattering, ClosedFormMatchesNumericalIntegration) {
    sl::HsFiber f = sl::hs_fiber_from(hair_of(0.3));
    sl::HsFrame fr = sl::hs_fiber_frame(glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)); // world = fibre frame
    double worst = 0.0, mean = 0.0;
    int count = 0;
    // the approximations grow with the light's width (the table's values and a_f^n taken at its centre; xu's
    // longitudinal Gaussian for the light): the bound of each width, just above the measured worst
    const float widths[3] = {0.2f, 0.5f, 1.0f}, bounds[3] = {0.05f, 0.25f, 0.6f};
    for (int w = 0; w < 3; ++w) {
        float lambda = widths[w];
        for (float n : {0.0f, 4.0f}) {
            float direct = n > 0.0f ? std::exp(-kDefaultShadowExtinction * n / sl::HS_DS_CROSSED) : 1.0f;
            glm::vec3 xi(fiber_direction(0.3, 0.5));
            std::vector<double> closed, numeric;
            for (double theta_o : {-0.8, -0.2, 0.4, 1.0})
                for (double phi_o : {0.3, 1.5, 2.6, -2.0}) {
                    glm::vec3 wo(fiber_direction(theta_o, phi_o));
                    closed.push_back(sl::hs_shade_srbf_dual(f, fr, wo, xi, lambda, glm::vec3(1.0f), direct, n).y);
                    // midpoint rule over theta_i, phi_i (d omega = cos theta d theta d phi)
                    const int nt = 240, np = 240;
                    double sum = 0.0;
                    for (int a = 0; a < nt; ++a) {
                        double th = -kPi / 2 + (a + 0.5) * kPi / nt;
                        for (int b = 0; b < np; ++b) {
                            double ph = -kPi + (b + 0.5) * 2 * kPi / np;
                            glm::vec3 wi(fiber_direction(th, ph));
                            double g = sl::hs_srbf(wi, xi, lambda);
                            if (g < 1e-7) continue;
                            double F = sl::hs_ds_pointwise(f, wi, wo, direct, n).y;
                            sum += g * F * std::cos(th) * std::cos(th) * (kPi / nt) * (2 * kPi / np);
                        }
                    }
                    numeric.push_back(sum);
                }
            double peak = *std::max_element(numeric.begin(), numeric.end());
            ASSERT_GT(peak, 0.0);
            double lw = 0.0;
            for (size_t k = 0; k < closed.size(); ++k) {
                double e = std::abs(closed[k] - numeric[k]) / peak;
                lw = std::max(lw, e);
                mean += e;
                ++count;
            }
            std::printf("[ dual     ] lambda %.1f n %.0f: closed form against numerical, worst %.3f of the peak\n",
                        lambda, n, lw);
            worst = std::max(worst, lw);
            EXPECT_LT(lw, bounds[w]) << "lambda " << lambda << " n " << n;
        }
    }
    mean /= count;
    std::printf("[ dual     ] closed form: worst %.3f, mean %.3f of each sweep's peak\n", worst, mean);
    EXPECT_LT(mean, 0.08);
}

// Blond hair (eumelanin 0.3) gains a plausible amount of light from multiple scattering, black hair (8)
// almost none at the surface and far less than blond and brown deep: the sum over studio lights at a point
// some fibres deep (n = 4, its direct fraction the default extinction's) and at the surface (shadows off:
// n = 0, direct 1). Deep, the measure is the dual term over the surface's single scattering (what arrives
// four fibres in, scattered, against what the surface gets unscattered): the direct fraction there is e^{-4}
// since the extinction's calibration against the path tracer (the fibres opaque; it was e^{-3.3} at 0.6), so
// a ratio to the deep point's own single scattering mostly measures that fraction. Black hair still gains from
// forward scattering deep (T_f = e^{-n(1 - a_f)} exceeds e^{-n} for any a_f > 0, and a_f grows at grazing
// theta), a few percent of its surface light; the path tracer finds black hair's multiple scattering 3-5% of
// the image (scripts/reports/ground_truth_conserving.md, depth 8 over depth 1).
TEST(DualScattering, BlondBrightensDarkNearlyUnchanged) {
    // the dual term's fibres crossed per density count is the calibrated default extinction (the direct fraction
    // e^{-n} at it): one value, held by the GLSL constant and the C++ default, which must agree
    ASSERT_EQ(sl::HS_DS_CROSSED, kDefaultShadowExtinction);
    std::vector<SrbfLight> lights = studio_lights(8);
    SampleGeometry g;
    g.tangent = glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f));
    g.wo = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
    auto luminance = [](const glm::vec3& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; };
    struct Gain {
        double own;     // (single + dual) / single at the point
        double surface; // dual / the surface's (unshadowed) single scattering
    };
    auto gain = [&](double eu, float n) {
        FiberParams p = hair_of(eu);
        float direct = n > 0.0f ? std::exp(-kDefaultShadowExtinction * n / sl::HS_DS_CROSSED) : 1.0f;
        std::vector<float> t(lights.size(), direct), crossed(lights.size(), n);
        double unshadowed = luminance(shade_xu_cpu(p, g, lights, glm::vec3(1.0f), 4));
        double dual = luminance(shade_dual_cpu(p, g, lights, t, crossed));
        return Gain{(direct * unshadowed + dual) / (direct * unshadowed), dual / unshadowed};
    };
    Gain blond_deep = gain(0.3, 4.0f), blond_surface = gain(0.3, 0.0f), brown_deep = gain(1.3, 4.0f);
    Gain black_deep = gain(8.0, 4.0f), black_surface = gain(8.0, 0.0f);
    std::printf("[ dual     ] (single + dual) / single, luminance: blond %.3f (n 4), %.3f (surface); black %.4f "
                "(surface); the dual term at n 4 over the surface's single scattering: blond %.3f, brown %.3f, "
                "black %.4f\n",
                blond_deep.own, blond_surface.own, black_surface.own, blond_deep.surface, brown_deep.surface,
                black_deep.surface);
    // a few fibres deep, multiple scattering carries most of the light of light-coloured hair (Moon and
    // Marschner 2006; Zinke et al. 2008's blond renders)
    EXPECT_GT(blond_deep.own, 1.5);
    EXPECT_GT(blond_deep.surface, 0.1);
    EXPECT_LT(blond_deep.surface, 1.0);
    EXPECT_GT(blond_surface.own, 1.02);
    EXPECT_LT(black_surface.own, 1.02);
    EXPECT_LT(black_deep.surface, 0.05);
    EXPECT_LT(black_deep.surface, brown_deep.surface);
    EXPECT_LT(brown_deep.surface, blond_deep.surface);
}

// A painted strand's modifiers (sigma_a scaled per channel, beta_R scaled) change its multiple scattering.
TEST(DualScattering, PaintedModifiersChangeMultipleScattering) {
    std::vector<SrbfLight> lights = studio_lights(5);
    FiberParams p = hair_of(0.3);
    SampleGeometry g;
    g.tangent = glm::normalize(glm::vec3(0.2f, 1.0f, 0.1f));
    g.wo = glm::normalize(glm::vec3(0.1f, 0.2f, 1.0f));
    std::vector<float> t(lights.size(), 0.1f), crossed(lights.size(), 3.0f);
    glm::vec3 plain = shade_dual_cpu(p, g, lights, t, crossed);
    g.modifiers = glm::vec4(3.0f, 3.0f, 3.0f, 1.0f); // darker
    glm::vec3 darker = shade_dual_cpu(p, g, lights, t, crossed);
    g.modifiers = glm::vec4(1.0f, 1.0f, 1.0f, 2.0f); // wider lobes
    glm::vec3 wider = shade_dual_cpu(p, g, lights, t, crossed);
    std::printf("[ dual     ] painted: plain %.4f, sigma_a x3 %.4f, beta_R x2 %.4f (green)\n", plain.y, darker.y,
                wider.y);
    ASSERT_GT(plain.y, 0.0f);
    EXPECT_LT(darker.y, 0.7f * plain.y);
    EXPECT_GT(std::abs(wider.y - plain.y), 0.02f * plain.y);
}

} // namespace
} // namespace hairshade
