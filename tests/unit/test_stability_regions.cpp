// The failure regions of scripts/reports/stability.md, each pinned at a representative cell to the band
// measured there (so that a change that moves a failure, for better or worse, shows in the suite), and
// the valid region's bound. Errors as the report measures them (stability_test_util.h).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "stability_test_util.h"

namespace hairshade {
namespace {

using test::Cell;
using test::deg;
using test::reference_at;
using test::signed_error;
using test::stability_error;

const ConvolutionTable& default_table() {
    static const ConvolutionTable t = build_convolution_table(FiberParams{}, table_source_of(XuVariant::Improved));
    return t;
}

struct Measured {
    Lobes xu, table, ref;
};

Measured measure(const Cell& c, bool with_table = true) {
    Measured m;
    m.xu = convolve_xu(c.p, c.wo(), c.xi(), c.lambda);
    if (with_table) m.table = default_table().lookup(c.wo(), c.xi(), c.lambda);
    m.ref = reference_at(c);
    return m;
}

void print(const char* what, const Measured& m) {
    auto y = [](const Lobes& l, int p) { return test::luminance(p == 3 ? l.total() : l.lobe(p)); };
    std::printf("[ stability ] %s\n", what);
    for (int p = 0; p < 4; ++p)
        std::printf("    %-5s xu %.4e  table %.4e  ref %.4e  err xu %.4f table %.4f\n", p == 3 ? "total" : lobe_name(p),
                    y(m.xu, p), y(m.table, p), y(m.ref, p), stability_error(m.xu, m.ref, p),
                    stability_error(m.table, m.ref, p));
    std::printf("    signed total: xu %+.4f table %+.4f\n", signed_error(m.xu, m.ref), signed_error(m.table, m.ref));
}

Cell cell(double theta_o, double theta_xi, double dphi, double lambda, FiberParams p = {}) {
    return Cell{p, theta_o, theta_xi, dphi, lambda};
}

// Within a band [lo, hi] around the value measured when the test was written (reported with it).
void expect_in(double value, double lo, double hi, const char* what) {
    EXPECT_GE(value, lo) << what;
    EXPECT_LE(value, hi) << what;
}

double lobe_ratio(const Lobes& a, const Lobes& b, int p) {
    return test::luminance(a.lobe(p)) / test::luminance(b.lobe(p));
}

// Region 1 (report: "TT inside its forbidden azimuths"): for |phi| < 2 asin(1/eta') (about 80 degrees at
// eta' = 1.55) the exact TT is zero, but xu's TT is one circular Gaussian about phi = pi whose tail reaches
// there (scripts/xu_accuracy_analysis.md §1). Measured at theta_o 20, theta_xi -10, dphi 60, lambda 0.1:
// exact TT 5e-12, xu's TT 0.85 of the reference total, total +78% (xu); with sigma_a = 0 and lambda 0.3,
// +76%; with beta_R = 1 at (15, -10, dphi 20, lambda 0.105), +1370% (a dim total). The table, built from
// the improved variant (TT with compact support), does not inherit it: +1.9% (it was +80% when built from
// the seed's).
TEST(StabilityRegions, TTLeaksIntoItsForbiddenAzimuths) {
    Measured m = measure(cell(20, -10, 60, 0.1));
    print("TT leak", m);
    EXPECT_LT(test::luminance(m.ref.TT), 1e-6 * test::luminance(m.ref.total()));
    expect_in(stability_error(m.xu, m.ref, 1), 0.70, 1.0, "xu's TT over the reference total (0.85)");
    expect_in(signed_error(m.xu, m.ref), 0.62, 0.95, "xu total (+0.78)");
    EXPECT_LT(std::abs(signed_error(m.table, m.ref)), 0.08) << "the table's total (+0.019)";
    FiberParams clear;
    clear.sigma_a = {0.0, 0.0, 0.0};
    Cell c = cell(20, -10, 60, 0.3, clear);
    double e = signed_error(convolve_xu(c.p, c.wo(), c.xi(), c.lambda), reference_at(c));
    std::printf("[ stability ] TT leak, sigma_a 0, lambda 0.3: xu %+.4f\n", e);
    expect_in(e, 0.60, 0.92, "xu total, sigma_a 0 (+0.76)");
    // beta_R 1 degree: the narrow R and TRT lobes miss the cell, and TT's leak is 14x the dim exact total
    FiberParams narrow;
    narrow.beta_R_deg = 1.0;
    Cell n = cell(15, -10, 20, 0.105361, narrow);
    double en = signed_error(convolve_xu(n.p, n.wo(), n.xi(), n.lambda), reference_at(n));
    std::printf("[ stability ] TT leak, beta_R 1: xu %+.4f\n", en);
    expect_in(en, 11.0, 17.0, "xu total, beta_R 1 (+13.7)");
}

// Region 1b (same cause, the lobe's shape): just outside the forbidden range the exact TT rises from zero
// more steeply than the Gaussian's flank; a needle light at dphi 90 sees xu's TT at 4x the exact one.
// Measured at theta_o 20, theta_xi -10, lambda 0.03: total +149% (xu), +29% (the table: the improved
// variant's TT, interpolated; +87% before that lobe ended short of its range's edge, HS_TT_SUPPORT; +146% when
// the table was built from the seed's).
TEST(StabilityRegions, TTOvershootsAtTheEdgeOfItsRange) {
    Measured m = measure(cell(20, -10, 90, 0.03));
    print("TT edge", m);
    expect_in(lobe_ratio(m.xu, m.ref, 1), 3.2, 5.0, "xu TT / exact TT (4.1)");
    expect_in(signed_error(m.xu, m.ref), 1.2, 1.8, "xu total (+1.49)");
    expect_in(signed_error(m.table, m.ref), 0.20, 0.40, "table total (+0.29)");
}

// Region 2 (report: "light crossing a pole"): the longitudinal quadrature integrates theta_i over
// [-90, 90] degrees only (glsl/hs_gaussian.glsl hs_quadrature_points), so the part of the light beyond
// the pole is dropped; a light centred on the pole loses about half. Measured (theta_o, theta_xi, lambda):
// (0, 90, 0.5) xu -43% with R and TT at 0.44 and 0.49 of the exact; (-20, 90, 0.316) -24%;
// (-20, 80, 0.316) -11%. The table there is far too bright instead (+132% at (0, 90, 0.5): region 7).
TEST(StabilityRegions, LightCrossingAPoleLosesWhatLiesBeyondIt) {
    Measured m = measure(cell(0, 90, 0, 0.5));
    print("pole", m);
    expect_in(lobe_ratio(m.xu, m.ref, 0), 0.35, 0.55, "xu R / exact R at the pole (0.44)");
    expect_in(lobe_ratio(m.xu, m.ref, 1), 0.39, 0.60, "xu TT / exact TT at the pole (0.49)");
    expect_in(signed_error(m.xu, m.ref), -0.52, -0.34, "xu total (-0.43)");
    expect_in(signed_error(m.table, m.ref), 1.0, 1.65, "table total (+1.32)");
    double on_pole =
        signed_error(convolve_xu(FiberParams{}, cell(-20, 90, 0, 0.316).wo(), cell(-20, 90, 0, 0.316).xi(), 0.316),
                     reference_at(cell(-20, 90, 0, 0.316)));
    double near_pole =
        signed_error(convolve_xu(FiberParams{}, cell(-20, 80, 0, 0.316).wo(), cell(-20, 80, 0, 0.316).xi(), 0.316),
                     reference_at(cell(-20, 80, 0, 0.316)));
    std::printf("[ stability ] pole, lambda 0.316: xu %+.4f at theta_xi 90, %+.4f at 80\n", on_pole, near_pole);
    expect_in(on_pole, -0.30, -0.19, "xu at theta_xi 90 (-0.24)");
    expect_in(near_pole, -0.14, -0.07, "xu at theta_xi 80 (-0.11)");
}

// Region 3 (report: "viewer near the fibre axis"): with theta_o near 90 and the light on the other side,
// theta_d is near 85 degrees. Two causes: R's longitudinal lobe is centred on theta_i = 2 alpha_R -
// theta_o = -104.5 degrees, so its product with the light (theta_xi -80) is centred near -90 and the
// truncation at the pole (region 2) drops about half; and Schlick's N_R is about 0.75-0.8 of the exact
// at theta_d 85 (region 4). Measured at (theta_o 89.5, theta_xi -80, dphi 90, lambda 0.3): xu's R 0.42 of
// the exact (m = 8 changes it by 3%), TT within 0.2%, total -56% (xu); the table, built from the improved
// variant (its Gauss-Hermite rule keeps R inside the poles), +2% (-53% when built from the seed's).
TEST(StabilityRegions, ViewerOnTheFibreAxisLosesHalfOfR) {
    Measured m = measure(cell(89.5, -80, 90, 0.3));
    print("fibre axis", m);
    expect_in(lobe_ratio(m.xu, m.ref, 0), 0.34, 0.50, "xu R / exact R (0.42)");
    EXPECT_LT(stability_error(m.xu, m.ref, 1), 0.01);
    expect_in(signed_error(m.xu, m.ref), -0.66, -0.46, "xu total (-0.56)");
    expect_in(signed_error(m.table, m.ref), -0.05, 0.1, "table total (+0.02)");
}

// Schlick's N_R (glsl/hs_xu.glsl hs_schlick_coefficient) over the exact one at (eta, theta_d, phi).
double schlick_over_exact_NR(double eta, double td_deg, double phi_deg) {
    float td = float(deg(td_deg)), phi = float(deg(phi_deg));
    float sin_td = std::sin(td), cos_td = std::cos(td);
    double c = std::abs(std::cos(0.5 * phi)), approx = 0.0;
    for (int k = 0; k < 7; ++k) approx += sl::hs_schlick_coefficient(k, float(eta), cos_td) * std::pow(c, k);
    double exact = sl::hs_azimuthal_exact(0, phi, sl::hs_bravais_eta1(float(eta), sin_td),
                                          sl::hs_bravais_eta2(float(eta), sin_td), glm::vec3(0.0f), float(eta), sin_td)
                       .x;
    return approx / exact;
}

// Region 4 (report: "R at grazing theta_d and at low eta"): Schlick's Fresnel from eta against the
// exact Bravais-index Fresnel (scripts/xu_accuracy_analysis.md §2). xu's R over the exact R follows
// Schlick's N_R over the exact N_R at the cell's (theta_d, dphi): measured 0.83 against 0.87 at eta 1.55,
// theta_d 40, dphi 30; 0.79 against 0.80 at eta 1.3, theta_d 42.5; and at theta_d 70, dphi 180 (lambda
// 0.3) xu's R is 0.61 of the exact, total -22% (xu); the table, built from the improved variant (R by
// least squares), -4.9% (-23% when built from the seed's).
TEST(StabilityRegions, SchlickRIsLowAtGrazingAnglesAndLowEta) {
    Measured a = measure(cell(40, -40, 30, 0.3));
    expect_in(schlick_over_exact_NR(1.55, 40, 30), 0.84, 0.89, "Schlick / exact N_R at 40, 30 (0.866)");
    expect_in(lobe_ratio(a.xu, a.ref, 0), 0.79, 0.87, "xu R / exact R at eta 1.55, theta_d 40 (0.826)");
    FiberParams low;
    low.eta = 1.3;
    Cell c = cell(42.5, -42.5, 30, 0.3, low);
    double r = lobe_ratio(convolve_xu(c.p, c.wo(), c.xi(), c.lambda), reference_at(c), 0);
    std::printf("[ stability ] R, eta 1.3, theta_d 42.5: xu / exact %.4f, Schlick / exact N_R %.4f\n", r,
                schlick_over_exact_NR(1.3, 42.5, 30));
    expect_in(schlick_over_exact_NR(1.3, 42.5, 30), 0.77, 0.82, "Schlick / exact N_R at eta 1.3 (0.796)");
    expect_in(r, 0.75, 0.83, "xu R / exact R at eta 1.3 (0.79)");
    Measured g = measure(cell(70, -70, 180, 0.3));
    print("grazing", g);
    expect_in(lobe_ratio(g.xu, g.ref, 0), 0.55, 0.67, "xu R / exact R at theta_d 70 (0.61)");
    expect_in(signed_error(g.xu, g.ref), -0.28, -0.17, "xu total (-0.22)");
    expect_in(signed_error(g.table, g.ref), -0.10, -0.01, "table total (-0.049)");
}

// Region 5 (report: "eta' near 2"): at eta 2 (eta' = 2 at theta_d = 0) xu's TRT is low (the glint rule's
// energy is an asymptotic estimate, scripts/xu_accuracy_analysis.md §4, and the fit switches from three
// Gaussians to one at eta' = 2), and TT leaks at dphi 30 (region 1). Measured at theta_o = theta_xi = 0,
// dphi 30: TRT 0.71 of the exact at lambda 0.3, 0.53 at 0.05; totals +12% and +14%.
TEST(StabilityRegions, TRTIsLowNearEtaPrimeTwo) {
    FiberParams p;
    p.eta = 2.0;
    Cell wide = cell(0, 0, 30, 0.3, p), narrow = cell(0, 0, 30, 0.05, p);
    Lobes xw = convolve_xu(p, wide.wo(), wide.xi(), wide.lambda), rw = reference_at(wide);
    Lobes xn = convolve_xu(p, narrow.wo(), narrow.xi(), narrow.lambda), rn = reference_at(narrow);
    std::printf("[ stability ] eta 2: TRT xu / exact %.4f (lambda 0.3), %.4f (0.05); total %+.4f, %+.4f\n",
                lobe_ratio(xw, rw, 2), lobe_ratio(xn, rn, 2), signed_error(xw, rw), signed_error(xn, rn));
    expect_in(lobe_ratio(xw, rw, 2), 0.64, 0.78, "TRT at lambda 0.3 (0.71)");
    expect_in(lobe_ratio(xn, rn, 2), 0.45, 0.61, "TRT at lambda 0.05 (0.53)");
    expect_in(signed_error(xw, rw), 0.08, 0.16, "total at lambda 0.3 (+0.12)");
    expect_in(signed_error(xn, rn), 0.10, 0.19, "total at lambda 0.05 (+0.14)");
}

// Region 6 (report: "far tails of wide lights"): xu replaces the light's longitudinal profile g^c(theta_i)
// by a Gaussian of the same energy (DESIGN §4.7), whose tail is far thinner than e^{kappa (cos - 1)} 90 to
// 120 degrees from its centre. A cell lit only by that tail (theta_o 60, theta_xi 60, dphi 180, lambda
// 0.5: TT wants theta_i near -60) is 1e-4 of the brightest in its map; measured xu's TT 0.07 of the
// exact, total -90%; at theta_xi 30, -50%.
TEST(StabilityRegions, FarTailsOfWideLightsAreTooThin) {
    Measured m = measure(cell(60, 60, 180, 0.5));
    print("far tail", m);
    expect_in(lobe_ratio(m.xu, m.ref, 1), 0.04, 0.11, "xu TT / exact TT (0.072)");
    expect_in(signed_error(m.xu, m.ref), -0.95, -0.83, "xu total (-0.90)");
    Cell c = cell(60, 30, 180, 0.5);
    double e = signed_error(convolve_xu(c.p, c.wo(), c.xi(), c.lambda), reference_at(c));
    std::printf("[ stability ] far tail at theta_xi 30: xu %+.4f\n", e);
    expect_in(e, -0.60, -0.40, "xu total at theta_xi 30 (-0.50)");
}

// Region 7 (report: "table in dim, steep corners"): the table interpolates I / (integral of G) linearly
// between nodes; where I falls by orders of magnitude between neighbouring nodes (the poles, the far
// side of a lobe), a dim cell takes its bright neighbour's value. Measured against its own source (the
// improved variant, at the shader's 80 x 48 x 20 x 14): table / source 4.69 at (theta_o 70, theta_xi 0,
// dphi 90, lambda 0.3), total +273%; at (-90, -60, 0, 0.5) total +1950% (the exact total there is 1e-6 of
// its map's brightest). Built from the seed's variant at 64 x 24 x 32 x 10 they were 16.8, +815% and +1641%.
TEST(StabilityRegions, TableIsFarTooBrightInDimSteepCorners) {
    Measured m = measure(cell(70, 0, 90, 0.3));
    print("table corner", m);
    Lobes source = convolve_xu_improved(FiberParams{}, cell(70, 0, 90, 0.3).wo(), cell(70, 0, 90, 0.3).xi(), 0.3);
    double ratio = test::luminance(m.table.total()) / test::luminance(source.total());
    std::printf("[ stability ] table corner: table / its source %.3f\n", ratio);
    expect_in(ratio, 3.6, 6.6, "table / its source at (70, 0, 90) (4.69)");
    expect_in(signed_error(m.table, m.ref), 2.2, 3.7, "table total (+2.73)");
    EXPECT_LT(std::abs(signed_error(m.xu, m.ref)), 0.25) << "xu itself is within 18% there";
    Measured a = measure(cell(-90, -60, 0, 0.5));
    print("table axis", a);
    expect_in(signed_error(a.table, a.ref), 15.0, 24.0, "table total at the axis (+19.5)");
}

struct RegionErrors {
    std::vector<double> xu, table;
};

double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[size_t(q * double(v.size() - 1) + 0.5)];
}

// n random cells of the report's default parameters, drawn until `inside` accepts them.
template <class Draw>
RegionErrors region_errors(unsigned seed, int n, Draw draw) {
    std::mt19937 rng(seed);
    auto u = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
    RegionErrors e;
    while (int(e.xu.size()) < n) {
        Cell c{};
        if (!draw(u, c)) continue;
        Measured m = measure(c);
        e.xu.push_back(stability_error(m.xu, m.ref));
        e.table.push_back(stability_error(m.table, m.ref));
    }
    for (auto* v : {&e.xu, &e.table})
        std::printf("[ stability ] %s: median %.4f p90 %.4f max %.4f\n", v == &e.xu ? "xu" : "table", quantile(*v, 0.5),
                    quantile(*v, 0.9), quantile(*v, 1.0));
    return e;
}

// The valid region, forward half (report: "Valid region"): dphi 140..180 (outside TT's forbidden range and
// its edge), |theta_o|, |theta_xi| <= 40 with the light within 20 degrees of the specular cone
// (|theta_o + theta_xi| <= 20, so theta_d <= 40), the light at least 2 lambda from the poles, lambda
// 0.01..2. Measured on these 40 cells: xu median 2.4%, p90 5.6%, max 6.6%; the table (built from the
// improved variant) median 2.0%, p90 4.7%, max 18% (its interpolation, region 7; built from the seed's at
// 64 x 24 x 32 x 10: 5.0%, 8.9%, 27%).
TEST(StabilityValidRegion, ForwardHalfNearTheSpecularConeWithinTenPercent) {
    RegionErrors e = region_errors(21, 40, [](auto& u, Cell& c) {
        c.theta_xi_deg = u(-40, 40), c.theta_o_deg = u(-40, 40);
        c.lambda = std::exp(u(std::log(0.01), std::log(2.0)));
        if (std::abs(c.theta_xi_deg) + 2.0 * c.lambda * 180 / kPi > 85 || std::abs(c.theta_o_deg + c.theta_xi_deg) > 20)
            return false;
        c.dphi_deg = u(140, 180);
        return true;
    });
    EXPECT_LT(quantile(e.xu, 0.5), 0.04);
    EXPECT_LT(quantile(e.xu, 1.0), 0.10);
    EXPECT_LT(quantile(e.table, 0.5), 0.05);
    EXPECT_LT(quantile(e.table, 0.9), 0.08);
}

// The valid region for wide lights: lambda 0.5..2, |theta_o| <= 40, |theta_xi| <= 30, any dphi (a wide
// light averages TT's leak away). Measured on these 40 cells: xu median 2.0%, p90 4.8%, max 7.4%; the
// table median 0.9%, p90 3.5%, max 13% (built from the seed's variant at 64 x 24 x 32 x 10: 2.0%, 7.3%, 15%).
TEST(StabilityValidRegion, WideLightsWithinTenPercent) {
    RegionErrors e = region_errors(24, 40, [](auto& u, Cell& c) {
        c.theta_xi_deg = u(-40, 40), c.theta_o_deg = u(-40, 40);
        c.lambda = std::exp(u(std::log(0.5), std::log(2.0)));
        if (std::abs(c.theta_xi_deg) > 30) return false;
        c.dphi_deg = u(0, 180);
        return true;
    });
    EXPECT_LT(quantile(e.xu, 0.5), 0.035);
    EXPECT_LT(quantile(e.xu, 1.0), 0.10);
    EXPECT_LT(quantile(e.table, 0.5), 0.02);
    EXPECT_LT(quantile(e.table, 0.9), 0.06);
}

} // namespace
} // namespace hairshade
