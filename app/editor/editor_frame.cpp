// Editor: the viewport's frame (views, the error view against the reference), screenshots, painting, the status line.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editor.h"
#include "false_colour.h"
#include "image/image.h"
#include "input_error.h"
#include "io/file_names.h"
#include "orbit_controls.h"
#include "scene/scene_upload.h"

namespace hairshade {

namespace {

std::string thousands(size_t n) {
    std::string digits = std::to_string(n), out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

} // namespace

void Editor::resolve_framing() {
    if (!frame_pending_) return;
    frame_camera_on(camera_, bounds_of(scene_.hair), float(viewport_.width) / float(std::max(1, viewport_.height)));
    frame_pending_ = false;
    auto_framed_ = true;
}

RenderSettings Editor::frame_settings(int width, int height) const {
    RenderSettings s = settings_;
    s.width = width, s.height = height;
    s.exposure = live_.exposure;
    glm::vec3 gains = live_.effective_lobe_gains();
    if (view_ == DebugView::LobeR) gains = {live_.lobe_gains.x, 0.0f, 0.0f};
    if (view_ == DebugView::LobeTT) gains = {0.0f, live_.lobe_gains.y, 0.0f};
    if (view_ == DebugView::LobeTRT) gains = {0.0f, 0.0f, live_.lobe_gains.z};
    if (view_ == DebugView::MultipleScattering) gains = glm::vec3(0.0f), s.multiple_scattering = true; // its term alone
    s.lobe_gains = gains;
    s.shadows = shadows_in_use();
    s.view = view_ == DebugView::Transmittance && s.shadows ? RenderView::Transmittance : RenderView::Shaded;
    return s;
}

void Editor::ensure_reference_directions() {
    if (reference_version_ == light_version_ && reference_count_ == settings_.reference_directions) return;
    std::vector<EnvDirection> directions = reference_directions(scene_, settings_.reference_directions);
    sort_by_power(directions); // the progressive frame's first slices carry most of the light
    renderer_.set_reference_directions(directions);
    reference_version_ = light_version_;
    reference_count_ = settings_.reference_directions;
}

Editor::Rendered Editor::render_view(const RenderSettings& s, const ProgressFn& progress, bool for_viewport) {
    apply_appearance_to_renderer();
    bool error_view_now = view_ == DebugView::Error && !(for_viewport && preview_);
    if (s.method == ShadingMethod::Reference || error_view_now) ensure_reference_directions();
    ProgressFn reference_progress;
    if (progress)
        reference_progress = [&](const std::string& stage, double fraction) {
            progress(stage == "lights" ? "shading" : "reference", fraction);
        };
    Rendered out;
    if (!error_view_now) {
        out.stats = renderer_.render(camera_, s, reference_progress);
        out.display = renderer_.read_display();
        if (!for_viewport) out.linear = renderer_.read_linear(); // the viewport shows the display image only
        if (for_viewport) error_l1_ = -1.0;
        return out;
    }
    // the error view: the method (xu for the reference) and the reference without background, the reference
    // kept while nothing changes
    RenderSettings xu = s, reference = s;
    xu.method = error_view_method(s.method), xu.background = false;
    reference.method = ShadingMethod::Reference, reference.background = false;
    // the viewport's reference serves a screenshot of the same size too (same camera, same state)
    bool cached = error_reference_version_ == image_version_ && error_reference_.width == s.width &&
                  error_reference_.height == s.height;
    Image fresh;
    if (!cached) {
        renderer_.render(camera_, reference, reference_progress);
        fresh = renderer_.read_linear();
    }
    const Image& ref = cached ? error_reference_ : fresh;
    out.stats = renderer_.render(camera_, xu);
    out.linear = renderer_.read_linear();
    ErrorView ev = error_view(out.linear, ref, error_full_scale_);
    out.display = ev.colours;
    if (for_viewport) {
        if (!cached) error_reference_ = std::move(fresh);
        error_reference_version_ = image_version_;
        error_l1_ = ev.hair_l1;
        error_worst_ = ev.worst;
    }
    return out;
}

void Editor::render_viewport(const ProgressFn& progress, double budget_ms) {
    if (!dirty_ && stages_.empty()) return;
    if (settings_.path != ShadingPath::Deferred) return render_whole_frame(progress); // no progressive frames
    auto start = std::chrono::steady_clock::now();
    try {
        if (dirty_) {
            dirty_ = false;
            plan_stages();
            if (std::getenv("HAIRSHADE_EDIT_STEPS"))
                std::fprintf(
                    stderr, "planned: %zu stages: %.1f ms\n", stages_.size(),
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        }
        // steps until the budget of a UI frame is spent; an edit's first frame is shown at once
        for (int steps = 1; !stages_.empty(); ++steps) {
            if (steps > 1 && steps_per_frame_ == 0 &&
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() +
                        next_step_ms() >
                    budget_ms)
                break; // the next step would overrun the UI frame: it waits for the next one
            if (steps > 1 && steps_per_frame_ == 0 && next_step_shows())
                break; // a slice's last step, with its display pass and the window's draw after it, begins a UI frame
            uint64_t uploads = texture_.uploads();
            if (run_stage_step()) break;
            if (steps_per_frame_ > 0 && steps >= steps_per_frame_) break;
            if (steps_per_frame_ == 0 && texture_.uploads() != uploads) break; // a new image: the window shows it now
            if (steps_per_frame_ == 0 &&
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() >=
                    budget_ms)
                break;
        }
    } catch (...) {
        stages_.clear(); // the loop decides what to change; no retry of the same frame
        counting_rows_ = false;
        stage_begun_ = false;
        throw;
    }
}

void Editor::render_whole_frame(const ProgressFn& progress) {
    stages_.clear();
    counting_rows_ = false;
    resolve_framing();
    std::optional<std::chrono::steady_clock::time_point> edit = edit_pending_;
    edit_pending_.reset();
    if (edit && !unrefined_edit_) unrefined_edit_ = edit;
    float scale = viewport_scale_ * (preview_ ? 0.5f : 1.0f);
    int w = viewport_pixels_w(scale), h = viewport_pixels_h(scale);
    Rendered r;
    try {
        r = render_view(frame_settings(w, h), progress, true);
    } catch (...) {
        dirty_ = false; // the loop decides what to change; no retry of the same frame
        throw;
    }
    texture_.upload(r.display);
    report_.stats = r.stats;
    report_.width = w, report_.height = h;
    report_.preview = preview_;
    edit_in_frame_ = edit;
    first_frame_pending_ = bool(edit);
    refined_pending_ = !preview_;
    dirty_ = false;
}

void Editor::set_error_full_scale(float s) {
    if (!(s >= 0.001f && s <= 10.0f)) throw InputError("the error view's full scale must be within 0.001 .. 10");
    if (s == error_full_scale_) return;
    error_full_scale_ = s;
    if (view_ == DebugView::Error) dirty_ = true; // the reference is kept: only xu is rendered again
}

void Editor::frame_shown(std::chrono::steady_clock::time_point when) {
    auto ms = [&](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double, std::milli>(when - t).count();
    };
    if (first_frame_pending_ && edit_in_frame_) {
        report_.first_frame_ms = ms(*edit_in_frame_);
        report_.refined_ms = -1.0; // until this edit's refined frame
        edit_in_frame_.reset();
    }
    first_frame_pending_ = false;
    if (refined_pending_ && unrefined_edit_) {
        report_.refined_ms = ms(*unrefined_edit_);
        report_.ui_frame_max_ms = ui_frame_max_ms_;
        report_.ui_frame_after_first_max_ms = ui_frame_after_first_max_ms_;
        report_.refine_frames = refine_ui_frames_;
        report_.table_parts = table_parts_;
        unrefined_edit_.reset();
    }
    refined_pending_ = false;
}

void Editor::screenshot(const std::string& path, int width, int height, const ProgressFn& progress) {
    std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr") throw InputError("screenshot " + path + ": the file must be .png or .exr");
    check_setting(render_settings_spec(), "width", "screenshot", width);
    check_setting(render_settings_spec(), "height", "screenshot", height);
    resolve_framing();
    bool preview = preview_;
    preview_ = false;
    // a frame with the reference in it takes long: say how long first, then show its progress
    RenderSettings settings = frame_settings(width, height);
    bool cached = error_reference_version_ == image_version_ && error_reference_.width == width &&
                  error_reference_.height == height;
    bool with_reference = settings.method == ShadingMethod::Reference || (view_ == DebugView::Error && !cached);
    ProgressFn shown = progress;
    if (with_reference) {
        // the viewport's hair coverage and the cost of a shade as measured
        double shades = double(width) * double(height) * band_planner_.shades_per_pixel();
        double ms = band_planner_.ms_per_shade(int(ShadingMethod::Reference)) * settings_.reference_directions * shades;
        if (view_ == DebugView::Error) ms += band_planner_.ms_per_shade(int(settings.method)) * light_count() * shades;
        char what[160];
        std::snprintf(what, sizeof what, "screenshot %dx%d with the reference (%d directions): about %.0f s", width,
                      height, settings_.reference_directions, ms / 1000.0);
        note(std::string(what) + " (Esc cancels)");
        std::string label = what;
        if (progress) shown = [progress, label](const std::string&, double f) { progress(label, f); };
    }
    Rendered r;
    try {
        r = render_view(settings, shown, false);
    } catch (...) {
        preview_ = preview;
        stage_begun_ = false;
        throw;
    }
    preview_ = preview;
    stage_begun_ = false; // the one-shot frame ended the renderer's refinement: its stage begins again
    // the renderer's targets hold this frame now: unless it is the viewport's own, that one is rendered
    // again (before picking reads its strand ids)
    write_image(path, ext == ".png" || view_ == DebugView::Error ? r.display : r.linear);
    note("screenshot " + path + " (" + std::to_string(width) + "x" + std::to_string(height) + ")");
}

// ---- painting

void Editor::prepare_dabs() {
    // the visibility buffer of the viewport's frame at full size (kept while the view is unchanged): begun
    // as a progressive frame, which ends the one in flight (its stage begins again). About 5 ms on llvmpipe:
    // once for the dabs of one input event (no frame runs between them), not once a dab
    resolve_framing();
    renderer_.begin_refinement(camera_,
                               frame_settings(viewport_pixels_w(viewport_scale_), viewport_pixels_h(viewport_scale_)));
    stage_begun_ = false;
}

size_t Editor::dab(glm::vec2 window_px) {
    last_dab_ = window_px;
    int fw = renderer_.frame_width(), fh = renderer_.frame_height();
    if (fw < 1 || fh < 1) return 0;
    float sx = float(fw) / float(viewport_.width), sy = float(fh) / float(viewport_.height);
    glm::vec2 p((window_px.x - float(viewport_.x)) * sx, (window_px.y - float(viewport_.y)) * sy);
    float radius = brush.radius_px * 0.5f * (sx + sy);
    return apply_dab(*stroke_, scene_.hair, renderer_.samples_in_disc(p.x, p.y, radius), radius, brush);
}

void Editor::begin_stroke(glm::vec2 window_px) {
    if (stroke_) end_stroke();
    validate_brush(brush);
    if (settings_.path != ShadingPath::Deferred)
        throw InputError("painting needs the deferred shading path (render.shading_path)");
    commit_edit();
    stroke_ = std::make_shared<std::vector<glm::vec4>>(*live_.paint);
    live_.paint = stroke_;
    painted_last_ = 0;
    stroke_last_ = window_px;
    prepare_dabs();
    size_t changed = dab(window_px);
    painted_last_ += changed;
    if (changed) paint_changed_ = true, mark_dirty();
}

void Editor::continue_stroke(glm::vec2 window_px) {
    if (!stroke_) return begin_stroke(window_px);
    size_t changed = 0;
    prepare_dabs();
    for (glm::vec2 d : stroke_dabs(stroke_last_, window_px, brush.radius_px)) changed += dab(d);
    stroke_last_ = window_px;
    painted_last_ += changed;
    if (changed) paint_changed_ = true, mark_dirty();
}

void Editor::end_stroke() {
    if (!stroke_) return;
    stroke_.reset();
    commit_edit();
}

size_t Editor::paint_stroke(const std::vector<glm::vec2>& window_points, const Brush& b) {
    validate_brush(b);
    if (window_points.empty()) throw InputError("a stroke needs at least one point");
    Brush kept = brush;
    brush = b;
    try {
        begin_stroke(window_points[0]);
        for (size_t i = 1; i < window_points.size(); ++i) continue_stroke(window_points[i]);
        end_stroke();
    } catch (...) {
        brush = kept;
        if (stroke_) end_stroke();
        throw;
    }
    brush = kept;
    return painted_last_;
}

// ---- status

std::string Editor::status_line() const {
    char line[640];
    const FrameReport& f = report_;
    char first[32] = "-", refined[32] = "-", refining[96] = "";
    if (f.first_frame_ms >= 0.0) std::snprintf(first, sizeof first, "%.0f ms", f.first_frame_ms);
    if (f.refined_ms >= 0.0) std::snprintf(refined, sizeof refined, "%.0f ms", f.refined_ms);
    RefinementLine r = refinement_line();
    if (r.refining) {
        std::snprintf(refined, sizeof refined, "...");
        std::snprintf(refining, sizeof refining, " | %s%s %d/%d", r.what.c_str(), r.coarse ? " (coarse)" : "", r.done,
                      r.total);
    }
    std::snprintf(line, sizeof line,
                  "frame %.0f ms (%s) | edit -> first frame %s, refined %s%s | %d lights | %s strands | %s segments | "
                  "%dx%d%s | %s%s",
                  f.frame_ms(), f.stats.gpu_timed ? "GPU time" : "wall time", first, refined, refining, light_count(),
                  thousands(scene_.hair.strand_count()).c_str(), thousands(scene_.hair.segment_count()).c_str(),
                  f.width, f.height, f.preview ? " preview" : "", method_name(settings_.method),
                  shadows_in_use() ? " | shadows" : "");
    return line;
}

} // namespace hairshade
