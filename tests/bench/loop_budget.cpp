// hairshade_loop_budget: the largest number of SRBF lights (xu) or environment directions (reference), copies
// of eight spread over the sphere, that a single shading pass sums correctly, by method, m and shades a pixel. On llvmpipe the
// loops of a shader invocation stop after 65,535 iterations in all; 65,535 / that number is the worst loop
// cost of one item, which loop_budget_items (engine/render/render_settings.h) is built on.
#include <cmath>
#include <algorithm>
#include <cstdio>

#include "gpu/gl_context.h"
#include "hair/procedural.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "render/hair_renderer.h"

using namespace hairshade;

namespace {

struct Probe {
    HairRenderer renderer;
    Camera camera;
    RenderSettings settings;
};

// Eight directions spread over the sphere: the loop cost of an item depends on where its light comes from
// (the root solves of the exact model), so the copies cycle through them.
std::vector<glm::vec3> spread_directions() {
    std::vector<glm::vec3> d;
    for (int i = 0; i < 8; ++i) {
        float y = 1.0f - (2.0f * float(i) + 1.0f) / 8.0f, r = std::sqrt(1.0f - y * y), a = 2.39996f * float(i);
        d.push_back({r * std::cos(a), y, r * std::sin(a)});
    }
    return d;
}

void set_items(Probe& p, ShadingMethod method, int k) {
    std::vector<glm::vec3> d = spread_directions();
    std::vector<SrbfLight> lights;
    std::vector<EnvDirection> dirs;
    for (int i = 0; i < k; ++i) {
        lights.push_back({d[size_t(i) % d.size()], 0.17f, glm::vec3(1.0f)});
        dirs.push_back({d[size_t(i) % d.size()], glm::vec3(0.01f)});
    }
    if (method == ShadingMethod::Xu)
        p.renderer.set_lights(lights);
    else
        p.renderer.set_reference_directions(dirs);
}

// The image sum of k (a multiple of 8) items in one pass over k / 8 times that of the eight in passes of one.
double linearity(Probe& p, RenderSettings s, int k) {
    s.pass_items = k;
    set_items(p, s.method, k);
    p.renderer.render(p.camera, s);
    double many = image_sum(p.renderer.read_linear());
    set_items(p, s.method, 8);
    s.pass_items = 1;
    p.renderer.render(p.camera, s);
    return many / (double(k / 8) * image_sum(p.renderer.read_linear()));
}

// The largest multiple of 8 (by doubling, then bisection) whose one-pass sum is within 1e-4 of the passes of one.
int largest_exact(Probe& p, const RenderSettings& s) {
    auto ok = [&](int k) { return std::abs(linearity(p, s, 8 * k) - 1.0) < 1e-4; };
    int lo = 1, hi = 2;
    if (!ok(lo)) return 0;
    while (hi <= 1024 && ok(hi)) lo = hi, hi *= 2;
    if (hi > 1024) return 8 * lo; // 8,192 items or more: no limit in sight
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        (ok(mid) ? lo : hi) = mid;
    }
    return 8 * lo;
}

} // namespace

int main() {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    std::printf("# %s\n", ctx->info().renderer.c_str());
    Probe p;
    ProceduralHair hair_style;
    hair_style.strands = 1500, hair_style.segments = 16, hair_style.radius = 0.04f, hair_style.wave = 0.6f;
    StrandSet hair = generate_hair(hair_style);
    p.camera.yaw_deg = 25.0f, p.camera.pitch_deg = 8.0f;
    p.settings.width = 96, p.settings.height = 72, p.settings.background = false;
    frame_bounds(p.camera, bounds_of(hair), 96.0f / 72.0f);
    p.renderer.set_hair(hair);
    p.renderer.set_params(FiberParams{});
    std::printf("method,m,shades,largest_exact_pass,worst_loop_iterations_per_item_and_shade,budget_items\n");
    for (ShadingMethod method : {ShadingMethod::Xu, ShadingMethod::Reference})
        for (int m : method == ShadingMethod::Xu ? std::vector<int>{2, 4, 8} : std::vector<int>{4})
            for (int shades : {1, 4}) {
                RenderSettings s = p.settings;
                s.method = method, s.quadrature_intervals = m, s.max_shades = shades;
                int k = largest_exact(p, s);
                std::printf("%s,%d,%d,%d,%.0f,%d\n", method_name(method), m, shades, k,
                            65535.0 / (double(std::max(k, 1)) * shades), loop_budget_items(method, m, shades));
                std::fflush(stdout);
            }
    // What the split costs: 40 studio lights in one pass (within the measured limit at m = 4 and 4 shades)
    // against the budget's passes, same image, best of 3.
    p.renderer.set_lights(studio_lights(40));
    RenderSettings t = p.settings;
    t.width = 320, t.height = 240, t.time_passes = true;
    frame_bounds(p.camera, bounds_of(hair), 320.0f / 240.0f);
    for (int items : {40, 0}) {
        t.pass_items = items;
        double best = 1e30;
        int passes = 0;
        for (int rep = 0; rep < 3; ++rep) {
            FrameStats st = p.renderer.render(p.camera, t);
            best = std::min(best, st.shading_wall_ms), passes = st.shading_passes;
        }
        std::printf("# 40 lights, 320x240: %d shading pass(es), shading %.0f ms\n", passes, best);
    }
    return 0;
}
