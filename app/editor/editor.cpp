// Editor: construction, the appearance and its undo, `set`, the camera and the view settings.
#include "editor.h"

#include "hair/point_modifiers.h"

#include <cmath>
#include <cstdio>

#include "input_error.h"
#include "orbit_controls.h"
#include "presets.h"
#include "render/choose_lights.h"
#include "scene/budget_settings.h"
#include "scene/scene_upload.h"
#include "scene/params_json.h"
#include "scene/settings_json.h"
#include "scene_parts.h"

namespace hairshade {

const char* debug_view_name(DebugView v) {
    switch (v) {
    case DebugView::Shaded:
        return "shaded";
    case DebugView::LobeR:
        return "R";
    case DebugView::LobeTT:
        return "TT";
    case DebugView::LobeTRT:
        return "TRT";
    case DebugView::Transmittance:
        return "transmittance";
    case DebugView::Error:
        return "error";
    case DebugView::MultipleScattering:
        return "multiple scattering";
    }
    return "shaded";
}

DebugView parse_debug_view(const std::string& name) {
    for (DebugView v : {DebugView::Shaded, DebugView::LobeR, DebugView::LobeTT, DebugView::LobeTRT,
                        DebugView::Transmittance, DebugView::Error, DebugView::MultipleScattering})
        if (name == debug_view_name(v)) return v;
    throw InputError("unknown view '" + name +
                     "' (known: shaded, R, TT, TRT, transmittance, error, multiple scattering)");
}

Editor::Editor(nlohmann::json scene_json, std::string base_dir, float viewport_scale)
    : json_(std::move(scene_json)), base_dir_(std::move(base_dir)) {
    set_viewport_scale(viewport_scale);
    band_planner_.guess(int(ShadingMethod::Reference), 2e-4); // a direction costs about a tenth of a light
    // on the GL thread: lights.count "auto" renders
    scene_ = build_scene(json_, base_dir_, stderr_progress("fitting SRBF lights"), light_count_by_rendering());
    error_budget_ = error_budget_of(json_);
    for (const std::string& w : scene_.warnings) note("warning: " + w);
    settings_ = scene_.render;
    shadows_ = scene_.shadows;
    camera_ = scene_.camera;
    if (settings_.view == RenderView::Transmittance) view_ = DebugView::Transmittance;
    live_.params = scene_.params;
    live_.exposure = scene_.render.exposure;
    live_.lobe_gains = scene_.render.lobe_gains;
    live_.modifiers = std::make_shared<const std::vector<glm::vec4>>(scene_.hair.modifiers);
    live_.paint = initial_paint(scene_.paint, scene_.hair.points.size());
    committed_ = live_;
    sort_by_power(scene_.lights); // the progressive frame's first slices carry most of the light
    fitted_lights_ = scene_.lights;
    if (scene_.environment) {
        rotation_deg_ = fitted_rotation_ = scene_.environment->rotation_deg;
        unrotated_map_ = scene_.environment;
    }
    upload_scene(renderer_, scene_);
    uploaded_modifiers_ = live_.modifiers;
    uploaded_paint_ = live_.paint; // upload_scene set hair.point_modifiers: the gradient times this paint
    if (scene_.render.method == ShadingMethod::Reference)
        reference_version_ = light_version_, reference_count_ = settings_.reference_directions;
    if (shadows_.enabled) restart_shadows();
}

Editor::~Editor() = default;

void Editor::note(const std::string& message) {
    std::fprintf(stderr, "hairshade edit: %s\n", message.c_str());
    messages_.push_back(message);
    if (messages_.size() > 50) messages_.erase(messages_.begin());
}

void Editor::mark_dirty(bool edit) {
    dirty_ = true;
    ++image_version_;
    if (edit && !edit_pending_) edit_pending_ = std::chrono::steady_clock::now();
}

// ---- appearance and undo

void Editor::edit_appearance(const Appearance& a) {
    validate(a.params);
    check_setting(render_settings_spec(), "exposure", "render", a.exposure);
    for (int k = 0; k < 3; ++k)
        if (!(a.lobe_gains[k] >= 0.0f && a.lobe_gains[k] <= 100.0f))
            throw InputError("lobe gains must be within 0 .. 100");
    if (!a.modifiers || a.modifiers->size() != scene_.hair.strand_count())
        throw InputError("the modifiers do not match the hair's strands");
    if (!a.paint || a.paint->size() != scene_.hair.points.size())
        throw InputError("the paint does not match the hair's points");
    if (a == live_) return;
    live_ = a;
    mark_dirty();
}

void Editor::commit_edit() {
    if (live_ == committed_ || stroke_) return;
    history_.record(committed_);
    committed_ = live_;
}

bool Editor::undo() {
    if (stroke_) end_stroke();
    commit_edit();
    std::optional<Appearance> s = history_.undo(live_);
    if (!s) return false;
    live_ = committed_ = *s;
    mark_dirty();
    return true;
}

bool Editor::redo() {
    if (stroke_) end_stroke();
    commit_edit();
    std::optional<Appearance> s = history_.redo(live_);
    if (!s) return false;
    live_ = committed_ = *s;
    mark_dirty();
    return true;
}

void Editor::set_melanin(const Melanin& m, const glm::vec3& dye) {
    if (!(m.eumelanin >= 0.0 && m.pheomelanin >= 0.0)) throw InputError("melanin concentrations must not be negative");
    if (!(dye.x >= 0.0f && dye.y >= 0.0f && dye.z >= 0.0f && dye.x <= 20.0f && dye.y <= 20.0f && dye.z <= 20.0f))
        throw InputError("a dye's absorption must be within 0 .. 20");
    Appearance a = live_;
    a.params.sigma_a = sigma_a_from_melanin(m);
    for (int c = 0; c < 3; ++c) a.params.sigma_a[size_t(c)] += double(dye[c]);
    edit_appearance(a);
}

void Editor::apply_appearance_to_renderer() {
    renderer_.set_params(live_.params); // uniforms only
    if (modifiers_changed_ || uploaded_modifiers_ != live_.modifiers) {
        renderer_.set_strand_modifiers(*live_.modifiers);
        uploaded_modifiers_ = live_.modifiers;
        modifiers_changed_ = false;
    }
    if (paint_changed_ || uploaded_paint_ != live_.paint) {
        // one buffer update: the scene's gradient times the paint (hair.point_modifiers as render has it)
        renderer_.set_point_modifiers(combine_point_modifiers(scene_.hair_gradient, *live_.paint));
        uploaded_paint_ = live_.paint;
        paint_changed_ = false;
    }
}

// ---- set: parameters and scene keys

nlohmann::json Editor::json_now() const {
    nlohmann::json j = json_;
    j["params"] = params_to_json(live_.params);
    RenderSettings r = settings_;
    r.exposure = live_.exposure;
    r.lobe_gains = live_.lobe_gains;
    r.view = view_ == DebugView::Transmittance ? RenderView::Transmittance : RenderView::Shaded;
    settings_to_json(r, render_settings_spec(), j["render"]);
    settings_to_json(shadows_, shadow_settings_spec(), j["shadows"]);
    settings_to_json(settings_, shading_settings_spec(), j["shading"]);
    settings_to_json(settings_, xu_settings_spec(), j["xu"]);
    j["camera"] = nlohmann::json::object(); // placed where it is now: no framing
    settings_to_json(camera_, camera_settings_spec(), j["camera"]);
    if (scene_.environment && j["lights"].is_object()) j["lights"]["rotation_deg"] = rotation_deg_;
    return j;
}

void Editor::apply_view_part(const Scene& v, bool camera_changed) {
    Appearance a = live_;
    a.exposure = v.render.exposure;
    a.lobe_gains = v.render.lobe_gains;
    edit_appearance(a);
    settings_ = v.render;
    if (v.render.view == RenderView::Transmittance)
        view_ = DebugView::Transmittance;
    else if (view_ == DebugView::Transmittance)
        view_ = DebugView::Shaded;
    if (camera_changed) {
        float near_plane = camera_.near_plane, far_plane = camera_.far_plane;
        camera_ = v.camera;
        camera_.near_plane = near_plane, camera_.far_plane = far_plane;
        auto_framed_ = false;
        if (v.frame_camera) frame_hair();
    }
    bool shadows_changed = v.shadows.enabled != shadows_.enabled || v.shadows.extinction != shadows_.extinction ||
                           v.shadows.resolution != shadows_.resolution;
    shadows_ = v.shadows;
    if (shadows_changed && shadows_.enabled) restart_shadows();
    mark_dirty();
}

void Editor::set(const std::string& assignment) {
    nlohmann::json j = json_now();
    apply_override(j, assignment);
    size_t eq = assignment.find('='), dot = assignment.find('.');
    std::string section = dot == std::string::npos || dot > eq ? "params" : assignment.substr(0, dot);
    if (section == "params") {
        Appearance a = live_;
        a.params = params_from_json(j["params"]);
        edit_appearance(a);
        commit_edit();
    } else if (section == "render" || section == "camera" || section == "shadows" || section == "shading" ||
               section == "xu") {
        apply_view_part(build_view_part(j, base_dir_), section == "camera");
        commit_edit();
    } else if (section == "hair") {
        // hair.melanin and hair.dye set sigma_a when a scene is built; live, sigma_a is the appearance's
        if (assignment.rfind("hair.melanin", 0) == 0 || assignment.rfind("hair.dye", 0) == 0)
            throw InputError("--set " + assignment +
                             ": in the editor, melanin and dye are the Fibre section's controls (script: {\"melanin\": "
                             "[eu, pheo], \"dye\": [r, g, b]})");
        Scene h = build_hair_part(j, base_dir_);
        replace_hair(std::move(h), j["hair"]);
    } else if (section == "lights") {
        start_lights(j); // the scene's lights key follows when the new lights arrive
        return;
    } else if (section != "description") {
        throw InputError("--set " + assignment + ": the editor does not set '" + section + "'");
    }
    json_ = j;
}

// ---- camera and view

void Editor::orbit(float yaw_deg, float pitch_deg) {
    if (!std::isfinite(yaw_deg) || !std::isfinite(pitch_deg)) throw InputError("orbit angles must be finite");
    orbit_camera(camera_, yaw_deg, pitch_deg);
    auto_framed_ = false;
    mark_dirty();
}

void Editor::zoom(float factor) {
    if (!(factor > 0.0f) || !std::isfinite(factor)) throw InputError("zoom factor must be positive");
    zoom_camera(camera_, factor);
    auto_framed_ = false;
    mark_dirty();
}

void Editor::pan(float dx_px, float dy_px) {
    if (!std::isfinite(dx_px) || !std::isfinite(dy_px)) throw InputError("pan offsets must be finite");
    pan_camera(camera_, dx_px, dy_px, float(viewport_.height));
    auto_framed_ = false;
    mark_dirty();
}

void Editor::frame_hair() {
    frame_pending_ = true;
    mark_dirty();
}

void Editor::set_view(DebugView v) {
    if (v == DebugView::Transmittance && !shadows_.enabled) {
        note("the transmittance view needs self-shadowing: turned on");
        set_shadows(true);
    }
    if (v == DebugView::Error && settings_.method == ShadingMethod::Reference) set_method(ShadingMethod::Xu);
    if (v == view_) return;
    view_ = v;
    mark_dirty();
}

void Editor::settings_changed() {
    validate(frame_settings(settings_.width, settings_.height)); // the settings as the next frame has them
    mark_dirty();
}

void Editor::set_method(ShadingMethod m) {
    if (m == settings_.method) return;
    settings_.method = m;
    if (m == ShadingMethod::Reference && view_ == DebugView::Error) view_ = DebugView::Shaded;
    mark_dirty();
}

void Editor::set_viewport(const ViewportRect& r) {
    ViewportRect c = r;
    c.width = std::max(1, c.width), c.height = std::max(1, c.height);
    if (c.x == viewport_.x && c.y == viewport_.y && c.width == viewport_.width && c.height == viewport_.height) return;
    bool resized = c.width != viewport_.width || c.height != viewport_.height;
    viewport_ = c;
    if (resized && auto_framed_) frame_pending_ = true;
    if (resized) mark_dirty(false);
}

void Editor::set_viewport_scale(float s) {
    if (!(s >= 0.05f && s <= 1.0f))
        throw InputError("viewport scale must be within 0.05 .. 1 (got " + std::to_string(s) + ")");
    if (s == viewport_scale_) return;
    viewport_scale_ = s;
    mark_dirty(false);
}

void Editor::set_preview(bool on) {
    if (on == preview_) return;
    preview_ = on;
    if (!on && report_.preview) mark_dirty(false); // the full-resolution frame after the drag
}

// ---- presets

void Editor::save_preset(const std::string& path) {
    hairshade::save_preset(path, live_, scene_.hair.strand_count());
    note("saved preset " + path);
}

void Editor::load_preset(const std::string& path) {
    Appearance a = hairshade::load_preset(path, live_, &scene_.hair);
    edit_appearance(a);
    commit_edit();
    note("loaded preset " + path);
}

} // namespace hairshade
