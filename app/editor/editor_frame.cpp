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
    s.lobe_gains = gains;
    s.shadows = shadows_in_use();
    s.view = view_ == DebugView::Transmittance && s.shadows ? RenderView::Transmittance : RenderView::Shaded;
    return s;
}

void Editor::ensure_reference_directions() {
    if (reference_version_ == light_version_ && reference_count_ == settings_.reference_directions) return;
    renderer_.set_reference_directions(reference_directions(scene_, settings_.reference_directions));
    reference_version_ = light_version_;
    reference_count_ = settings_.reference_directions;
}

Editor::Rendered Editor::render_view(const RenderSettings& s, const ProgressFn& progress, bool for_viewport) {
    apply_appearance_to_renderer();
    bool error_view_now = view_ == DebugView::Error && !(for_viewport && preview_);
    if (s.method == ShadingMethod::Reference || error_view_now) ensure_reference_directions();
    ProgressFn reference_progress;
    if (progress) reference_progress = [&](const std::string&, double fraction) { progress("reference", fraction); };
    Rendered out;
    if (!error_view_now) {
        out.stats = renderer_.render(camera_, s, reference_progress);
        out.display = renderer_.read_display();
        if (!for_viewport) out.linear = renderer_.read_linear(); // the viewport shows the display image only
        if (for_viewport) error_l1_ = -1.0;
        return out;
    }
    // the error view: xu and the reference without background, the reference kept while nothing changes
    RenderSettings xu = s, reference = s;
    xu.method = s.method == ShadingMethod::Table ? ShadingMethod::Table : ShadingMethod::Xu, xu.background = false;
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

void Editor::render_viewport(const ProgressFn& progress) {
    if (!dirty_) return;
    resolve_framing();
    std::optional<std::chrono::steady_clock::time_point> edit = edit_pending_;
    edit_pending_.reset();
    float scale = viewport_scale_ * (preview_ ? 0.5f : 1.0f);
    int w = std::max(1, int(std::lround(float(viewport_.width) * scale)));
    int h = std::max(1, int(std::lround(float(viewport_.height) * scale)));
    Rendered r;
    try {
        r = render_view(frame_settings(w, h), progress, true);
    } catch (...) {
        dirty_ = false; // the loop decides what to change; no retry of the same frame
        frame_stale_ = true;
        throw;
    }
    texture_.upload(r.display);
    report_.stats = r.stats;
    report_.width = w, report_.height = h;
    report_.preview = preview_;
    edit_in_frame_ = edit;
    dirty_ = false;
    frame_stale_ = false;
}

void Editor::set_error_full_scale(float s) {
    if (!(s >= 0.001f && s <= 10.0f)) throw InputError("the error view's full scale must be within 0.001 .. 10");
    if (s == error_full_scale_) return;
    error_full_scale_ = s;
    if (view_ == DebugView::Error) dirty_ = true; // the reference is kept: only xu is rendered again
}

void Editor::frame_shown(std::chrono::steady_clock::time_point when) {
    if (!edit_in_frame_) return;
    report_.latency_ms = std::chrono::duration<double, std::milli>(when - *edit_in_frame_).count();
    edit_in_frame_.reset();
}

void Editor::screenshot(const std::string& path, int width, int height, const ProgressFn& progress) {
    std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr") throw InputError("screenshot " + path + ": the file must be .png or .exr");
    check_setting(render_settings_spec(), "width", "screenshot", width);
    check_setting(render_settings_spec(), "height", "screenshot", height);
    resolve_framing();
    bool preview = preview_;
    preview_ = false;
    Rendered r;
    try {
        r = render_view(frame_settings(width, height), progress, false);
    } catch (...) {
        preview_ = preview;
        dirty_ = true, frame_stale_ = true;
        throw;
    }
    preview_ = preview;
    // the renderer's targets hold this frame now: unless it is the viewport's own, that one is rendered
    // again (before picking reads its strand ids)
    if (width != report_.width || height != report_.height || report_.preview) dirty_ = true, frame_stale_ = true;
    write_image(path, ext == ".png" || view_ == DebugView::Error ? r.display : r.linear);
    note("screenshot " + path + " (" + std::to_string(width) + "x" + std::to_string(height) + ")");
}

// ---- painting

std::vector<uint32_t> Editor::strands_under(glm::vec2 window_px, float radius_window_px) {
    if (frame_stale_) {
        dirty_ = true;
        render_viewport({});
    }
    int fw = renderer_.frame_width(), fh = renderer_.frame_height();
    if (fw < 1 || fh < 1) return {};
    float sx = float(fw) / float(viewport_.width), sy = float(fh) / float(viewport_.height);
    glm::vec2 p((window_px.x - float(viewport_.x)) * sx, (window_px.y - float(viewport_.y)) * sy);
    return renderer_.strands_in_disc(p.x, p.y, radius_window_px * 0.5f * (sx + sy));
}

void Editor::begin_stroke(glm::vec2 window_px) {
    if (stroke_) end_stroke();
    validate_brush(brush);
    if (settings_.path != ShadingPath::Deferred)
        throw InputError("painting needs the deferred shading path (render.shading_path)");
    commit_edit();
    stroke_ = std::make_shared<std::vector<glm::vec4>>(*live_.modifiers);
    live_.modifiers = stroke_;
    painted_last_ = 0;
    stroke_last_ = window_px;
    size_t changed = apply_brush(*stroke_, strands_under(window_px, brush.radius_px), brush);
    painted_last_ += changed;
    if (changed) modifiers_changed_ = true, mark_dirty();
}

void Editor::continue_stroke(glm::vec2 window_px) {
    if (!stroke_) return begin_stroke(window_px);
    size_t changed = 0;
    for (glm::vec2 dab : stroke_dabs(stroke_last_, window_px, brush.radius_px))
        changed += apply_brush(*stroke_, strands_under(dab, brush.radius_px), brush);
    stroke_last_ = window_px;
    painted_last_ += changed;
    if (changed) modifiers_changed_ = true, mark_dirty();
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
    char line[512];
    const FrameReport& f = report_;
    char latency[48] = "edit -> frame: -";
    if (f.latency_ms >= 0.0) std::snprintf(latency, sizeof latency, "edit -> frame %.0f ms", f.latency_ms);
    std::snprintf(line, sizeof line, "frame %.0f ms (%s) | %s | %d lights | %s strands | %s segments | %dx%d%s | %s%s",
                  f.frame_ms(), f.stats.gpu_timed ? "GPU time" : "wall time", latency, light_count(),
                  thousands(scene_.hair.strand_count()).c_str(), thousands(scene_.hair.segment_count()).c_str(),
                  f.width, f.height, f.preview ? " preview" : "", method_name(settings_.method),
                  shadows_in_use() ? " | shadows" : "");
    return line;
}

} // namespace hairshade
