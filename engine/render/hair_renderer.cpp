// HairRenderer: the order of the passes of one frame (DESIGN §6) over the scene's GPU resources (render/passes/).
#include "render/hair_renderer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

#include "glsl_mirror.h"
#include "gpu/gl_driver.h"
#include "input_error.h"
#include "render/frame_context.h"
#include "render/gpu_scene.h"
#include "render/passes/background_pass.h"
#include "render/passes/deferred_shading_pass.h"
#include "render/passes/display_pass.h"
#include "render/passes/forward_shading_pass.h"
#include "render/passes/picking_pass.h"
#include "render/passes/row_work_pass.h"
#include "render/passes/visibility_pass.h"

namespace hairshade {

namespace {

// A GL error after a frame's commands: running out of memory is the scene's size meeting the GL's limit (an
// InputError, exit 2, naming what to reduce); any other error is the program's fault.
void throw_on_gl_error(const std::string& during) {
    const GLenum err = glGetError();
    if (err == GL_NO_ERROR) return;
    while (glGetError() != GL_NO_ERROR) {}
    if (err == GL_OUT_OF_MEMORY)
        throw InputError("the GL ran out of memory (GL_OUT_OF_MEMORY) during " + during +
                         ": the image, its MSAA samples or the hair are too large for this GL; reduce --width/--height,"
                         " render.samples or the hair's strands");
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%04X", unsigned(err));
    throw std::runtime_error(std::string("GL error ") + hex + " during " + during);
}

// What the visibility pass reads: the view uniforms and the strands drawn (FrameContext::set_view_uniforms,
// draw_ribbons), and the hair uploaded.
struct VisibilityKey {
    glm::mat4 view_projection{1.0f};
    glm::vec3 eye{0.0f}, forward{0.0f};
    bool orthographic = false;
    float width_scale = 1.0f;
    size_t segments = 0;
    uint64_t hair_version = 0;
    bool operator==(const VisibilityKey& o) const {
        return view_projection == o.view_projection && eye == o.eye && forward == o.forward &&
               orthographic == o.orthographic && width_scale == o.width_scale && segments == o.segments &&
               hair_version == o.hair_version;
    }
};

// Settings equal but for what only the display pass reads (exposure, tone curve) and the benchmarks' timing:
// every render key of render_settings_spec() compared, so that a key added there counts.
bool same_shading_settings(const RenderSettings& a, const RenderSettings& b) {
    for (const SettingSpec<RenderSettings>& spec : render_settings_spec()) {
        std::string key = spec.key;
        if (key == "exposure" || key == "tone_curve") continue;
        bool same = std::visit(
            [&](const auto& field) {
                using F = std::decay_t<decltype(field)>;
                if constexpr (std::is_member_object_pointer_v<F>) {
                    return a.*field == b.*field;
                } else {
                    return field.get(a) == field.get(b);
                }
            },
            spec.field);
        if (!same) return false;
    }
    return a.pass_items == b.pass_items && a.shadows == b.shadows && a.multiple_scattering == b.multiple_scattering &&
           a.energy_conserving == b.energy_conserving && a.xu_variant == b.xu_variant;
}

// A frame's targets and what they hold: the visibility buffer's view, and the scene and settings the linear
// image was shaded for.
struct TargetSet {
    FrameTargets targets;
    std::optional<VisibilityKey> visibility;
    std::optional<std::pair<uint64_t, RenderSettings>> shaded; // scene version, settings
    uint64_t last_used = 0;
    RowWork row_work; // of the visibility above, at row_shades_max shades a pixel; empty: to count
    int row_shades_max = 0;
};

template <class T>
void stable_sort_by(std::vector<T>& items, double (*power)(const T&)) {
    std::vector<std::pair<double, size_t>> order(items.size());
    for (size_t i = 0; i < items.size(); ++i) order[i] = {power(items[i]), i};
    std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    std::vector<T> sorted;
    sorted.reserve(items.size());
    for (const auto& o : order) sorted.push_back(items[o.second]);
    items = std::move(sorted);
}

double light_power(const SrbfLight& l) {
    return double(sl::hs_luminance(l.L)) * double(sl::hs_srbf_integral(l.lambda));
}
double direction_power(const EnvDirection& d) { return double(sl::hs_luminance(d.radiance_solid_angle)); }

} // namespace

void sort_by_power(std::vector<SrbfLight>& lights) { stable_sort_by(lights, &light_power); }
void sort_by_power(std::vector<EnvDirection>& directions) { stable_sort_by(directions, &direction_power); }

struct HairRenderer::Impl {
    GpuScene scene;
    // Two sets of targets: the editor's preview and full frames (or a screenshot) keep their buffers.
    std::array<TargetSet, 2> sets;
    TargetSet* current = &sets[0];
    uint64_t use_clock = 0;
    bool timed = real_gpu_timers(); // GL_TIME_ELAPSED queries that measure GPU time
    bool last_frame_deferred = false;
    uint64_t hair_version = 0, scene_version = 0; // bumped by every upload: the hair's; anything the shading reads
    size_t visibility_runs = 0, shading_runs = 0;
    // what was uploaded last: an upload of the same values (the editor sets the parameters every frame)
    // keeps the shaded image
    std::optional<FiberParams> params;
    std::vector<SrbfLight> lights;
    std::vector<glm::vec4> modifiers;
    std::vector<double> light_power_before, direction_power_before; // prefix sums of the items' power

    VisibilityPass visibility;
    DeferredShadingPass deferred_shading;
    BackgroundPass background;
    ForwardShadingPass forward_shading;
    DisplayPass display;
    PickingPass picking;
    RowWorkPass row_work;

    // A progressive frame in flight: copies of what its FrameContext refers to.
    struct Refinement {
        Camera camera;
        RenderSettings settings;
        FrameStats stats;
        LevelOfDetail lod;
        ShadingSlices::Plan plan;
        RefinementOptions options;
        int slices = 0;
        double shading_ms = 0.0;
    };
    std::optional<Refinement> refinement;
    RefinementState refinement_state;
    std::vector<RefinementBand> pending_bands; // set_refinement_band*, from the next slice

    void end_refinement() {
        pending_bands.clear();
        if (refinement && refinement_state.active) current->shaded.reset(); // a partial image
        refinement.reset();
        refinement_state.active = false;
    }

    // The warm-ups done: llvmpipe compiles a shader variant at its first draw.
    std::set<std::tuple<int, int, int, int, int, bool>> warmed, warmed_steps; // render()'s, the refinements'
    FrameStats render(const Camera& cam, const RenderSettings& s, const ProgressFn& progress) {
        end_refinement();
        std::tuple<int, int, int, int, int, bool> key{s.width,       s.height,    s.samples,
                                                      int(s.method), int(s.path), s.depth_prepass};
        if (!warmed.count(key)) {
            render_frame(cam, s, progress, true);
            warmed.insert(key);
        }
        return render_frame(cam, s, progress, false);
    }

    // The target set of this size (the least recently used one remade otherwise); its buffers dropped when remade.
    TargetSet& targets_for(const RenderSettings& s, int samples) {
        TargetSet* pick = nullptr;
        for (TargetSet& t : sets)
            if (t.targets.width == s.width && t.targets.height == s.height && t.targets.samples == samples) pick = &t;
        if (!pick) pick = sets[0].last_used <= sets[1].last_used ? &sets[0] : &sets[1];
        FrameTargets& t = pick->targets;
        if (t.width != s.width || t.height != s.height || t.samples != samples || !t.msaa_fbo) {
            pick->visibility.reset();
            pick->shaded.reset();
            pick->row_work = RowWork{};
            if (partial_set == pick) partial_visibility.reset(), partial_set = nullptr;
        }
        t.ensure(s.width, s.height, samples);
        pick->last_used = ++use_clock;
        current = pick;
        return *pick;
    }

    int clamped_samples(const RenderSettings& s) const {
        GLint max_samples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        return std::clamp(s.samples, 1, std::max(1, int(max_samples)));
    }

    static void reset_state(const RenderSettings& s) {
        glViewport(0, 0, s.width, s.height);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
    }

    VisibilityKey visibility_key(const FrameContext& f) const {
        VisibilityKey k;
        k.view_projection = f.view_projection;
        k.eye = f.camera.eye_position(), k.forward = f.camera.forward();
        k.orthographic = f.camera.orthographic;
        k.width_scale = f.width_scale, k.segments = f.segments;
        k.hair_version = hair_version;
        return k;
    }

    // The deferred path's visibility pass unless its buffer holds this view (the warm-up frame never keeps one).
    // A visibility pass in parts (draw_visibility_some): its frame, the target set and the segments drawn.
    std::optional<VisibilityKey> partial_visibility;
    TargetSet* partial_set = nullptr;
    size_t partial_done = 0;

    bool draw_visibility_some(const Camera& cam, const RenderSettings& s, size_t segments) {
        end_refinement();
        if (s.path != ShadingPath::Deferred) return true; // the forward path has no visibility target
        check_settings(s, scene.inputs());
        int samples = clamped_samples(s);
        TargetSet& t = targets_for(s, samples);
        FrameStats stats;
        LevelOfDetail lod = scene.hair.level_of_detail(cam, s, stats);
        ProgressFn none;
        FrameContext f{s, cam, cam.projection(float(s.width) / float(s.height)) * cam.view(), stats, none};
        f.segments = lod.segments, f.indices = lod.indices, f.strip = lod.strip, f.width_scale = lod.width_scale;
        VisibilityKey k = visibility_key(f);
        if (t.visibility && *t.visibility == k) return true;
        if (!partial_visibility || !(*partial_visibility == k) || partial_set != &t) {
            t.visibility.reset();
            t.shaded.reset();
            t.row_work = RowWork{};
            partial_visibility = k, partial_set = &t, partial_done = 0;
        }
        reset_state(s);
        scene.bind(t.targets);
        size_t count = f.strip ? f.segments : std::min(std::max<size_t>(segments, 1), f.segments - partial_done);
        visibility.run_part(f, t.targets, scene.head, partial_done, count);
        glFinish(); // the part's time is spent now
        partial_done += count;
        if (partial_done < f.segments) return false;
        partial_visibility.reset(), partial_set = nullptr;
        t.visibility = k, ++visibility_runs;
        return true;
    }

    void ensure_visibility(FrameContext& f, TargetSet& t) {
        VisibilityKey k = visibility_key(f);
        if (t.visibility && *t.visibility == k) return;
        if (partial_set == &t) partial_visibility.reset(), partial_set = nullptr; // drawn over
        t.visibility.reset();
        t.shaded.reset();
        t.row_work = RowWork{};
        visibility.run(f, t.targets, scene.head);
        f.stats.visibility_ran = true;
        if (!f.warming) t.visibility = k, ++visibility_runs;
    }

    FrameStats render_frame(const Camera& cam, const RenderSettings& s, const ProgressFn& progress, bool warming) {
        auto start = std::chrono::steady_clock::now();
        check_settings(s, scene.inputs());
        int samples = clamped_samples(s);
        TargetSet& t = targets_for(s, samples);
        FrameStats stats;
        stats.samples = samples;
        stats.gpu_timed = timed;

        LevelOfDetail lod = scene.hair.level_of_detail(cam, s, stats);
        FrameContext f{s, cam, cam.projection(float(s.width) / float(s.height)) * cam.view(), stats, progress};
        f.timed = timed, f.warming = warming, f.segments = lod.segments, f.indices = lod.indices, f.strip = lod.strip,
        f.width_scale = lod.width_scale;
        reset_state(s);
        scene.bind(t.targets);
        f.last_mark = std::chrono::steady_clock::now();

        if (s.time_passes) t.visibility.reset(), t.shaded.reset(); // a benchmark times every pass, every frame
        last_frame_deferred = s.path == ShadingPath::Deferred;
        if (last_frame_deferred) {
            // a warm-up with the visibility kept skips it (its program has been compiled by that frame)
            if (!(warming && t.visibility && *t.visibility == visibility_key(f))) ensure_visibility(f, t);
            bool shaded = !stats.visibility_ran && t.shaded && t.shaded->first == scene_version &&
                          same_shading_settings(t.shaded->second, s);
            if (!shaded) {
                deferred_shading.run(f, t.targets, scene);
                stats.shading_ran = true;
                if (warming) {
                    t.shaded.reset(); // one pixel
                } else {
                    t.shaded = std::make_pair(scene_version, s);
                    ++shading_runs;
                }
            } else {
                stats.shading_passes = 0;
            }
        } else {
            t.visibility.reset(); // the forward path draws into the depth the visibility target shares
            if (partial_set == &t) partial_visibility.reset(), partial_set = nullptr;
            t.shaded.reset();
            background.run(f, t.targets);
            forward_shading.run(f, t.targets, scene);
            stats.visibility_ran = stats.shading_ran = true;
            if (!warming) ++visibility_runs, ++shading_runs;
        }
        display.run(f, t.targets);
        finish_stats(stats, start);
        return stats;
    }

    void finish_stats(FrameStats& stats, std::chrono::steady_clock::time_point start) {
        stats.background_ms = background.timer.take_ms();
        stats.prepass_ms = visibility.timer.take_ms() + forward_shading.prepass_timer.take_ms();
        stats.shading_ms = deferred_shading.slices.take_ms() + forward_shading.slices.take_ms();
        stats.resolve_ms = forward_shading.resolve_timer.take_ms() + display.timer.take_ms();
        stats.gpu_ms = stats.background_ms + stats.prepass_ms + stats.shading_ms + stats.resolve_ms;
        throw_on_gl_error("the frame");
        stats.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

    // The target set holding a frame of this size, if any (nothing made).
    const TargetSet* find_targets(const RenderSettings& s, int samples) const {
        for (const TargetSet& t : sets)
            if (t.targets.width == s.width && t.targets.height == s.height && t.targets.samples == samples &&
                t.targets.msaa_fbo)
                return &t;
        return nullptr;
    }

    bool only_display(const Camera& cam, const RenderSettings& s) const {
        if (s.path != ShadingPath::Deferred) return false;
        const TargetSet* t = find_targets(s, clamped_samples(s));
        if (!t || !t->visibility || !t->shaded || t->shaded->first != scene_version ||
            !same_shading_settings(t->shaded->second, s))
            return false;
        FrameStats stats;
        LevelOfDetail lod = scene.hair.level_of_detail(cam, s, stats);
        ProgressFn none;
        FrameContext f{s, cam, cam.projection(float(s.width) / float(s.height)) * cam.view(), stats, none};
        f.segments = lod.segments, f.width_scale = lod.width_scale;
        return *t->visibility == visibility_key(f);
    }

    // ---- progressive frames

    int begin_refinement(const Camera& cam, const RenderSettings& s, const RefinementOptions& o) {
        end_refinement();
        auto start = std::chrono::steady_clock::now();
        if (s.path != ShadingPath::Deferred) throw InputError("a progressive frame needs the deferred shading path");
        if (o.items_per_step < 0 || o.bands < 1)
            throw InputError("a progressive frame needs items_per_step >= 0 and bands >= 1");
        check_settings(s, scene.inputs());
        Refinement r;
        r.camera = cam, r.settings = s, r.options = o;
        r.options.bands = std::min(o.bands, std::max(1, (s.height + kBandRows - 1) / kBandRows));
        int samples = clamped_samples(s);
        TargetSet& t = targets_for(s, samples);
        r.stats.samples = samples;
        r.stats.gpu_timed = timed;
        r.lod = scene.hair.level_of_detail(cam, s, r.stats);
        ProgressFn none;
        FrameContext f{r.settings, r.camera, cam.projection(float(s.width) / float(s.height)) * cam.view(), r.stats,
                       none};
        f.timed = timed, f.segments = r.lod.segments, f.width_scale = r.lod.width_scale;
        reset_state(s);
        scene.bind(t.targets);
        last_frame_deferred = true;
        bool shaded = t.visibility && *t.visibility == visibility_key(f) && t.shaded &&
                      t.shaded->first == scene_version && same_shading_settings(t.shaded->second, s);
        if (shaded) { // an exposure or tone curve edit: the display pass alone, nothing to refine
            display.run(f, t.targets);
            t.shaded = std::make_pair(scene_version, s);
            r.stats.wall_ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            refinement_state = RefinementState{};
            refinement_state.power_shaded = 1.0;
            refinement = std::move(r);
            return 0;
        }
        ensure_visibility(f, t);
        int shades = std::clamp(s.max_shades, 1, samples);
        r.plan = ShadingSlices::plan(f, scene, shades);
        if (o.items_per_step > 0) r.plan.chunk = std::min(r.plan.chunk, o.items_per_step);
        r.slices = std::max(1, (r.plan.total + r.plan.chunk - 1) / r.plan.chunk);
        r.stats.shading_passes = r.slices;
        // llvmpipe compiles a shader variant at its first draw (seconds on a busy machine), and the slices
        // after the first blend, another variant: both drawn once now over the first band's rows, which the
        // first slice overwrites, so that no step of the frame compiles
        std::tuple<int, int, int, int, int, bool> key{s.width,       s.height,    s.samples,
                                                      int(s.method), int(s.path), s.depth_prepass};
        if (!warmed_steps.count(key) && r.plan.total > 0) {
            f.timed = false;
            int rows = std::min(s.height, kBandRows);
            std::vector<std::array<int, 4>> rect{{0, 0, s.width, rows}}; // the empty pixels' program as well
            RefinementBand band{0, rows, 0, s.width};
            deferred_shading.run_step(f, t.targets, scene, r.plan, 0, 1, false, band, rect);
            deferred_shading.run_step(f, t.targets, scene, r.plan, 0, 1, true, band, rect);
            glFinish();
            warmed_steps.insert(key);
        }
        r.stats.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        t.shaded.reset();
        refinement_state = RefinementState{};
        refinement_state.active = true;
        refinement_state.step_count = r.slices * r.options.bands;
        refinement_state.item_count = r.plan.total;
        refinement_state.items_per_step = r.plan.chunk;
        refinement_state.bands = r.options.bands;
        refinement_state.band_list = equal_bands(r.options.bands, s.width, s.height);
        refinement_state.lights = r.plan.lights;
        refinement = std::move(r);
        return refinement_state.step_count;
    }

    // Bands start at multiples of kBandRows (software rasterisers shade blocks of 4 x 4 pixels: a band
    // that cut through them would shade some pixels twice, masked); the last ends at the image's top.
    static constexpr int kBandRows = HairRenderer::kRefinementBandRows;
    static std::vector<int> equal_band_starts(int bands, int height) {
        int units = (height + kBandRows - 1) / kBandRows;
        bands = std::clamp(bands, 1, std::max(1, units));
        std::vector<int> starts(size_t(bands) + 1);
        for (int b = 0; b <= bands; ++b)
            starts[size_t(b)] = std::min(height, kBandRows * int(int64_t(units) * b / bands));
        return starts;
    }
    static std::vector<RefinementBand> full_width_bands(const std::vector<int>& starts, int width) {
        std::vector<RefinementBand> out;
        for (size_t b = 0; b + 1 < starts.size(); ++b) out.push_back({starts[b], starts[b + 1], 0, width});
        return out;
    }
    static std::vector<RefinementBand> equal_bands(int bands, int width, int height) {
        return full_width_bands(equal_band_starts(bands, height), width);
    }

    double power_before(int items) const {
        const std::vector<double>& p = refinement->plan.lights ? light_power_before : direction_power_before;
        if (p.empty()) return 0.0;
        return p[size_t(std::clamp(items, 0, int(p.size()) - 1))];
    }

    // The rows' work of this target set's visibility, counted once per visibility and shades a pixel.
    // (What count_row_work_some left to count is counted now.)
    const RowWork& row_work_of(TargetSet& t, int shades) {
        if (t.row_shades_max != shades) t.row_work = RowWork{};
        if (!t.row_work.complete()) {
            row_work.count_rows(t.targets, scene.hair.vertex_array(), shades, t.targets.height, t.row_work);
            t.row_shades_max = shades;
        }
        return t.row_work;
    }

    bool count_row_work_some(const RenderSettings& s, int rows) {
        if (s.path != ShadingPath::Deferred) return true;
        int samples = clamped_samples(s);
        TargetSet* found = nullptr; // the set draw_visibility_some drew (no other is made or reset for it)
        for (TargetSet& t : sets)
            if (t.targets.width == s.width && t.targets.height == s.height && t.targets.samples == samples) found = &t;
        if (!found || !found->visibility) return true; // nothing drawn to count
        TargetSet& t = *found;
        current = found;
        int shades = std::clamp(s.max_shades, 1, std::max(1, t.targets.samples));
        if (t.row_shades_max != shades) t.row_work = RowWork{};
        if (t.row_work.complete()) return true;
        t.row_shades_max = shades;
        int counted = t.row_work.shades.empty() ? 0 : t.row_work.rows_counted;
        row_work.count_rows(t.targets, scene.hair.vertex_array(), shades, counted + std::max(rows, 1), t.row_work);
        glFinish(); // the part's time is spent now
        throw_on_gl_error("counting the rows' work");
        return t.row_work.complete();
    }

    bool refine(int steps) {
        if (!refinement || !refinement_state.active) return false;
        Refinement& r = *refinement;
        TargetSet& t = *current;
        auto start = std::chrono::steady_clock::now();
        // a band's pixels with no hair in any sample need no shading: the first slice writes them the
        // deferred pass's value for them (the environment or 0), the others add nothing there. Counted
        // (its own pass, once per visibility) before the state below is set.
        const RowWork& work = row_work_of(t, std::clamp(r.settings.max_shades, 1, std::max(1, t.targets.samples)));
        ProgressFn none;
        FrameContext f{r.settings, r.camera,
                       r.camera.projection(float(r.settings.width) / float(r.settings.height)) * r.camera.view(),
                       r.stats, none};
        f.timed = false, f.segments = r.lod.segments, f.width_scale = r.lod.width_scale;
        reset_state(r.settings);
        scene.bind(t.targets);
        RefinementState& st = refinement_state;
        int bands = r.options.bands;
        bool slice_completed = false;
        for (int i = 0; i < steps && st.steps_done < st.step_count; ++i) {
            if (!pending_bands.empty() && st.steps_done % bands == 0) { // at a slice's start
                int slices_done = st.steps_done / bands;
                st.band_list = std::move(pending_bands);
                pending_bands.clear();
                r.options.bands = bands = int(st.band_list.size());
                st.steps_done = slices_done * bands;
                st.step_count = r.slices * bands;
                st.bands = bands;
            }
            int slice = st.steps_done / bands, band = st.steps_done % bands;
            int first = slice * r.plan.chunk, count = std::max(0, std::min(r.plan.chunk, r.plan.total - first));
            const RefinementBand& area = st.band_list[size_t(band)];
            deferred_shading.run_step(f, t.targets, scene, r.plan, first, count, slice > 0, area,
                                      work.rects(t.targets.width, area, kBandRows));
            ++st.steps_done;
            if (band == bands - 1) {
                slice_completed = true;
                st.items_done = std::min(r.plan.total, first + count);
            }
        }
        double total = power_before(r.plan.total);
        st.power_shaded = total > 0.0 ? power_before(st.items_done) / total : 1.0;
        bool done = st.steps_done >= st.step_count;
        if (slice_completed) {
            RenderSettings shown = r.settings;
            if (!done && st.power_shaded > 0.0) shown.exposure += float(std::log2(1.0 / st.power_shaded));
            FrameContext d{shown, r.camera, f.view_projection, r.stats, none};
            glFinish();
            auto display_start = std::chrono::steady_clock::now();
            display.run(d, t.targets);
            glFinish();
            st.display_ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - display_start).count();
        } else {
            glFinish();
        }
        if (done) {
            st.active = false;
            st.power_shaded = 1.0;
            t.shaded = std::make_pair(scene_version, r.settings);
            ++shading_runs;
            r.stats.shading_ran = true;
        }
        throw_on_gl_error("a refinement step");
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        r.stats.wall_ms += ms;
        r.stats.shading_wall_ms += ms;
        return slice_completed;
    }

    void touched_scene() {
        ++scene_version;
        end_refinement();
    }
};

HairRenderer::HairRenderer() : impl_(std::make_unique<Impl>()) {}
HairRenderer::~HairRenderer() = default;

namespace {

bool same_lights(const std::vector<SrbfLight>& a, const std::vector<SrbfLight>& b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](const SrbfLight& x, const SrbfLight& y) {
               return x.xi == y.xi && x.lambda == y.lambda && x.L == y.L;
           });
}

template <class T>
std::vector<double> power_prefix(const std::vector<T>& items, double (*power)(const T&)) {
    std::vector<double> before(items.size() + 1, 0.0);
    for (size_t i = 0; i < items.size(); ++i) before[i + 1] = before[i] + power(items[i]);
    return before;
}

} // namespace

void HairRenderer::set_hair(const StrandSet& hair, RibbonTopology topology) {
    impl_->scene.hair.upload(hair, topology);
    glm::vec3 lo, hi;
    impl_->scene.hair.sigma_scale_range(lo, hi);
    impl_->scene.fibre.set_sigma_scale_range(lo, hi); // the fit tables' sigma_a range
    ++impl_->hair_version;
    impl_->touched_scene();
}
void HairRenderer::set_head(const HeadMesh& head) {
    impl_->scene.head.upload(head);
    ++impl_->hair_version; // the visibility pass draws it
    impl_->touched_scene();
}
void HairRenderer::set_lights(const std::vector<SrbfLight>& lights) {
    impl_->scene.lights.set_lights(lights);
    impl_->light_power_before = power_prefix(lights, &light_power);
    if (!same_lights(lights, impl_->lights)) impl_->touched_scene();
    impl_->lights = lights;
}
void HairRenderer::set_environment(const Image& equirect) {
    impl_->scene.textures.set_environment(equirect);
    impl_->touched_scene();
}
void HairRenderer::set_reference_directions(const std::vector<EnvDirection>& directions) {
    impl_->scene.lights.set_directions(directions);
    impl_->direction_power_before = power_prefix(directions, &direction_power);
    impl_->touched_scene();
}
// The same values again (the editor sets them every frame) upload nothing: the fit tables and the
// convolution table are rebuilt only for new values.
void HairRenderer::set_params(const FiberParams& p) {
    if (impl_->params && same_params(*impl_->params, p)) return;
    impl_->scene.fibre.set(p);
    impl_->scene.conv_table.set_params(p); // rebuilt on the next table frame
    impl_->touched_scene();
    impl_->params = p;
}

bool HairRenderer::draw_visibility_some(const Camera& camera, const RenderSettings& settings, size_t segments) {
    return impl_->draw_visibility_some(camera, settings, segments);
}
size_t HairRenderer::visibility_segments_done() const { return impl_->partial_visibility ? impl_->partial_done : 0; }

bool HairRenderer::count_row_work_some(const RenderSettings& settings, int rows) {
    return impl_->count_row_work_some(settings, rows);
}
int HairRenderer::row_work_rows_counted() const {
    if (!impl_->current || impl_->current->row_work.shades.empty()) return 0;
    return impl_->current->row_work.rows_counted;
}

bool HairRenderer::table_stale(XuVariant variant) const { return impl_->scene.conv_table.stale(variant); }
bool HairRenderer::build_table_some(XuVariant variant, int rows) {
    return impl_->scene.conv_table.build_some(impl_->scene.textures, impl_->scene.fibre, variant, rows);
}
int HairRenderer::table_build_rows() { return ConvolutionTableTexture::build_rows_total(); }
int HairRenderer::table_build_rows_done() const { return impl_->scene.conv_table.build_rows_done(); }

void HairRenderer::set_shadowing(const DensityVolume* volume, const TransmittanceGrid* grid, float extinction) {
    impl_->touched_scene();
    if (!volume || !grid) return impl_->scene.shadows.clear();
    impl_->scene.shadows.set(*volume, *grid, extinction);
}

size_t HairRenderer::light_count() const { return impl_->scene.lights.light_count(); }
size_t HairRenderer::direction_count() const { return impl_->scene.lights.direction_count(); }

FrameStats HairRenderer::render(const Camera& camera, const RenderSettings& settings, const ProgressFn& progress) {
    return impl_->render(camera, settings, progress);
}
size_t HairRenderer::visibility_runs() const { return impl_->visibility_runs; }
size_t HairRenderer::shading_runs() const { return impl_->shading_runs; }

int HairRenderer::begin_refinement(const Camera& camera, const RenderSettings& settings, const RefinementOptions& o) {
    return impl_->begin_refinement(camera, settings, o);
}
bool HairRenderer::refine(int steps) { return impl_->refine(steps); }
bool HairRenderer::only_display(const Camera& camera, const RenderSettings& settings) const {
    return impl_->only_display(camera, settings);
}
void HairRenderer::set_refinement_bands(int bands) {
    if (impl_->refinement && impl_->refinement_state.active && bands >= 1)
        impl_->pending_bands =
            Impl::equal_bands(bands, impl_->refinement->settings.width, impl_->refinement->settings.height);
}
void HairRenderer::set_refinement_band_starts(const std::vector<int>& starts) {
    if (!impl_->refinement || !impl_->refinement_state.active) return;
    set_refinement_band_list(Impl::full_width_bands(starts, impl_->refinement->settings.width));
}
void HairRenderer::set_refinement_band_list(const std::vector<RefinementBand>& bands) {
    if (!impl_->refinement || !impl_->refinement_state.active) return;
    const RenderSettings& s = impl_->refinement->settings;
    if (!bands_tile_the_image(bands, s.width, s.height, kRefinementBandRows))
        throw std::invalid_argument("refinement bands must cover the " + std::to_string(s.width) + "x" +
                                    std::to_string(s.height) + " image once, row bands from the bottom starting at " +
                                    "multiples of " + std::to_string(kRefinementBandRows) +
                                    " rows, each cut into columns from left to right");
    impl_->pending_bands = bands;
}
const RowWork& HairRenderer::refinement_row_work() {
    static const RowWork none;
    Impl& m = *impl_;
    if (!m.refinement || !m.refinement_state.active) return none;
    TargetSet& t = *m.current;
    int shades = std::clamp(m.refinement->settings.max_shades, 1, std::max(1, t.targets.samples));
    return m.row_work_of(t, shades);
}
const std::vector<uint32_t>& HairRenderer::refinement_row_shades() { return refinement_row_work().shades; }
std::vector<std::array<int, 4>> HairRenderer::refinement_band_rects(int row_begin, int row_end) {
    Impl& m = *impl_;
    TargetSet& t = *m.current;
    if (!m.refinement || !m.refinement_state.active) return {{0, row_begin, t.targets.width, row_end - row_begin}};
    int shades = std::clamp(m.refinement->settings.max_shades, 1, std::max(1, t.targets.samples));
    return m.row_work_of(t, shades).rects(t.targets.width, row_begin, row_end, kRefinementBandRows);
}
const std::vector<RefinementBand>& HairRenderer::pending_band_list() const { return impl_->pending_bands; }
const RefinementState& HairRenderer::refinement() const { return impl_->refinement_state; }
FrameStats HairRenderer::refinement_stats() const {
    return impl_->refinement ? impl_->refinement->stats : FrameStats{};
}

Image HairRenderer::read_linear() const {
    const FrameTargets& t = impl_->current->targets;
    return t.read(t.linear_fbo.get(), GL_FLOAT);
}
Image HairRenderer::read_display() const {
    const FrameTargets& t = impl_->current->targets;
    return t.read(t.display_fbo.get(), GL_UNSIGNED_BYTE);
}
unsigned HairRenderer::display_framebuffer() const { return impl_->current->targets.display_fbo.get(); }

void HairRenderer::set_strand_modifiers(const std::vector<glm::vec4>& modifiers) {
    impl_->scene.hair.set_modifiers(modifiers);
    glm::vec3 lo, hi;
    impl_->scene.hair.sigma_scale_range(lo, hi);
    impl_->scene.fibre.set_sigma_scale_range(lo, hi); // the fit tables' sigma_a range
    if (modifiers != impl_->modifiers) impl_->touched_scene();
    impl_->modifiers = modifiers;
}

void HairRenderer::set_point_modifiers(const std::vector<glm::vec4>& modifiers) {
    impl_->scene.hair.set_point_modifiers(modifiers);
    glm::vec3 lo, hi;
    impl_->scene.hair.sigma_scale_range(lo, hi);
    impl_->scene.fibre.set_sigma_scale_range(lo, hi);
    impl_->touched_scene();
}

std::vector<PickedSample> HairRenderer::samples_in_disc(float x, float y, float radius) {
    if (!impl_->last_frame_deferred) return {};
    return impl_->picking.samples_in_disc(impl_->current->targets, impl_->scene.hair.vertex_array(), x, y, radius);
}

std::vector<uint32_t> HairRenderer::strands_in_disc(float x, float y, float radius) {
    if (!impl_->last_frame_deferred) return {};
    return impl_->picking.strands_in_disc(impl_->current->targets, impl_->scene.hair.vertex_array(), x, y, radius);
}

int HairRenderer::frame_width() const { return impl_->current->targets.width; }
int HairRenderer::frame_height() const { return impl_->current->targets.height; }

} // namespace hairshade
