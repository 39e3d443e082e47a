// The path tracer's loop: camera samples on the raster's grid, next-event estimation of the environment and
// BSDF sampling weighted by the power heuristic, Russian roulette, rows spread over threads.
#include "pathtrace/path_tracer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "hair/point_modifiers.h"
#include "input_error.h"
#include "pathtrace/fibre_sampling.h"
#include "pathtrace/random.h"
#include "pathtrace/ray_scene.h"

namespace hairshade {

const char* pixel_filter_name(PixelFilter f) { return f == PixelFilter::Box ? "box" : "msaa4"; }

PixelFilter parse_pixel_filter(const std::string& name) {
    if (name == "box") return PixelFilter::Box;
    if (name == "msaa4") return PixelFilter::Msaa4;
    throw InputError("unknown pixel filter '" + name + "' (known: box, msaa4)");
}

void validate(const PathTraceSettings& s) {
    auto range = [](const char* what, long long v, long long lo, long long hi) {
        if (v < lo || v > hi)
            throw InputError(std::string(what) + " must be " + std::to_string(lo) + " .. " + std::to_string(hi) +
                             " (got " + std::to_string(v) + ")");
    };
    range("--spp", s.spp, 1, 1000000);
    range("--max-depth", s.max_depth, 1, 1000);
    range("--threads", s.threads, 0, 1024);
    range("the image width", s.width, 1, 16384);
    range("the image height", s.height, 1, 16384);
}

double relative_l1_over(const Image& a, const Image& b, const Image& reference, const std::vector<float>& mask) {
    double diff = 0.0, ref = 0.0;
    for (int y = 0; y < reference.height; ++y)
        for (int x = 0; x < reference.width; ++x) {
            if (!(mask[size_t(y) * size_t(reference.width) + size_t(x)] > 0.0f)) continue;
            for (int c = 0; c < reference.channels; ++c) {
                diff += std::abs(double(a.at(x, y, c)) - double(b.at(x, y, c)));
                ref += std::abs(double(reference.at(x, y, c)));
            }
        }
    return ref > 0.0 ? diff / ref : 0.0;
}

double relative_l1_over_blocks(const Image& a, const Image& b, const Image& reference, const std::vector<float>& mask,
                               int block) {
    if (block < 1)
        throw InputError("the error estimate's block size must be 1 or more (got " + std::to_string(block) + ")");
    double diff = 0.0, ref = 0.0;
    const int W = reference.width, H = reference.height, C = reference.channels;
    for (int by = 0; by < H; by += block)
        for (int bx = 0; bx < W; bx += block)
            for (int c = 0; c < C; ++c) {
                double sa = 0.0, sb = 0.0, sr = 0.0;
                for (int y = by; y < std::min(by + block, H); ++y)
                    for (int x = bx; x < std::min(bx + block, W); ++x) {
                        if (!(mask[size_t(y) * size_t(W) + size_t(x)] > 0.0f)) continue;
                        sa += a.at(x, y, c), sb += b.at(x, y, c), sr += reference.at(x, y, c);
                    }
                diff += std::abs(sa - sb);
                ref += std::abs(sr);
            }
    return ref > 0.0 ? diff / ref : 0.0;
}

namespace {

// The modifiers at a fibre hit: its strand's times its points' at the hit's place along its segment.
glm::vec4 hit_modifiers(const StrandSet& hair, const RayScene& scene, const RayHit& h) {
    if (hair.point_modifiers.empty()) return hair.modifiers[h.strand];
    uint32_t first = scene.segment_first_point(h.segment);
    glm::vec3 d = hair.points[first + 1] - hair.points[first];
    float dd = glm::dot(d, d);
    float t = dd > 0.0f ? std::clamp(glm::dot(h.position - hair.points[first], d) / dd, 0.0f, 1.0f) : 0.0f;
    return modifiers_along(hair, h.strand, first, t);
}

constexpr float kPiF = 3.14159265358979f;

float power_heuristic(float a, float b) {
    const float a2 = a * a, b2 = b * b;
    return a2 + b2 > 0.0f ? a2 / (a2 + b2) : 0.0f;
}

bool positive(const glm::vec3& v) { return v.x > 0.0f || v.y > 0.0f || v.z > 0.0f; }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The head's Lambertian surface: f cos = albedo / pi max(0, n.wi), sampled by the cosine.
struct Lambert {
    glm::vec3 n, albedo;
    glm::vec3 eval(const glm::vec3& wi) const { return albedo * (std::max(glm::dot(n, wi), 0.0f) / kPiF); }
    float pdf(const glm::vec3& wi) const { return std::max(glm::dot(n, wi), 0.0f) / kPiF; }
    bool sample(Rng& rng, FibreSample& out) const {
        const float r = std::sqrt(rng.uniform()), a = 2.0f * kPiF * rng.uniform();
        const glm::vec3 t = glm::normalize(std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0))
                                                                : glm::cross(n, glm::vec3(0, 1, 0)));
        const glm::vec3 b = glm::cross(n, t);
        const float z = std::sqrt(std::max(0.0f, 1.0f - r * r));
        out.wi = glm::normalize(r * std::cos(a) * t + r * std::sin(a) * b + z * n);
        out.pdf = z / kPiF;
        out.weight = albedo;
        return out.pdf > 0.0f;
    }
};

struct Tracer {
    const StrandSet& hair;
    const HeadMesh& head;
    const FiberParams& params;
    const EnvironmentLight& light;
    const PathTraceSettings& s;
    const RayScene& scene;

    // The radiance along one camera ray; `hit_hair` says whether it met a fibre first. `first_light`: the
    // random numbers of the first scattering's light sample (stratified over the pixel's samples).
    glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& dir0, float t_far, const glm::vec2& first_light,
                       Rng& rng, bool& hit_hair, uint64_t& rays) const {
        glm::vec3 L(0.0f), beta(1.0f), dir = dir0;
        RayOrigin from{origin, -1};
        float last_pdf = 0.0f;
        hit_hair = false;
        for (int depth = 0;; ++depth) { // depth: scatterings so far
            const RayHit h = scene.intersect(from, dir, depth == 0 ? t_far : 1e30f);
            ++rays;
            if (h.kind == RayHit::Kind::None) {
                if (depth == 0) {
                    if (s.background) L += light.background(dir);
                } else {
                    L += beta * light.radiance(dir) * power_heuristic(last_pdf, light.pdf(dir));
                }
                break;
            }
            if (depth == 0) hit_hair = h.kind == RayHit::Kind::Fibre;
            const glm::vec3 wo = -dir;
            const RayOrigin next{h.position, h.kind == RayHit::Kind::Fibre ? int64_t(h.segment) : -1};
            if (h.kind == RayHit::Kind::Fibre) {
                const FibreScattering f(params, hit_modifiers(hair, scene, h), s.lobe_gains, h.tangent,
                                        hair.major_axis[h.strand], wo);
                if (!scatter(f, next, first_light, rng, depth, beta, L, last_pdf, dir, rays)) break;
            } else {
                const Lambert f{h.normal, head.albedo};
                if (!scatter(f, next, first_light, rng, depth, beta, L, last_pdf, dir, rays)) break;
            }
            from = next;
        }
        return finite(L) ? L : glm::vec3(0.0f);
    }

    bool occluded(const RayOrigin& at, const glm::vec3& wi, uint64_t& rays) const {
        ++rays;
        return scene.occluded(at, wi);
    }

    // One scattering event: the light's sample, then the BSDF's; true when the path goes on along `dir`.
    template <class Scatterer>
    bool scatter(const Scatterer& f, const RayOrigin& at, const glm::vec2& first_light, Rng& rng, int depth,
                 glm::vec3& beta, glm::vec3& L, float& last_pdf, glm::vec3& dir, uint64_t& rays) const {
        float u1 = rng.uniform(), u2 = rng.uniform();
        if (depth == 0) u1 = first_light.x, u2 = first_light.y;
        if (light.power() > 0.0) {
            float light_pdf = 0.0f;
            const glm::vec3 wi = light.sample(u1, u2, light_pdf);
            const glm::vec3 fc = light_pdf > 0.0f ? f.eval(wi) : glm::vec3(0.0f);
            if (positive(fc)) {
                const bool visible = !s.occlusion || !occluded(at, wi, rays);
                if (visible) L += beta * fc * light.radiance(wi) * (power_heuristic(light_pdf, f.pdf(wi)) / light_pdf);
            }
        }
        FibreSample bs;
        if (!f.sample(rng, bs) || !finite(bs.weight) || !positive(bs.weight)) return false;
        const float w = light.power() > 0.0 ? power_heuristic(bs.pdf, light.pdf(bs.wi)) : 1.0f;
        const bool last = !s.occlusion || depth + 1 >= s.max_depth;
        if (last) { // the BSDF sample's share of the direct light, and the end of the path
            const bool visible = !s.occlusion || !occluded(at, bs.wi, rays);
            if (visible) L += beta * bs.weight * light.radiance(bs.wi) * w;
            return false;
        }
        beta *= bs.weight;
        last_pdf = bs.pdf;
        dir = bs.wi;
        if (depth + 1 >= s.roulette_depth) {
            const float q = std::min(0.95f, std::max(beta.x, std::max(beta.y, beta.z)));
            if (!(rng.uniform() < q)) return false;
            beta /= q;
        }
        return true;
    }
};

} // namespace

PathTraceResult path_trace(const StrandSet& hair, const HeadMesh& head, const FiberParams& params,
                           const EnvironmentLight& light, const PathTraceCamera& camera, const PathTraceSettings& s,
                           float radius_scale, const ProgressFn& progress) {
    validate(s);
    PathTraceResult r;
    const auto t0 = std::chrono::steady_clock::now();
    if (progress) progress("building the ray-tracing scene", 0.0);
    RayScene scene(hair, head, radius_scale);
    const auto t1 = std::chrono::steady_clock::now();
    r.build_seconds = std::chrono::duration<double>(t1 - t0).count();

    const int W = s.width, H = s.height;
    Image sum_a(W, H, 3), sum_b(W, H, 3);
    r.hair_coverage.assign(size_t(W) * size_t(H), 0.0f);
    const Tracer tracer{hair, head, params, light, s, scene};
    const int threads = s.threads > 0 ? s.threads : std::max(1, int(std::thread::hardware_concurrency()));
    r.threads = threads;
    std::atomic<int> next_row{0}, rows_done{0};
    std::atomic<uint64_t> rays{0};

    const int n_half[2] = {(s.spp + 1) / 2, s.spp / 2}; // the even and the odd samples
    auto work = [&](int index) {
        uint64_t my_rays = 0;
        std::vector<uint32_t> order[2][4]; // [half][axis]: each sample's stratum of each stratified axis
        for (int row; (row = next_row.fetch_add(1)) < H;) {
            for (int x = 0; x < W; ++x) {
                Rng rng = Rng::for_pixel(uint64_t(row) * uint64_t(W) + uint64_t(x), s.seed);
                // Latin hypercube strata of the first light sample's (u1, u2) and of the position in the pixel
                // (box filter): each sample a random stratum of each axis (no stratum tied to another axis or
                // to an msaa4 point), within each half on its own so that the halves stay independent, as the
                // error estimate needs
                for (int k = 0; k < 2; ++k)
                    for (std::vector<uint32_t>& o : order[k]) {
                        o.resize(size_t(n_half[k]));
                        for (int j = 0; j < n_half[k]; ++j) o[size_t(j)] = uint32_t(j);
                        for (int j = n_half[k] - 1; j > 0; --j)
                            std::swap(o[size_t(j)], o[rng.next_u32() % uint32_t(j + 1)]);
                    }
                glm::vec3 a(0.0f), b(0.0f);
                int hits = 0;
                for (int i = 0; i < s.spp; ++i) {
                    const int k = i % 2, j = i / 2;
                    const float strata = float(n_half[k]);
                    auto stratified = [&](int axis) {
                        return std::min((float(order[k][axis][size_t(j)]) + rng.uniform()) / strata, 0.99999994f);
                    };
                    const float u1 = stratified(0);
                    const glm::vec2 first_light(u1, stratified(1));
                    float sx, sy; // window coordinates within the pixel, y up
                    if (s.filter == PixelFilter::Msaa4) {
                        sx = kMsaa4Positions[(i / 2) % 4][0], sy = kMsaa4Positions[(i / 2) % 4][1];
                    } else {
                        sx = stratified(2), sy = stratified(3);
                    }
                    const float wx = float(x) + sx, wy = float(H - 1 - row) + sy;
                    const glm::vec2 ndc(2.0f * wx / float(W) - 1.0f, 2.0f * wy / float(H) - 1.0f);
                    glm::vec4 n = camera.inverse_view_projection * glm::vec4(ndc, -1.0f, 1.0f);
                    glm::vec4 f = camera.inverse_view_projection * glm::vec4(ndc, 1.0f, 1.0f);
                    const glm::vec3 near_p = glm::vec3(n) / n.w, far_p = glm::vec3(f) / f.w;
                    const glm::vec3 d = far_p - near_p;
                    const float len = glm::length(d);
                    bool hit_hair = false;
                    const glm::vec3 L = tracer.radiance(near_p, d / len, len, first_light, rng, hit_hair, my_rays);
                    (i % 2 == 0 ? a : b) += L;
                    hits += hit_hair ? 1 : 0;
                }
                for (int c = 0; c < 3; ++c) sum_a.at(x, row, c) = a[c], sum_b.at(x, row, c) = b[c];
                r.hair_coverage[size_t(row) * size_t(W) + size_t(x)] = float(hits) / float(s.spp);
            }
            const int done = rows_done.fetch_add(1) + 1;
            if (index == 0 && progress) progress("tracing", double(done) / double(H));
        }
        rays += my_rays;
    };
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back(work, i);
    work(0);
    for (std::thread& t : pool) t.join();
    if (progress) progress("tracing", 1.0);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    r.rays = rays.load();

    const int n_a = n_half[0], n_b = n_half[1];
    r.image = Image(W, H, 3), r.half_a = Image(W, H, 3), r.half_b = Image(W, H, 3);
    for (size_t i = 0; i < r.image.pixels.size(); ++i) {
        r.image.pixels[i] = (sum_a.pixels[i] + sum_b.pixels[i]) / float(s.spp);
        r.half_a.pixels[i] = sum_a.pixels[i] / float(n_a);
        r.half_b.pixels[i] = n_b > 0 ? sum_b.pixels[i] / float(n_b) : 0.0f;
    }
    r.half_difference = n_b > 0 ? relative_l1_over(r.half_a, r.half_b, r.image, r.hair_coverage) : std::nan("");
    r.block_half_difference =
        n_b > 0 ? relative_l1_over_blocks(r.half_a, r.half_b, r.image, r.hair_coverage, kErrorBlock) : std::nan("");
    return r;
}

} // namespace hairshade
