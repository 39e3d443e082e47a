// SRBF fitting: texels of the downsampled map, weighted spherical k-means, NNLS amplitudes, Ceres
// Levenberg-Marquardt over all parameters, and the radiance / diffuse / glossy error measures.
#include "fit/fit.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <ceres/ceres.h>
#include <glm/geometric.hpp>

#include "input_error.h"
#include "constants.h"

namespace hairshade {
namespace {

using Vec3 = glm::dvec3;
constexpr int kMaxLights = 128;
constexpr double kMaxLambda = 4.0; // wider than this a light is nearly constant over the sphere
// The optimisation runs in rounds over fixed sparse supports (the texels each light can reach). Within a
// round a light may widen at most kRoundGrowth-fold and move at most its reach (max(2 texels, lambda / 2),
// at most kMaxReach); its support is every texel within that reach of where its G at the widest, times its
// amplitude, exceeds kSupportFloor x the map's mean luminance.
constexpr double kRoundGrowth = 1.5;
constexpr double kMaxReach = 0.5;
constexpr double kSupportFloor = 1e-3; // 1e-4 and 1e-2 fit the Blender maps as well (40 lights), 1.4x slower / faster
constexpr int kRoundIterations = 20;
constexpr int kMaxRounds = 30;
// A round that lowers the cost by less than this fraction ends the fit: on the Blender maps (40 lights) the
// third round gains about 1e-4 and later ones creep on at 5e-5 to 2e-4 each with no visible change in the
// error measures.
constexpr double kRoundProgress = 1e-3;
constexpr int kRevivalRounds = 3;      // rounds that start by moving dead lights
constexpr double kDeadEnergy = 1e-5;   // a light with less than this fraction of the map's energy is dead
constexpr int kConvolutionWidth = 256; // map resolution of the diffuse and glossy measures
constexpr int kMeasureNormals = 256;

using Progress = ProgressFn;

void report(const Progress& progress, const char* stage, double fraction) {
    if (progress) progress(stage, std::clamp(fraction, 0.0, 1.0));
}

double luminance(const Vec3& rgb) { return 0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z; }

// glsl/hs_display.glsl's equirect direction: theta from the zenith (+y), phi the longitude.
Vec3 direction_of(double theta, double phi) {
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

// kappa = 2 / lambda^2 of G(w; xi, lambda) = exp(kappa (w.xi - 1))   DESIGN §3 (Xu's form), §4.4
double kappa_of(double lambda) { return 2.0 / (lambda * lambda); }

// ---- the map's texels and their quadrature ------------------------------------------------------------

// Unit directions and weights (summing to 1) of a texel's n x n Gauss-Legendre rule in (theta, phi) with the
// solid-angle factor sin theta: the texel's solid-angle mean, as downsample()'s box filter forms it.
// Capacity 4 holds the 2 x 2 rule every texel keeps; 256 the finer rules made when a narrow light needs them.
template <int Capacity>
struct TexelQuadrature {
    std::array<Vec3, Capacity> points;
    std::array<double, Capacity> weights;
    int count = 0;
};
using CoarseQuadrature = TexelQuadrature<4>;
using FineQuadrature = TexelQuadrature<256>;

struct MapTexel {
    double theta, phi,
        size; // centre (phi with the map's rotation) and angular height pi / rows (= width 2 pi / columns)
    Vec3 centre;
    double solid_angle;
    double sqrt_solid_angle;
    Vec3 radiance;
    double weight;           // max(luminance, 0) x solid angle: the k-means weight
    CoarseQuadrature coarse; // 2 x 2
};

// Gauss-Legendre nodes on [-1, 1] and their weights, for 2, 4, 8 and 16 points.
struct GaussLegendreRule {
    std::vector<double> nodes, weights;
};

// The rule from its positive nodes and their weights (it is symmetric).
GaussLegendreRule symmetric_rule(const std::vector<double>& nodes, const std::vector<double>& weights) {
    GaussLegendreRule r;
    for (size_t i = nodes.size(); i-- > 0;) r.nodes.push_back(-nodes[i]), r.weights.push_back(weights[i]);
    for (size_t i = 0; i < nodes.size(); ++i) r.nodes.push_back(nodes[i]), r.weights.push_back(weights[i]);
    return r;
}

const GaussLegendreRule& gauss_legendre(int n) {
    static const GaussLegendreRule two = symmetric_rule({0.5773502691896257}, {1.0});
    static const GaussLegendreRule four =
        symmetric_rule({0.3399810435848563, 0.8611363115940526}, {0.6521451548625461, 0.3478548451374538});
    static const GaussLegendreRule eight =
        symmetric_rule({0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363},
                       {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903762});
    static const GaussLegendreRule sixteen =
        symmetric_rule({0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                        0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499},
                       {0.1894506104550685, 0.1826034150449236, 0.1691565193950026, 0.1495959888165768,
                        0.1246289712555340, 0.0951585116824929, 0.0622535239386478, 0.0271524594117541});
    return n == 2 ? two : n == 4 ? four : n == 8 ? eight : sixteen;
}

template <int Capacity>
void fill_quadrature(const MapTexel& t, int order, TexelQuadrature<Capacity>& q) {
    const GaussLegendreRule& rule = gauss_legendre(order);
    q.count = 0;
    double total = 0.0;
    for (size_t i = 0; i < rule.nodes.size(); ++i) {
        const double theta = t.theta + 0.5 * t.size * rule.nodes[i];
        const double sin_theta = std::sin(theta);
        for (size_t j = 0; j < rule.nodes.size(); ++j) {
            q.points[size_t(q.count)] = direction_of(theta, t.phi + 0.5 * t.size * rule.nodes[j]);
            total += q.weights[size_t(q.count)] = rule.weights[i] * rule.weights[j] * sin_theta;
            ++q.count;
        }
    }
    for (int i = 0; i < q.count; ++i) q.weights[size_t(i)] /= total;
}

// The rule a light needs over a texel: 2 x 2 for lights wider than the texel (fourth order in size / lambda)
// and for texels beyond 4 lambda of the light, where G < e^-16; else n x n with n = 4, 8, 16 down to half,
// a quarter, a sixth of a texel (the narrowest, by the bounds): the points stay about lambda / 2 apart or
// closer. (With points lambda apart a fit puts narrow lights between them and overstates their energy.)
int quadrature_order(const MapTexel& t, const Vec3& xi, double lambda) {
    if (lambda >= t.size) return 2;
    if (glm::dot(t.centre, xi) < std::cos(std::min(kPi, t.size + 4.0 * lambda))) return 2;
    return lambda >= 0.5 * t.size ? 4 : lambda >= 0.25 * t.size ? 8 : 16;
}

MapTexel map_texel(const EnvironmentMap& map, int x, int y) {
    const Image& img = map.radiance;
    // The map's rotation about +y only shifts phi: take it from the map's own texel direction.
    const glm::vec3 d = map.texel_direction(x, y);
    MapTexel t;
    t.size = kPi / img.height;
    t.theta = (y + 0.5) * t.size;
    t.phi = std::atan2(double(d.x), -double(d.z));
    t.centre = direction_of(t.theta, t.phi);
    t.solid_angle = map.texel_solid_angle(y);
    t.sqrt_solid_angle = std::sqrt(t.solid_angle);
    t.radiance = Vec3(img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2));
    t.weight = std::max(luminance(t.radiance), 0.0) * t.solid_angle;
    fill_quadrature(t, 2, t.coarse);
    return t;
}

std::vector<MapTexel> map_texels(const EnvironmentMap& map) {
    std::vector<MapTexel> texels;
    texels.reserve(size_t(map.radiance.width) * map.radiance.height);
    for (int y = 0; y < map.radiance.height; ++y)
        for (int x = 0; x < map.radiance.width; ++x) texels.push_back(map_texel(map, x, y));
    return texels;
}

template <int Capacity>
double quadrature_srbf(const TexelQuadrature<Capacity>& q, const Vec3& xi, double kappa) {
    double sum = 0.0;
    for (int i = 0; i < q.count; ++i)
        sum += q.weights[size_t(i)] * std::exp(kappa * (glm::dot(q.points[size_t(i)], xi) - 1.0));
    return sum;
}

// The texel mean of G(.; xi, lambda).
double texel_srbf(const MapTexel& t, const Vec3& xi, double lambda) {
    const double kappa = kappa_of(lambda);
    // Every point w of the texel has w.xi <= centre.xi + |w - centre| < centre.xi + size.
    if (kappa * (glm::dot(t.centre, xi) + t.size - 1.0) < -60.0) return 0.0;
    const int order = quadrature_order(t, xi, lambda);
    if (order == 2) return quadrature_srbf(t.coarse, xi, kappa);
    FineQuadrature fine;
    fill_quadrature(t, order, fine);
    return quadrature_srbf(fine, xi, kappa);
}

// ---- the lights ------------------------------------------------------------------------------------

struct FitLight {
    Vec3 centre;
    double lambda;
    Vec3 L;

    double peak() const { return std::max({L.x, L.y, L.z}); }
    // max_c L_c times the integral of G over the sphere, 2 pi (1 - e^{-2 kappa}) / kappa (srbf_integral).
    double energy() const {
        const double kappa = kappa_of(lambda);
        return peak() * 2.0 * kPi * (1.0 - std::exp(-2.0 * kappa)) / kappa;
    }
};

struct LambdaRange {
    double min, max;
};

// The narrowest light: a sixth of a texel height of a map of `height` rows. A source narrower than the
// fitting map's texels (the sun, 0.5 degrees) is then fitted with its energy: a wider floor spreads it over
// the neighbouring texels (in longitude a texel is only sin theta as wide as high), and least squares then
// gives it more than its energy: up to twice at a texel, 15-20% at a quarter texel (the Blender interior).
// A narrower floor lets the fit of a map without a sun put spikes where the map has none (Blender studio,
// 128 lights: full-resolution error 0.70, 0.96, 1.18 at a quarter, a sixth, an eighth).
LambdaRange lambda_range(int height) { return {kPi / (6.0 * height), kMaxLambda}; }

// What the optimisation works on: the fitting map's texels, the bandwidth bounds and the map's scale.
struct FitProblem {
    std::vector<MapTexel> texels;
    LambdaRange range;
    double mean_luminance; // solid-angle mean
    double energy;         // sum of luminance x solid angle
};

FitProblem fit_problem(const EnvironmentMap& fit_map) {
    FitProblem p{map_texels(fit_map), lambda_range(fit_map.radiance.height), 0.0, 0.0};
    for (const MapTexel& t : p.texels) p.energy += t.weight;
    p.mean_luminance = p.energy / (4.0 * kPi);
    return p;
}

// The fit's texel means subtracted from the map, at every texel of the fitting map.
std::vector<Vec3> fit_residuals(const FitProblem& p, const std::vector<FitLight>& lights) {
    std::vector<Vec3> r(p.texels.size());
    for (size_t i = 0; i < p.texels.size(); ++i) {
        r[i] = p.texels[i].radiance;
        for (const FitLight& l : lights) r[i] -= l.L * texel_srbf(p.texels[i], l.centre, l.lambda);
    }
    return r;
}

// ---- initialisation: weighted k-means on the sphere ---------------------------------------------------

// A uniform double in [0, 1) from 53 bits of the generator (std::uniform_real_distribution's algorithm is
// left to the library, so it would not be deterministic across standard libraries).
double uniform01(std::mt19937& rng) {
    const uint64_t a = rng() >> 5, b = rng() >> 6;
    return (double(a) * 67108864.0 + double(b)) / 9007199254740992.0;
}

// An index drawn with probability proportional to p (whose sum is `total` > 0).
size_t draw_index(const std::vector<double>& p, double total, std::mt19937& rng) {
    const double target = uniform01(rng) * total;
    double running = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
        running += p[i];
        if (running > target && p[i] > 0.0) return i;
    }
    for (size_t i = p.size(); i-- > 0;)
        if (p[i] > 0.0) return i;
    return 0;
}

// k-means++ seeding on the sphere with distance 1 - cos: each new centre drawn proportional to weight x
// distance to the nearest centre; where no weight is left (a dark map), the farthest texel.
std::vector<Vec3> kmeans_plus_plus(const std::vector<MapTexel>& texels, int k, std::mt19937& rng) {
    std::vector<double> nearest(texels.size(), 2.0), p(texels.size());
    std::vector<Vec3> centres;
    while (int(centres.size()) < k) {
        double total = 0.0;
        for (size_t i = 0; i < texels.size(); ++i) total += p[i] = texels[i].weight * nearest[i];
        size_t pick = total > 0.0 ? draw_index(p, total, rng)
                                  : size_t(std::max_element(nearest.begin(), nearest.end()) - nearest.begin());
        centres.push_back(texels[pick].centre);
        for (size_t i = 0; i < texels.size(); ++i)
            nearest[i] = std::min(nearest[i], std::max(0.0, 1.0 - glm::dot(texels[i].centre, centres.back())));
    }
    return centres;
}

std::vector<int> nearest_centres(const std::vector<MapTexel>& texels, const std::vector<Vec3>& centres) {
    std::vector<int> assignment(texels.size());
    for (size_t i = 0; i < texels.size(); ++i) {
        double best = -2.0;
        for (size_t k = 0; k < centres.size(); ++k) {
            double c = glm::dot(texels[i].centre, centres[k]);
            if (c > best) best = c, assignment[i] = int(k);
        }
    }
    return assignment;
}

// Lloyd iterations: each centre moves to its cluster's normalised weighted mean direction.
std::vector<int> lloyd(const std::vector<MapTexel>& texels, std::vector<Vec3>& centres, int max_rounds) {
    std::vector<int> assignment = nearest_centres(texels, centres);
    for (int round = 0; round < max_rounds; ++round) {
        std::vector<Vec3> sums(centres.size(), Vec3(0.0));
        for (size_t i = 0; i < texels.size(); ++i) sums[size_t(assignment[i])] += texels[i].weight * texels[i].centre;
        for (size_t k = 0; k < centres.size(); ++k)
            if (glm::length(sums[k]) > 1e-300) centres[k] = glm::normalize(sums[k]);
        std::vector<int> next = nearest_centres(texels, centres);
        if (next == assignment) break;
        assignment.swap(next);
    }
    return assignment;
}

// lambda from a cluster's spread: for G as a density, E[1 - w.xi] = 1 / kappa = lambda^2 / 2 (narrow lobes),
// so lambda = sqrt(2 E[1 - w.xi]), weighted by energy (by solid angle in a dark cluster).
std::vector<double> cluster_widths(const std::vector<MapTexel>& texels, const std::vector<Vec3>& centres,
                                   const std::vector<int>& assignment, LambdaRange range) {
    const size_t k = centres.size();
    std::vector<double> weight(k, 0.0), spread(k, 0.0), area(k, 0.0), area_spread(k, 0.0);
    for (size_t i = 0; i < texels.size(); ++i) {
        const size_t c = size_t(assignment[i]);
        const double d = std::max(0.0, 1.0 - glm::dot(texels[i].centre, centres[c]));
        weight[c] += texels[i].weight, spread[c] += texels[i].weight * d;
        area[c] += texels[i].solid_angle, area_spread[c] += texels[i].solid_angle * d;
    }
    std::vector<double> widths(k);
    for (size_t c = 0; c < k; ++c) {
        double mean = weight[c] > 0.0 ? spread[c] / weight[c] : area[c] > 0.0 ? area_spread[c] / area[c] : 0.125;
        widths[c] = std::clamp(std::sqrt(2.0 * mean), range.min, 2.0);
    }
    return widths;
}

// ---- initialisation: amplitudes by non-negative least squares ------------------------------------------

// min_x |A x - b|^2 subject to x >= 0 from the normal equations G x = r by projected Gauss-Seidel
// (coordinate descent from x, each coordinate clamped at 0): each step lowers the objective, and the sweeps
// converge for positive semi-definite G.
void nnls_gauss_seidel(const std::vector<double>& gram, const std::vector<double>& rhs, int sweeps,
                       std::vector<double>& x) {
    const size_t n = x.size();
    for (int s = 0; s < sweeps; ++s) {
        double change = 0.0, scale = 0.0;
        for (size_t j = 0; j < n; ++j) {
            const double gjj = gram[j * n + j];
            if (!(gjj > 0.0)) continue;
            double gx = 0.0;
            for (size_t k = 0; k < n; ++k) gx += gram[j * n + k] * x[k];
            const double next = std::max(0.0, x[j] + (rhs[j] - gx) / gjj);
            change = std::max(change, std::abs(next - x[j]));
            scale = std::max(scale, next);
            x[j] = next;
        }
        if (change <= 1e-12 * scale) break;
    }
}

// The normal equations of the amplitudes: Gram matrix sum Omega Gbar_j Gbar_k (n x n) and right-hand sides
// sum Omega Gbar_j map_c (3 x n), Gbar the texel means, over the lights that reach each texel.
struct NormalEquations {
    std::vector<double> gram, rhs;
};

NormalEquations amplitude_normal_equations(const std::vector<MapTexel>& texels, const std::vector<FitLight>& lights,
                                           const Progress& progress) {
    const size_t n = lights.size();
    NormalEquations e{std::vector<double>(n * n, 0.0), std::vector<double>(3 * n, 0.0)};
    std::vector<std::pair<size_t, double>> seen;
    for (size_t i = 0; i < texels.size(); ++i) {
        const MapTexel& t = texels[i];
        seen.clear();
        for (size_t j = 0; j < n; ++j)
            if (double g = texel_srbf(t, lights[j].centre, lights[j].lambda); g > 0.0)
                seen.push_back({j, t.sqrt_solid_angle * g});
        for (size_t a = 0; a < seen.size(); ++a) {
            for (size_t b = a; b < seen.size(); ++b)
                e.gram[seen[a].first * n + seen[b].first] += seen[a].second * seen[b].second;
            for (int c = 0; c < 3; ++c)
                e.rhs[size_t(c) * n + seen[a].first] += seen[a].second * t.sqrt_solid_angle * t.radiance[c];
        }
        if (i % 1024 == 0) report(progress, "amplitudes", 0.8 * double(i) / double(texels.size()));
    }
    for (size_t j = 0; j < n; ++j)
        for (size_t k = 0; k < j; ++k) e.gram[j * n + k] = e.gram[k * n + j];
    return e;
}

// RGB amplitudes >= 0 minimising sum Omega |sum_j L_j Gbar_j - map|^2 for fixed centres and widths, from the
// lights' present amplitudes: seed §1's SRBF kernel expansion, whose coefficients "can be obtained by least
// squares", here non-negative.
void fit_amplitudes(const std::vector<MapTexel>& texels, std::vector<FitLight>& lights, const Progress& progress) {
    const NormalEquations e = amplitude_normal_equations(texels, lights, progress);
    const size_t n = lights.size();
    for (int c = 0; c < 3; ++c) {
        std::vector<double> x(n);
        for (size_t j = 0; j < n; ++j) x[j] = lights[j].L[c];
        nnls_gauss_seidel(e.gram, std::vector<double>(e.rhs.begin() + c * n, e.rhs.begin() + (c + 1) * n), 500, x);
        for (size_t j = 0; j < n; ++j) lights[j].L[c] = x[j];
        report(progress, "amplitudes", 0.8 + 0.2 * (c + 1) / 3.0);
    }
}

std::vector<FitLight> initial_lights(const FitProblem& p, int count, uint32_t seed, const Progress& progress) {
    const std::vector<MapTexel>& texels = p.texels;
    std::mt19937 rng(seed);
    report(progress, "initialise", 0.0);
    std::vector<Vec3> centres = kmeans_plus_plus(texels, count, rng);
    report(progress, "initialise", 0.3);
    std::vector<int> assignment = lloyd(texels, centres, 50);
    report(progress, "initialise", 0.9);
    std::vector<double> widths = cluster_widths(texels, centres, assignment, p.range);
    std::vector<FitLight> lights;
    for (int k = 0; k < count; ++k) lights.push_back({centres[size_t(k)], widths[size_t(k)], Vec3(0.0)});
    report(progress, "initialise", 1.0);
    fit_amplitudes(texels, lights, progress);
    return lights;
}

// ---- Levenberg-Marquardt with Ceres: one round ----------------------------------------------------------

// A light as one round's Ceres problem sees it, unconstrained: its centre moved from the round's origin by
// (u, v) = b (tanh s1, tanh s2) in the tangent plane (gnomonic, so the centre stays within the reach),
// lambda = lambda_min + (lambda_max - lambda_min) logistic(t) with lambda_max = kRoundGrowth x the round's
// start (like log lambda near lambda_min), and RGB amplitudes L = a^2. Hard bounds would do instead, but
// Ceres projects a step onto them, and steps that push a light already at a bound are cut to almost
// nothing, which ends the whole solve.
struct RoundLight {
    Vec3 origin, e1, e2;
    double b; // |u|, |v| <= b = tan(reach) / sqrt 2
    double reach;
    double lambda_min, lambda_max; // this round's
    double move[2] = {0.0, 0.0};   // s1, s2
    double width[1] = {0.0};       // t
    double root_L[3] = {0.0, 0.0, 0.0};
};

double logistic(double t) { return 1.0 / (1.0 + std::exp(-t)); }

// A unit vector and two more completing a right-handed frame.
void tangent_frame(const Vec3& n, Vec3& e1, Vec3& e2) {
    const Vec3 a = std::abs(n.y) < 0.9 ? Vec3(0.0, 1.0, 0.0) : Vec3(1.0, 0.0, 0.0);
    e1 = glm::normalize(glm::cross(a, n));
    e2 = glm::cross(n, e1);
}

RoundLight round_light(const FitLight& l, const FitProblem& p) {
    RoundLight r;
    r.origin = l.centre;
    tangent_frame(l.centre, r.e1, r.e2);
    r.reach = std::min(kMaxReach, std::max(2.0 * p.texels[0].size, 0.5 * l.lambda));
    r.b = std::tan(r.reach) / std::sqrt(2.0);
    r.lambda_min = p.range.min;
    r.lambda_max = std::min(p.range.max, kRoundGrowth * l.lambda);
    const double f = std::clamp((l.lambda - r.lambda_min) / (r.lambda_max - r.lambda_min), 0.01, 0.99);
    r.width[0] = std::log(f / (1.0 - f));
    for (int c = 0; c < 3; ++c) r.root_L[c] = std::sqrt(std::max(0.0, l.L[c]));
    return r;
}

// The centre, lambda and amplitude a round light's parameters stand for, with their derivatives.
struct LightState {
    Vec3 centre, dcentre_ds1, dcentre_ds2;
    double lambda, dlambda_dt;
    Vec3 L;
};

LightState light_state(const RoundLight& r, const double* move, const double* width, const double* root_L) {
    LightState st;
    const double t1 = std::tanh(move[0]), t2 = std::tanh(move[1]);
    const Vec3 q = r.origin + (r.b * t1) * r.e1 + (r.b * t2) * r.e2;
    const double len = glm::length(q);
    st.centre = q / len;
    // d(q/|q|) = (I - c c^T) dq / |q|
    st.dcentre_ds1 = (r.e1 - st.centre * glm::dot(st.centre, r.e1)) * (r.b * (1.0 - t1 * t1) / len);
    st.dcentre_ds2 = (r.e2 - st.centre * glm::dot(st.centre, r.e2)) * (r.b * (1.0 - t2 * t2) / len);
    const double sigma = logistic(width[0]);
    st.lambda = r.lambda_min + (r.lambda_max - r.lambda_min) * sigma;
    st.dlambda_dt = (r.lambda_max - r.lambda_min) * sigma * (1.0 - sigma);
    st.L = Vec3(root_L[0] * root_L[0], root_L[1] * root_L[1], root_L[2] * root_L[2]);
    return st;
}

FitLight fit_light(const RoundLight& r) {
    const LightState st = light_state(r, r.move, r.width, r.root_L);
    return {st.centre, st.lambda, st.L};
}

// The lights each texel's residuals see, by index.
using Supports = std::vector<std::vector<int>>;

// The texels a round light can reach (see kSupportFloor).
Supports round_supports(const FitProblem& p, const std::vector<RoundLight>& lights) {
    const double floor = kSupportFloor * p.mean_luminance;
    Supports supports(p.texels.size());
    for (size_t j = 0; j < lights.size(); ++j) {
        const RoundLight& r = lights[j];
        const double peak = std::max(
            {r.root_L[0] * r.root_L[0], r.root_L[1] * r.root_L[1], r.root_L[2] * r.root_L[2], p.mean_luminance});
        const double log_floor = peak > 0.0 && floor > 0.0 ? std::log(floor / peak) : std::log(kSupportFloor);
        // G(alpha) = exp(kappa (cos alpha - 1)) at the widest lambda falls to the floor at alpha_floor.
        const double alpha_floor = std::acos(std::clamp(1.0 + log_floor / kappa_of(r.lambda_max), -1.0, 1.0));
        const double cos_reach = std::cos(std::min(kPi, alpha_floor + r.reach));
        for (size_t i = 0; i < p.texels.size(); ++i)
            if (glm::dot(p.texels[i].centre, r.origin) >= cos_reach) supports[i].push_back(int(j));
    }
    return supports;
}

// seed §2's environment light sum_j L_j G(w . xi_j; lambda_j), fitted by least squares weighted by solid angle:
// the three residuals sqrt(Omega) (background + sum_k L_k Gbar_k - map) of one texel over the lights of its
// support, Gbar the texel mean of G; background holds the (frozen) contribution of the lights outside it.
// Parameter blocks per light: s (2), t (1), a (3) of RoundLight. The quadrature follows the light's current
// width and distance (quadrature_order).
// DESIGN §3: G = exp(kappa (w.xi - 1)), kappa = 2 / lambda^2, so dG/dxi = kappa G w and
// dG/dlambda = 2 kappa (1 - w.xi) G / lambda.
class TexelCost final : public ceres::CostFunction {
public:
    TexelCost(const MapTexel& texel, std::vector<const RoundLight*> lights, const Vec3& background)
        : texel_(texel), lights_(std::move(lights)), target_(texel.radiance - background) {
        set_num_residuals(3);
        for (size_t k = 0; k < lights_.size(); ++k) {
            mutable_parameter_block_sizes()->push_back(2);
            mutable_parameter_block_sizes()->push_back(1);
            mutable_parameter_block_sizes()->push_back(3);
        }
    }

    bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
        Vec3 model(0.0);
        for (size_t k = 0; k < lights_.size(); ++k) {
            const double* root_L = parameters[3 * k + 2];
            const LightState st = light_state(*lights_[k], parameters[3 * k], parameters[3 * k + 1], root_L);
            const TexelMean g = texel_mean(st);
            model += st.L * g.value;
            if (jacobians) write_jacobians(jacobians + 3 * k, st, root_L, g);
        }
        for (int c = 0; c < 3; ++c) residuals[c] = texel_.sqrt_solid_angle * (model[c] - target_[c]);
        return std::isfinite(residuals[0] + residuals[1] + residuals[2]);
    }

private:
    // The texel mean of G and its derivatives by the centre (ambient) and by lambda.
    struct TexelMean {
        double value = 0.0;
        Vec3 dcentre{0.0};
        double dlambda = 0.0;
    };

    TexelMean texel_mean(const LightState& st) const {
        const int order = quadrature_order(texel_, st.centre, st.lambda);
        if (order == 2) return texel_mean(texel_.coarse, st);
        FineQuadrature fine;
        fill_quadrature(texel_, order, fine);
        return texel_mean(fine, st);
    }

    template <int Capacity>
    static TexelMean texel_mean(const TexelQuadrature<Capacity>& q, const LightState& st) {
        const double kappa = kappa_of(st.lambda);
        TexelMean m;
        for (int i = 0; i < q.count; ++i) {
            const Vec3& w = q.points[size_t(i)];
            const double c = glm::dot(w, st.centre);
            const double g = q.weights[size_t(i)] * std::exp(kappa * (c - 1.0));
            m.value += g;
            m.dcentre += (kappa * g) * w;
            m.dlambda += 2.0 * kappa * (1.0 - c) * g / st.lambda;
        }
        return m;
    }

    // Row-major 3 x block size: residual channel c by parameter i.
    void write_jacobians(double** j, const LightState& st, const double* root_L, const TexelMean& g) const {
        const double s = texel_.sqrt_solid_angle;
        const double ds1 = glm::dot(g.dcentre, st.dcentre_ds1), ds2 = glm::dot(g.dcentre, st.dcentre_ds2);
        if (j[0])
            for (int c = 0; c < 3; ++c) j[0][c * 2] = s * st.L[c] * ds1, j[0][c * 2 + 1] = s * st.L[c] * ds2;
        if (j[1])
            for (int c = 0; c < 3; ++c) j[1][c] = s * st.L[c] * g.dlambda * st.dlambda_dt;
        if (j[2])
            for (int c = 0; c < 3; ++c)
                for (int i = 0; i < 3; ++i) j[2][c * 3 + i] = c == i ? s * 2.0 * root_L[c] * g.value : 0.0;
    }

    const MapTexel& texel_;
    std::vector<const RoundLight*> lights_;
    Vec3 target_;
};

// Reports the optimisation's progress as iterations done of the whole budget.
class ProgressCallback final : public ceres::IterationCallback {
public:
    ProgressCallback(const Progress& progress, int done, int budget)
        : progress_(progress), done_(done), budget_(budget) {}
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
        report(progress_, "optimise", double(done_ + summary.iteration) / double(std::max(budget_, 1)));
        return ceres::SOLVER_CONTINUE;
    }

private:
    const Progress& progress_;
    int done_, budget_;
};

ceres::Solver::Options solver_options(int iterations) {
    ceres::Solver::Options options;
    options.minimizer_type = ceres::TRUST_REGION;
    options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE; // no threaded BLAS: deterministic
    options.num_threads = 1;
    options.max_num_iterations = iterations;
    options.function_tolerance = 1e-10;
    options.gradient_tolerance = 1e-14;
    options.parameter_tolerance = 1e-12;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    return options;
}

struct RoundOutcome {
    int iterations;
    double relative_decrease; // of the round's cost
};

// One round: the lights' supports and the backgrounds frozen, a Ceres solve of up to `iterations`.
RoundOutcome solve_round(const FitProblem& p, std::vector<FitLight>& lights, int iterations, int done, int budget,
                         const Progress& progress) {
    std::vector<RoundLight> round;
    for (const FitLight& l : lights) round.push_back(round_light(l, p));
    const Supports supports = round_supports(p, round);

    ceres::Problem problem;
    for (size_t i = 0; i < p.texels.size(); ++i) {
        if (supports[i].empty()) continue;
        std::vector<bool> inside(lights.size(), false);
        std::vector<const RoundLight*> seen;
        std::vector<double*> blocks;
        for (int j : supports[i]) {
            inside[size_t(j)] = true;
            RoundLight& r = round[size_t(j)];
            seen.push_back(&r);
            blocks.insert(blocks.end(), {r.move, r.width, r.root_L});
        }
        Vec3 background(0.0);
        for (size_t j = 0; j < lights.size(); ++j)
            if (!inside[j]) background += lights[j].L * texel_srbf(p.texels[i], lights[j].centre, lights[j].lambda);
        problem.AddResidualBlock(new TexelCost(p.texels[i], std::move(seen), background), nullptr, blocks);
    }

    ceres::Solver::Options options = solver_options(iterations);
    ProgressCallback callback(progress, done, budget);
    options.callbacks.push_back(&callback);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);

    for (size_t j = 0; j < lights.size(); ++j) lights[j] = fit_light(round[j]);
    const double decrease =
        summary.initial_cost > 0.0 ? (summary.initial_cost - summary.final_cost) / summary.initial_cost : 0.0;
    return {std::max(0, int(summary.iterations.size()) - 1), decrease};
}

// ---- Levenberg-Marquardt with Ceres: the rounds ---------------------------------------------------------

// Lights that carry almost no energy (nothing to fit near their k-means cluster, or pushed out by their
// neighbours) cannot come back by themselves, as their other derivatives vanish with their amplitude: each
// is moved to the texel where the map most exceeds the fit (|residual| sqrt(Omega), the square root of what
// a texel-sized light there would gain), two texels wide, with that excess as its amplitude. Returns how many.
int revive_dead_lights(const FitProblem& p, std::vector<FitLight>& lights) {
    std::vector<size_t> dead;
    for (size_t j = 0; j < lights.size(); ++j)
        if (lights[j].energy() <= kDeadEnergy * p.energy) dead.push_back(j);
    if (dead.empty() || !(p.energy > 0.0)) return 0;
    std::vector<Vec3> residual = fit_residuals(p, lights);
    const double lambda = std::clamp(2.0 * p.texels[0].size, p.range.min, p.range.max);
    int revived = 0;
    for (size_t j : dead) {
        size_t best = 0;
        double best_gain = 0.0;
        for (size_t i = 0; i < p.texels.size(); ++i) {
            const double gain = luminance(residual[i]) * p.texels[i].sqrt_solid_angle;
            if (gain > best_gain) best_gain = gain, best = i;
        }
        if (!(best_gain > 0.0)) break;
        FitLight l{p.texels[best].centre, lambda, glm::max(residual[best], Vec3(0.0))};
        for (size_t i = 0; i < p.texels.size(); ++i) residual[i] -= l.L * texel_srbf(p.texels[i], l.centre, lambda);
        lights[j] = l;
        ++revived;
    }
    return revived;
}

// Levenberg-Marquardt in rounds of at most kRoundIterations (each round's lights re-centred and its supports
// redrawn, the amplitudes re-solved before it), the first few starting by moving dead lights, until a round
// gains almost nothing; then the amplitudes once more.
int optimise(const FitProblem& p, std::vector<FitLight>& lights, int budget, const Progress& progress) {
    int done = 0;
    for (int round = 0; round < kMaxRounds && done < budget; ++round) {
        const bool revived = round < kRevivalRounds && revive_dead_lights(p, lights) > 0;
        // The amplitudes are linear: solved exactly between rounds. (Levenberg-Marquardt alone can stall
        // with a narrow bright light, the sun, at half its amplitude: its steps in centre and width are
        // linearised well only far below lambda, and the trust region shrinks for all parameters at once.)
        if (round > 0) fit_amplitudes(p.texels, lights, nullptr);
        const RoundOutcome outcome =
            solve_round(p, lights, std::min(kRoundIterations, budget - done), done, budget, progress);
        done += outcome.iterations;
        if (!revived && (outcome.iterations == 0 || outcome.relative_decrease < kRoundProgress)) break;
    }
    if (done > 0) fit_amplitudes(p.texels, lights, nullptr);
    report(progress, "optimise", 1.0);
    return done;
}

std::vector<SrbfLight> to_lights(const std::vector<FitLight>& fitted) {
    std::vector<SrbfLight> out;
    for (const FitLight& l : fitted) {
        SrbfLight s;
        s.xi = glm::vec3(glm::normalize(l.centre));
        s.lambda = float(l.lambda);
        s.L = glm::vec3(l.L);
        out.push_back(s);
    }
    return out;
}

// ---- error measures ------------------------------------------------------------------------------------

struct DoubleLight {
    Vec3 xi;
    double lambda, kappa;
    Vec3 L;
};

std::vector<DoubleLight> double_lights(const std::vector<SrbfLight>& lights) {
    std::vector<DoubleLight> out;
    for (const SrbfLight& l : lights)
        out.push_back({glm::normalize(Vec3(l.xi)), l.lambda, kappa_of(l.lambda), Vec3(l.L)});
    return out;
}

Vec3 texel_radiance(const std::vector<DoubleLight>& lights, const MapTexel& t) {
    Vec3 sum(0.0);
    for (const DoubleLight& l : lights) sum += l.L * texel_srbf(t, l.xi, l.lambda);
    return sum;
}

double relative(double error_sq, double reference_sq) {
    if (reference_sq > 0.0) return std::sqrt(error_sq / reference_sq);
    return error_sq > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

double squared_norm(const Vec3& v) { return glm::dot(v, v); }

// Solid-angle weighted relative L2 over every texel of the map, the fit taken as its texel means (a texel
// holds the mean radiance over its area; a light narrower than a texel has a peak far above that mean).
double radiance_error(const EnvironmentMap& map, const std::vector<DoubleLight>& lights, const Progress& progress) {
    const Image& img = map.radiance;
    double err = 0.0, ref = 0.0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const MapTexel t = map_texel(map, x, y);
            err += t.solid_angle * squared_norm(texel_radiance(lights, t) - t.radiance);
            ref += t.solid_angle * squared_norm(t.radiance);
        }
        if (y % 16 == 0) report(progress, "measure", 0.5 * y / img.height);
    }
    return relative(err, ref);
}

// n directions spread evenly over the sphere (a Fibonacci spiral).
std::vector<Vec3> fibonacci_directions(int n) {
    const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
    std::vector<Vec3> d;
    for (int i = 0; i < n; ++i) {
        const double y = 1.0 - (2.0 * i + 1.0) / n;
        const double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        d.push_back({r * std::cos(golden_angle * i), y, r * std::sin(golden_angle * i)});
    }
    return d;
}

// The diffuse (max(0, n.w) / pi) and glossy (G(w; n, kGlossyMeasureLambda) / its integral) convolutions of
// the map and of the fit, by the same quadrature over a downsampled map's texels.
void convolution_errors(const EnvironmentMap& map, const std::vector<DoubleLight>& lights, SrbfFitErrors& errors,
                        const Progress& progress) {
    const EnvironmentMap small = map.radiance.width > kConvolutionWidth ? downsample(map, kConvolutionWidth) : map;
    const std::vector<MapTexel> texels = map_texels(small);
    std::vector<Vec3> fit(texels.size());
    for (size_t i = 0; i < texels.size(); ++i) fit[i] = texel_radiance(lights, texels[i]);
    const double kappa_g = kappa_of(kGlossyMeasureLambda);
    const double glossy_norm = 1.0 / (2.0 * kPi * (1.0 - std::exp(-2.0 * kappa_g)) / kappa_g); // seed §1: integral of G
    const std::vector<Vec3> normals = fibonacci_directions(kMeasureNormals);
    double diffuse_err = 0.0, diffuse_ref = 0.0, glossy_err = 0.0, glossy_ref = 0.0;
    for (size_t n = 0; n < normals.size(); ++n) {
        Vec3 dm(0.0), df(0.0), gm(0.0), gf(0.0);
        for (size_t i = 0; i < texels.size(); ++i) {
            const double c = glm::dot(normals[n], texels[i].centre);
            const double diffuse = texels[i].solid_angle * std::max(c, 0.0) / kPi;
            const double glossy = texels[i].solid_angle * glossy_norm * std::exp(kappa_g * (c - 1.0));
            dm += diffuse * texels[i].radiance, df += diffuse * fit[i];
            gm += glossy * texels[i].radiance, gf += glossy * fit[i];
        }
        diffuse_err += squared_norm(df - dm), diffuse_ref += squared_norm(dm);
        glossy_err += squared_norm(gf - gm), glossy_ref += squared_norm(gm);
        if (n % 16 == 0) report(progress, "measure", 0.5 + 0.5 * double(n) / double(normals.size()));
    }
    errors.diffuse_rel_error = relative(diffuse_err, diffuse_ref);
    errors.glossy_rel_error = relative(glossy_err, glossy_ref);
}

// Solid-angle weighted relative L2 of the fit's texel means against the fitting map.
double fit_resolution_error(const FitProblem& p, const std::vector<FitLight>& lights) {
    const std::vector<Vec3> residual = fit_residuals(p, lights);
    double err = 0.0, ref = 0.0;
    for (size_t i = 0; i < p.texels.size(); ++i) {
        err += p.texels[i].solid_angle * squared_norm(residual[i]);
        ref += p.texels[i].solid_angle * squared_norm(p.texels[i].radiance);
    }
    return relative(err, ref);
}

SrbfFitErrors measure(const EnvironmentMap& map, const std::vector<SrbfLight>& lights, const Progress& progress) {
    const std::vector<DoubleLight> d = double_lights(lights);
    SrbfFitErrors errors;
    errors.radiance_rel_l2 = radiance_error(map, d, progress);
    convolution_errors(map, d, errors, progress);
    report(progress, "measure", 1.0);
    return errors;
}

void check_options(const EnvironmentMap& map, const SrbfFitOptions& o) {
    if (o.lights < 1 || o.lights > kMaxLights)
        throw InputError("the number of SRBF lights must be 1 .. " + std::to_string(kMaxLights) + ", got " +
                         std::to_string(o.lights));
    if (o.fit_width < 8 || o.fit_width % 2 != 0)
        throw InputError("the fitting width must be an even number >= 8, got " + std::to_string(o.fit_width));
    if (o.max_iterations < 0) throw InputError("max_iterations must be >= 0, got " + std::to_string(o.max_iterations));
    const Image& img = map.radiance;
    const std::string name = map.source.empty() ? std::string("environment map") : map.source;
    if (img.width < 2 || img.height < 1 || img.width != 2 * img.height || img.channels < 3 ||
        img.pixels.size() != size_t(img.width) * img.height * img.channels)
        throw InputError(name + ": an environment map must be a 2:1 RGB image, got " + std::to_string(img.width) + "x" +
                         std::to_string(img.height) + " with " + std::to_string(img.channels) + " channels");
    if (!std::all_of(img.pixels.begin(), img.pixels.end(), [](float v) { return std::isfinite(v); }))
        throw InputError(
            name + ": has NaN or infinite texels (loading the map with --repair on fit-env, or lights.repair in a "
                   "scene, sets them to 0)");
}

} // namespace

SrbfFitResult fit_srbf_lights(const EnvironmentMap& map, const SrbfFitOptions& options) {
    check_options(map, options);
    const auto start = std::chrono::steady_clock::now();
    report(options.progress, "downsample", 0.0);
    const EnvironmentMap fit_map = map.radiance.width > options.fit_width ? downsample(map, options.fit_width) : map;
    const FitProblem problem = fit_problem(fit_map);
    report(options.progress, "downsample", 1.0);

    std::vector<FitLight> lights = initial_lights(problem, options.lights, options.seed, options.progress);
    SrbfFitResult result;
    result.iterations = optimise(problem, lights, options.max_iterations, options.progress);
    result.lights = to_lights(lights);
    result.fit_radiance_rel_l2 = fit_resolution_error(problem, lights);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    SrbfFitErrors errors = measure(map, result.lights, options.progress);
    result.radiance_rel_l2 = errors.radiance_rel_l2;
    result.diffuse_rel_error = errors.diffuse_rel_error;
    result.glossy_rel_error = errors.glossy_rel_error;
    return result;
}

SrbfFitErrors measure_srbf_fit(const EnvironmentMap& map, const std::vector<SrbfLight>& lights) {
    return measure(map, lights, nullptr);
}

std::string fit_error_summary(const SrbfFitResult& r, bool fitting_resolution) {
    char s[320];
    std::snprintf(s, sizeof s,
                  "diffuse error %.1f%%, glossy %.1f%% (the lighting hair sees); radiance %.1f%% (the relative L2 of "
                  "the map's radiance, dominated by small bright sources such as a sun",
                  100.0 * r.diffuse_rel_error, 100.0 * r.glossy_rel_error, 100.0 * r.radiance_rel_l2);
    std::string out = s;
    if (fitting_resolution) {
        std::snprintf(s, sizeof s, "; %.1f%% at the fitting resolution", 100.0 * r.fit_radiance_rel_l2);
        out += s;
    }
    return out + ")";
}

} // namespace hairshade
