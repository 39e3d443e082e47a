// hairshade_transmittance_bench: time and memory of the density volume and the effective transmittance for the
// default scene's hair, and (--study) the error studies behind the resolution rule, the step budget and the cone width.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/geometric.hpp>

#include "hair/density_volume.h"
#include "hair/procedural.h"
#include "hair/transmittance.h"
#include "input_error.h"
#include "srbf/srbf_lights.h"
#include "scene/scene.h"

using namespace hairshade;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU seconds of the process (all threads): the work, whatever else the machine runs.
double cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// The hair of data/scenes/default.json (its hair.procedural block).
ProceduralHair default_scene_hair() {
    nlohmann::json scene = read_scene_file(default_scene_path());
    const nlohmann::json& p = scene.at("hair").at("procedural");
    ProceduralHair h;
    h.style = p.value("style", h.style);
    h.strands = p.value("strands", h.strands);
    h.segments = p.value("segments", h.segments);
    h.radius = p.value("radius", h.radius);
    h.seed = p.value("seed", h.seed);
    if (p.contains("wave")) h.wave = p.at("wave").get<float>();
    return h;
}

// Points on the hair (a fixed subset of its vertices), where shadows are looked up.
std::vector<glm::vec3> probe_points(const StrandSet& hair, int count) {
    std::mt19937 rng(7);
    std::uniform_int_distribution<size_t> pick(0, hair.points.size() - 1);
    std::vector<glm::vec3> out;
    for (int i = 0; i < count; ++i) out.push_back(hair.points[pick(rng)]);
    return out;
}

// A unit direction drawn from the SRBF lobe G(w; xi, lambda) (inverse CDF of exp(k (cos t - 1)) on [-1, 1]).
glm::vec3 sample_lobe(glm::vec3 xi, float lambda, float r1, float r2) {
    double k = 2.0 / (double(lambda) * lambda);
    double u = 1.0 + std::log(1.0 - double(r1) * (1.0 - std::exp(-2.0 * k))) / k;
    u = std::clamp(u, -1.0, 1.0);
    double s = std::sqrt(std::max(0.0, 1.0 - u * u)), a = 6.283185307179586 * double(r2);
    glm::vec3 t = std::abs(xi.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    glm::vec3 b1 = glm::normalize(glm::cross(xi, t)), b2 = glm::cross(xi, b1);
    return glm::normalize(float(u) * xi + float(s * std::cos(a)) * b1 + float(s * std::sin(a)) * b2);
}

// Resolution rule: transmittance error at hair points against a 256-voxel volume, thin rays and cones.
void study_resolution(const StrandSet& hair, const std::vector<SrbfLight>& lights, float sigma) {
    std::vector<glm::vec3> pts = probe_points(hair, 400);
    auto measure = [&](const DensityVolume& v, float cone_scale, int steps) {
        std::vector<float> t;
        for (glm::vec3 p : pts)
            for (const SrbfLight& l : lights)
                t.push_back(transmittance_along(v, p, l.xi, cone_scale * srbf_cone_half_angle(l.lambda), sigma, steps));
        return t;
    };
    DensityOptions ro;
    ro.resolution = 256;
    DensityVolume ref = build_density_volume(hair, ro);
    std::vector<float> ref_thin = measure(ref, 0.0f, 1024), ref_cone = measure(ref, 1.0f, 1024);
    double mean_fibre = 0.0;
    for (float r : hair.radius) mean_fibre += 2.0 * r;
    mean_fibre /= double(hair.radius.size());
    std::printf("\nresolution study: %zu points x %zu lights, sigma %.2f, 1024 steps; error against resolution 256 "
                "(voxel %.4f); auto rule gives %d\n",
                pts.size(), lights.size(), sigma, ref.voxel, auto_density_resolution(hair));
    std::printf("| resolution | voxel | voxel / fibre width | thin mean abs | thin rms | cone mean abs | cone rms |\n"
                "|---:|---:|---:|---:|---:|---:|---:|\n");
    for (int n : {16, 24, 32, 48, 64, 96, 128, 192}) {
        DensityOptions o;
        o.resolution = n;
        DensityVolume v = build_density_volume(hair, o);
        std::vector<float> thin = measure(v, 0.0f, 1024), cone = measure(v, 1.0f, 1024);
        double ta = 0, t2 = 0, ca = 0, c2 = 0;
        for (size_t i = 0; i < thin.size(); ++i) {
            double a = thin[i] - ref_thin[i], b = cone[i] - ref_cone[i];
            ta += std::abs(a), t2 += a * a, ca += std::abs(b), c2 += b * b;
        }
        double m = double(thin.size());
        std::printf("| %d | %.4f | %.2f | %.4f | %.4f | %.4f | %.4f |\n",
                    v.dims.x > 0 ? std::max({v.dims.x, v.dims.y, v.dims.z}) : 0, v.voxel, v.voxel / mean_fibre, ta / m,
                    std::sqrt(t2 / m), ca / m, std::sqrt(c2 / m));
    }
}

// Step budget: the thin ray and the cone at 64 steps against 1024 steps, on the given volume.
void study_steps(const DensityVolume& v, const StrandSet& hair, const std::vector<SrbfLight>& lights, float sigma) {
    std::vector<glm::vec3> pts = probe_points(hair, 400);
    std::printf("\nstep budget study (resolution %d): mean abs / max abs error of T against 1024 steps\n",
                std::max({v.dims.x, v.dims.y, v.dims.z}));
    std::printf("| steps | thin mean | thin max | cone mean | cone max |\n|---:|---:|---:|---:|---:|\n");
    for (int steps : {32, 64, 128, 256}) {
        double tm = 0, tx = 0, cm = 0, cx = 0;
        size_t m = 0;
        for (glm::vec3 p : pts)
            for (const SrbfLight& l : lights) {
                float a = srbf_cone_half_angle(l.lambda);
                double dt = std::abs(transmittance_along(v, p, l.xi, 0.0f, sigma, steps) -
                                     transmittance_along(v, p, l.xi, 0.0f, sigma, 1024));
                double dc = std::abs(transmittance_along(v, p, l.xi, a, sigma, steps) -
                                     transmittance_along(v, p, l.xi, a, sigma, 1024));
                tm += dt, tx = std::max(tx, dt), cm += dc, cx = std::max(cx, dc), ++m;
            }
        std::printf("| %d | %.4f | %.4f | %.4f | %.4f |\n", steps, tm / double(m), tx, cm / double(m), cx);
    }
}

// Cone width: the cone march's depth against the lobe average of thin-ray depths (Ren et al. 2010's
// filtered depth), and exp(-sigma tau~) against the lobe average of exp(-sigma tau), at three widths.
void study_cone(const DensityVolume& v, const StrandSet& hair, float sigma) {
    std::vector<glm::vec3> pts = probe_points(hair, 150);
    const int n_dirs = 256;
    std::printf("\ncone width study: %zu points x 6 directions, lobe averages of %d thin rays (1024 steps); "
                "mean |difference|\n",
                pts.size(), n_dirs);
    std::printf("| lambda | half-angle (deg) | cone tau - lobe tau, x0.5 | x1 | x1.41 | lobe mean tau | "
                "exp(-s tau~) - mean exp(-s tau), x1 | mean exp(-s tau) - exp(-s mean tau) |\n"
                "|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    std::vector<glm::vec3> dirs = {glm::vec3(0, 1, 0),  glm::normalize(glm::vec3(0.55f, 0.55f, 0.65f)),
                                   glm::vec3(1, 0, 0),  glm::normalize(glm::vec3(-0.15f, 0.45f, -0.85f)),
                                   glm::vec3(0, 0, -1), glm::normalize(glm::vec3(-1, -0.3f, 0.2f))};
    for (float lambda : {0.1f, 0.25f, 0.45f, 0.8f, 1.4f}) {
        double d05 = 0, d1 = 0, d14 = 0, mean_tau = 0, dt = 0, jensen = 0;
        size_t m = 0;
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        for (glm::vec3 p : pts)
            for (glm::vec3 xi : dirs) {
                double tau = 0, tr = 0;
                for (int k = 0; k < n_dirs; ++k) {
                    // stratified in cos(theta) and azimuth
                    float r1 = (float(k / 16) + u(rng)) / 16.0f, r2 = (float(k % 16) + u(rng)) / 16.0f;
                    double t = optical_depth_along(v, p, sample_lobe(xi, lambda, r1, r2), 0.0f, 1024);
                    tau += t / n_dirs, tr += std::exp(-sigma * t) / n_dirs;
                }
                float a = srbf_cone_half_angle(lambda);
                double c1 = optical_depth_along(v, p, xi, a, 1024);
                d05 += std::abs(optical_depth_along(v, p, xi, 0.5f * a, 1024) - tau);
                d1 += std::abs(c1 - tau);
                d14 += std::abs(optical_depth_along(v, p, xi, 1.41421356f * a, 1024) - tau);
                mean_tau += tau;
                dt += std::abs(std::exp(-sigma * c1) - tr);
                jensen += tr - std::exp(-sigma * tau);
                ++m;
            }
        double M = double(m);
        std::printf("| %.2f | %.1f | %.3f | %.3f | %.3f | %.3f | %.4f | %.4f |\n", lambda,
                    srbf_cone_half_angle(lambda) * 57.29578f, d05 / M, d1 / M, d14 / M, mean_tau / M, dt / M,
                    jensen / M);
    }
}

// Grid interpolation: trilinear lookups of the grid at hair points against the march at the point.
void study_grid(const DensityVolume& v, const StrandSet& hair, const std::vector<SrbfLight>& lights, float sigma) {
    std::vector<glm::vec3> pts = probe_points(hair, 400);
    std::printf("\ngrid study: trilinear lookup of the grid at %zu hair points against the cone march from the point\n",
                pts.size());
    std::printf("| max grid | dims | mean abs | rms | seconds |\n|---:|---|---:|---:|---:|\n");
    for (int mg : {16, 32, 64}) {
        TransmittanceOptions o;
        o.extinction = sigma;
        o.max_grid = mg;
        auto t0 = std::chrono::steady_clock::now();
        TransmittanceGrid g = effective_transmittance(v, lights, o);
        double secs = seconds_since(t0);
        double e = 0, e2 = 0;
        size_t m = 0;
        for (glm::vec3 p : pts) {
            glm::vec3 c = (p - g.origin) / g.voxel - glm::vec3(0.5f); // GL_LINEAR at voxel centres, clamp to edge
            glm::ivec3 i0 = glm::ivec3(glm::floor(c));
            glm::vec3 w = c - glm::floor(c);
            for (int j = 0; j < g.lights; ++j) {
                float s = 0.0f;
                for (int k = 0; k < 8; ++k) {
                    glm::ivec3 q = glm::clamp(i0 + glm::ivec3(k & 1, (k >> 1) & 1, k >> 2), glm::ivec3(0), g.dims - 1);
                    float wk =
                        ((k & 1) ? w.x : 1 - w.x) * (((k >> 1) & 1) ? w.y : 1 - w.y) * ((k >> 2) ? w.z : 1 - w.z);
                    s += wk * g.at(q.x, q.y, q.z, j);
                }
                double d = s - transmittance_along(v, p, lights[size_t(j)].xi,
                                                   srbf_cone_half_angle(lights[size_t(j)].lambda), sigma);
                e += std::abs(d), e2 += d * d, ++m;
            }
        }
        std::printf("| %d | %dx%dx%d | %.4f | %.4f | %.3f |\n", mg, g.dims.x, g.dims.y, g.dims.z, e / double(m),
                    std::sqrt(e2 / double(m)), secs);
    }
}

// Fibres a ray really crosses: segments (capsules of the point radii) binned in a uniform grid, walked
// by a 3D DDA; the segments whose closest approach to the ray is within their radius, those of one
// strand at consecutive indices counted once (a crossing at a joint). The ground truth of the study
// below: the density model's tau estimates the mean of this count.
class CrossingCounter {
public:
    explicit CrossingCounter(const StrandSet& hair) : hair_(hair) {
        Bounds b = bounds_of(hair);
        lo_ = b.min - glm::vec3(1e-3f);
        cell_ = 0.5f;
        for (int a = 0; a < 3; ++a) n_[a] = std::max(1, int(std::ceil((b.max[a] - lo_[a] + 1e-3f) / cell_)));
        strand_of_.assign(hair.points.size(), 0);
        for (size_t k = 0; k < hair.strand_count(); ++k)
            for (uint32_t i = hair.strand_start[k]; i < hair.strand_start[k + 1]; ++i) strand_of_[i] = uint32_t(k);
        std::vector<std::vector<uint32_t>> cells(size_t(n_.x) * n_.y * n_.z);
        for (size_t k = 0; k < hair.strand_count(); ++k)
            for (uint32_t i = hair.strand_start[k]; i + 1 < hair.strand_start[k + 1]; ++i) {
                float r = std::max(hair.radius[i], hair.radius[i + 1]);
                glm::ivec3 a = cell_of(glm::min(hair.points[i], hair.points[i + 1]) - glm::vec3(r));
                glm::ivec3 e = cell_of(glm::max(hair.points[i], hair.points[i + 1]) + glm::vec3(r));
                for (int z = a.z; z <= e.z; ++z)
                    for (int y = a.y; y <= e.y; ++y)
                        for (int x = a.x; x <= e.x; ++x) cells[index(x, y, z)].push_back(i);
            }
        start_.push_back(0);
        for (auto& c : cells) {
            items_.insert(items_.end(), c.begin(), c.end());
            start_.push_back(uint32_t(items_.size()));
        }
    }

    // Crossings along the ray from o (unit direction d), not counting the segments next to vertex `skip`;
    // `across` gets the sum of 1 / sin(angle between ray and fibre), at most 10 each: what a density of
    // fibres counted as if across the ray estimates.
    int count(glm::vec3 o, glm::vec3 d, uint32_t skip, double* across = nullptr) const {
        std::vector<uint32_t> hits;
        glm::vec3 p = (o - lo_) / cell_;
        glm::ivec3 c = glm::clamp(glm::ivec3(glm::floor(p)), glm::ivec3(0), n_ - 1);
        glm::ivec3 step;
        glm::vec3 t_next, t_delta;
        for (int a = 0; a < 3; ++a) {
            step[a] = d[a] > 0 ? 1 : -1;
            t_delta[a] = std::abs(d[a]) > 1e-12f ? cell_ / std::abs(d[a]) : 1e30f;
            float edge = float(c[a] + (d[a] > 0 ? 1 : 0));
            t_next[a] = std::abs(d[a]) > 1e-12f ? (edge - p[a]) * cell_ / d[a] : 1e30f;
        }
        while (c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < n_.x && c.y < n_.y && c.z < n_.z) {
            size_t ci = index(c.x, c.y, c.z);
            for (uint32_t k = start_[ci]; k < start_[ci + 1]; ++k) {
                uint32_t i = items_[k];
                if (strand_of_[i] == strand_of_[skip] && (i + 1 == skip || i == skip)) continue;
                if (crosses(o, d, i)) hits.push_back(i);
            }
            int a = t_next.x < t_next.y ? (t_next.x < t_next.z ? 0 : 2) : (t_next.y < t_next.z ? 1 : 2);
            c[a] += step[a];
            t_next[a] += t_delta[a];
        }
        std::sort(hits.begin(), hits.end());
        hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
        int n = 0;
        if (across) *across = 0.0;
        for (size_t k = 0; k < hits.size(); ++k) {
            if (k > 0 && hits[k] == hits[k - 1] + 1 && strand_of_[hits[k]] == strand_of_[hits[k - 1]]) continue;
            ++n;
            if (across) {
                glm::vec3 u = glm::normalize(hair_.points[hits[k] + 1] - hair_.points[hits[k]]);
                float c = glm::dot(u, d);
                *across += 1.0 / std::max(0.1, std::sqrt(std::max(0.0, 1.0 - double(c) * c)));
            }
        }
        return n;
    }

private:
    glm::ivec3 cell_of(glm::vec3 x) const {
        return glm::clamp(glm::ivec3(glm::floor((x - lo_) / cell_)), glm::ivec3(0), n_ - 1);
    }
    size_t index(int x, int y, int z) const {
        return size_t(x) + size_t(n_.x) * (size_t(y) + size_t(n_.y) * size_t(z));
    }

    // closest approach of the ray (t >= 0) and segment i, against the radius there
    bool crosses(glm::vec3 o, glm::vec3 d, uint32_t i) const {
        glm::vec3 a = hair_.points[i], u = hair_.points[i + 1] - a, w = o - a;
        float uu = glm::dot(u, u), ud = glm::dot(u, d), uw = glm::dot(u, w), dw = glm::dot(d, w);
        float den = uu - ud * ud; // |u|^2 (1 - cos^2)
        float s = den > 1e-12f * uu ? (uw - ud * dw) / den : 0.0f, t;
        s = std::clamp(s, 0.0f, 1.0f);
        t = std::max(0.0f, s * ud - dw);
        s = uu > 0.0f ? std::clamp((t * ud + uw) / uu, 0.0f, 1.0f) : 0.0f;
        glm::vec3 gap = o + t * d - (a + s * u);
        float r = hair_.radius[i] + s * (hair_.radius[i + 1] - hair_.radius[i]);
        return glm::dot(gap, gap) < r * r;
    }

    const StrandSet& hair_;
    glm::vec3 lo_;
    float cell_;
    glm::ivec3 n_;
    std::vector<uint32_t> strand_of_, start_, items_;
};

// Against the true geometry: the lobe's mean crossing count E[k] (256 rays drawn from the lobe) and the
// lobe's true transmittance E[exp(-sigma k)], against the cone march's tau~ and exp(-sigma tau~) at each
// density resolution.
void study_truth(const StrandSet& hair, float sigma) {
    CrossingCounter counter(hair);
    std::mt19937 rng(7);
    std::uniform_int_distribution<size_t> pick(0, hair.points.size() - 1);
    std::vector<uint32_t> verts;
    for (int i = 0; i < 120; ++i) verts.push_back(uint32_t(pick(rng)));
    std::vector<glm::vec3> dirs = {glm::vec3(0, 1, 0), glm::normalize(glm::vec3(0.55f, 0.55f, 0.65f)),
                                   glm::normalize(glm::vec3(-0.75f, 0.15f, 0.55f)),
                                   glm::normalize(glm::vec3(-0.15f, 0.45f, -0.85f))};
    const int n_rays = 256;
    for (float lambda : {0.25f, 0.45f}) {
        std::vector<double> mean_k, mean_t, mean_across;
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        for (uint32_t vi : verts)
            for (glm::vec3 xi : dirs) {
                double k = 0, t = 0, across = 0;
                for (int r = 0; r < n_rays; ++r) {
                    float r1 = (float(r / 16) + u(rng)) / 16.0f, r2 = (float(r % 16) + u(rng)) / 16.0f;
                    double a = 0;
                    int c = counter.count(hair.points[vi], sample_lobe(xi, lambda, r1, r2), vi, &a);
                    k += double(c) / n_rays, t += std::exp(-double(sigma) * c) / n_rays, across += a / n_rays;
                }
                mean_k.push_back(k), mean_t.push_back(t), mean_across.push_back(across);
            }
        double avg_k = 0, avg_across = 0;
        for (size_t i = 0; i < mean_k.size(); ++i)
            avg_k += mean_k[i] / double(mean_k.size()), avg_across += mean_across[i] / double(mean_k.size());
        std::printf("\nagainst the true geometry: lambda %.2f, %zu hair points x %zu directions, %d rays a lobe; mean "
                    "E[k] %.2f, "
                    "mean E[sum 1/sin] %.2f\n",
                    lambda, verts.size(), dirs.size(), n_rays, avg_k, avg_across);
        std::printf("| resolution | voxel | tau~ - E[k] (mean) | mean abs | tau~ - E[sum 1/sin] (mean) | mean abs | "
                    "exp(-s tau~) - exp(-s E[k]) mean abs | exp(-s tau~) - E[exp(-s k)] mean abs | 3 cones' mean of "
                    "exp - E[exp(-s k)] mean abs | bias, 1 cone | bias, 3 cones |\n"
                    "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (int n : {32, 48, 64, 96, 128, 192, 256}) {
            DensityOptions o;
            o.resolution = n;
            DensityVolume v = build_density_volume(hair, o);
            double bias = 0, abs_err = 0, bias_a = 0, abs_a = 0, t_model = 0, t_truth = 0, t_lobe = 0, b1 = 0, b3 = 0;
            size_t m = 0;
            for (uint32_t vi : verts)
                for (glm::vec3 xi : dirs) {
                    double tau = optical_depth_along(v, hair.points[vi], xi, srbf_cone_half_angle(lambda));
                    double k = mean_k[m], t = mean_t[m];
                    bias += tau - k, abs_err += std::abs(tau - k);
                    bias_a += tau - mean_across[m], abs_a += std::abs(tau - mean_across[m]);
                    t_model += std::abs(std::exp(-sigma * tau) - std::exp(-sigma * k));
                    t_truth += std::abs(std::exp(-sigma * tau) - t);
                    double lobe = lobe_transmittance(v, hair.points[vi], xi, lambda, sigma, kLobeSamples, 1024);
                    t_lobe += std::abs(lobe - t), b1 += std::exp(-sigma * tau) - t, b3 += lobe - t;
                    ++m;
                }
            double M = double(m);
            std::printf("| %d | %.3f | %+.3f | %.3f | %+.3f | %.3f | %.4f | %.4f | %.4f | %+.4f | %+.4f |\n", n,
                        v.voxel, bias / M, abs_err / M, bias_a / M, abs_a / M, t_model / M, t_truth / M, t_lobe / M,
                        b1 / M, b3 / M);
        }
    }
}

} // namespace

int main(int argc, char** argv) {
    std::vector<int> resolutions = {32, 64, 96, 128};
    int lights_n = 40, threads = 2, repeats = 3, lobe_samples = kLobeSamples;
    float sigma = kDefaultShadowExtinction;
    bool study = false, truth = false;
    int strands = 0;
    float radius = 0.0f;
    CLI::App app{"Density volume and effective transmittance: time and memory for the default scene's hair"};
    app.add_option("--resolutions", resolutions, "density resolutions (0 = the automatic rule)");
    app.add_option("--lights", lights_n, "studio_lights(N)");
    app.add_option("--threads", threads, "threads of the transmittance (0 = every core)");
    app.add_option("--repeats", repeats, "runs per row (the fastest is printed)");
    app.add_option("--extinction", sigma, "shadow.extinction");
    app.add_option("--lobe-samples", lobe_samples, "cones a wide light's lobe averages (1 .. 6)");
    app.add_flag("--study", study, "also print the resolution, step, cone and grid studies");
    app.add_flag("--truth", truth, "compare the cone march with the fibres really crossed (ray casting)");
    app.add_option("--strands", strands, "override the default scene's strand count");
    app.add_option("--radius", radius, "override the default scene's fibre radius");
    CLI11_PARSE(app, argc, argv);
    try {
        ProceduralHair spec = default_scene_hair();
        if (strands > 0) spec.strands = strands;
        if (radius > 0.0f) spec.radius = radius;
        StrandSet hair = generate_hair(spec);
        std::vector<SrbfLight> lights = studio_lights(lights_n);
        Bounds b = bounds_of(hair);
        std::printf("hair: %zu strands, %zu segments, radius %.3f, bounds %.1f x %.1f x %.1f; %zu lights; %d threads; "
                    "auto resolution %d\n",
                    hair.strand_count(), hair.segment_count(), double(spec.radius), b.max.x - b.min.x,
                    b.max.y - b.min.y, b.max.z - b.min.z, lights.size(), threads, auto_density_resolution(hair));
        std::printf("| resolution | density dims | levels | density MiB | density s | grid dims | marched voxels | "
                    "grid MiB | transmittance s | transmittance cpu s | total s "
                    "|\n|---:|---|---:|---:|---:|---|---:|---:|---:|---:|---:|\n");
        for (int n : resolutions) {
            DensityOptions o;
            o.resolution = n;
            double best_d = 1e30, best_t = 1e30, best_cpu = 1e30;
            DensityVolume v;
            TransmittanceGrid g;
            for (int r = 0; r < repeats; ++r) {
                auto t0 = std::chrono::steady_clock::now();
                v = build_density_volume(hair, o);
                best_d = std::min(best_d, seconds_since(t0));
                TransmittanceOptions to;
                to.extinction = sigma;
                to.threads = threads;
                to.lobe_samples = lobe_samples;
                t0 = std::chrono::steady_clock::now();
                double c0 = cpu_seconds();
                g = effective_transmittance(v, lights, to);
                best_t = std::min(best_t, seconds_since(t0));
                best_cpu = std::min(best_cpu, cpu_seconds() - c0);
            }
            std::printf("| %d | %dx%dx%d | %d | %.2f | %.3f | %dx%dx%d | %zu | %.2f | %.3f | %.3f | %.3f |\n", n,
                        v.dims.x, v.dims.y, v.dims.z, v.level_count(), double(density_bytes(v)) / 1048576.0, best_d,
                        g.dims.x, g.dims.y, g.dims.z, g.marched_voxels, double(transmittance_bytes(g)) / 1048576.0,
                        best_t, best_cpu, best_d + best_t);
            std::fflush(stdout);
        }
        if (truth) study_truth(hair, sigma);
        if (study) {
            study_resolution(hair, lights, sigma);
            DensityVolume v = build_density_volume(hair);
            study_steps(v, hair, lights, sigma);
            study_cone(v, hair, sigma);
            study_grid(v, hair, lights, sigma);
        }
    } catch (const InputError& e) {
        std::fprintf(stderr, "hairshade_transmittance_bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
