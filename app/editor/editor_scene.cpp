// Editor: lights (refits in the background), the environment map and its rotation, the hair, self-shadowing.
#include <cmath>
#include <filesystem>

#include "editor.h"
#include "input_error.h"
#include "render/choose_lights.h"
#include "scene/scene_upload.h"
#include "scene_parts.h"

namespace hairshade {

namespace {

float lights_rotation_in(const nlohmann::json& j) {
    if (!j.contains("lights") || !j["lights"].is_object() || !j["lights"].contains("env")) return 0.0f;
    const nlohmann::json& r = j["lights"].value("rotation_deg", nlohmann::json(0.0));
    return r.is_number() ? r.get<float>() : 0.0f;
}

std::string absolute(const std::string& path) {
    return path.empty() || path[0] == '/' ? path : std::filesystem::absolute(path).lexically_normal().string();
}

} // namespace

bool Editor::lights_adjustable() const {
    if (!json_.contains("lights") || !json_["lights"].is_object()) return true; // the default preset
    const nlohmann::json& l = json_["lights"];
    return !l.contains("file") && !l.contains("srbf");
}

std::string Editor::environment_path() const {
    if (json_.contains("lights") && json_["lights"].is_object() && json_["lights"].contains("env") &&
        json_["lights"]["env"].is_string()) {
        std::string p = json_["lights"]["env"].get<std::string>();
        return p.empty() || p[0] == '/' || base_dir_.empty() ? p : base_dir_ + "/" + p;
    }
    return "";
}

void Editor::request_light_count(int n) {
    if (n < 1 || n > 128) throw InputError("the number of lights must be 1 .. 128 (got " + std::to_string(n) + ")");
    if (!lights_adjustable())
        throw InputError("this scene's lights are a fixed list (lights.file or lights.srbf): their number is theirs");
    nlohmann::json j = json_now();
    j["lights"]["count"] = n;
    start_lights(j);
}

void Editor::set_environment_map(const std::string& path) {
    if (path.empty()) throw InputError("no environment map given");
    if (!std::filesystem::exists(path)) throw InputError("environment map " + path + " does not exist");
    nlohmann::json j = json_now();
    int count = light_count();
    nlohmann::json lights = {{"env", absolute(path)}, {"count", count}, {"rotation_deg", rotation_deg_}};
    for (const char* keep : {"seed", "fit_width", "repair"})
        if (j["lights"].is_object() && j["lights"].contains(keep)) lights[keep] = j["lights"][keep];
    j["lights"] = lights;
    start_lights(j);
}

void Editor::start_lights(const nlohmann::json& j) {
    if (lights_need_gl(j)) {
        // lights.count "auto" renders to choose N: on this (the GL) thread, progress on stderr
        note("choosing the number of lights (lights.count \"auto\") renders: this takes a while");
        Scene l = build_lights_part(j, base_dir_, stderr_progress("fitting SRBF lights"), light_count_by_rendering());
        apply_lights(std::move(l), lights_rotation_in(j));
        json_["lights"] = j["lights"];
        return;
    }
    if (light_job_) { // one fit at a time: the latest request waits for the running one
        pending_lights_ = j;
        return;
    }
    std::string base_dir = base_dir_;
    float rotation = lights_rotation_in(j);
    std::string what = j["lights"].contains("env")
                           ? "fitting " + std::to_string(j["lights"].value("count", 0)) + " SRBF lights"
                           : "building the lights";
    light_job_ = std::make_unique<BackgroundJob<LightResult>>(what, [j, base_dir, rotation](JobProgress& progress) {
        LightResult r;
        r.lights =
            build_lights_part(j, base_dir, [&](const std::string& stage, double f) { progress.report(stage, f); });
        r.rotation_deg = rotation;
        r.lights_json = j["lights"];
        return r;
    });
}

void Editor::apply_lights(Scene&& l, float fitted_rotation) {
    for (const std::string& w : l.warnings) note("warning: " + w);
    fitted_lights_ = l.lights;
    sort_by_power(fitted_lights_); // the progressive frame's first slices carry most of the light
    fitted_rotation_ = fitted_rotation;
    unrotated_map_ = l.environment;
    scene_.lights_description = l.lights_description;
    show_rotated_lights(); // preset lights (fitted at 0) turn by the rotation shown as well
}

void Editor::set_environment_rotation(float deg) {
    if (!(std::abs(deg) <= 360.0f)) throw InputError("environment rotation must be within -360 .. 360 degrees");
    if (deg == rotation_deg_) return;
    rotation_deg_ = deg;
    show_rotated_lights();
}

// The fitted lights turned from the rotation they were fitted at to the one shown (an exact change of
// frame of the same fit), the background and the map's rotation with them.
void Editor::show_rotated_lights() {
    scene_.lights = fitted_lights_;
    float delta = rotation_deg_ - fitted_rotation_;
    if (delta != 0.0f)
        for (SrbfLight& light : scene_.lights) light.xi = rotate_about_y(light.xi, delta);
    if (unrotated_map_) {
        auto rotated = std::make_shared<EnvironmentMap>(*unrotated_map_);
        rotated->rotation_deg = rotation_deg_;
        scene_.environment = rotated;
    } else {
        scene_.environment.reset();
    }
    renderer_.set_lights(scene_.lights);
    renderer_.set_environment(environment_background(scene_));
    ++light_version_;
    error_reference_version_ = -1;
    if (shadows_.enabled) restart_shadows();
    mark_dirty();
}

void Editor::load_hair(const nlohmann::json& hair) {
    nlohmann::json h = hair;
    if (h.is_object() && h.contains("file") && h["file"].is_string())
        h["file"] = absolute(h["file"].get<std::string>());
    nlohmann::json j = json_now();
    j["hair"] = h;
    Scene s = build_hair_part(j, base_dir_);
    replace_hair(std::move(s), h);
    json_ = j;
}

void Editor::replace_hair(Scene&& h, const nlohmann::json& hair_json) {
    if (stroke_) end_stroke();
    for (const std::string& w : h.warnings) note("warning: " + w);
    renderer_.set_hair(h.hair); // checks nothing the build did not: the strand set is finalised
    renderer_.set_head(h.head);
    scene_.hair = std::move(h.hair);
    scene_.head = std::move(h.head);
    scene_.head_description = h.head_description;
    scene_.hair_description = h.hair_description;
    scene_.hair_gradient = std::move(h.hair_gradient);
    scene_.paint = std::move(h.paint);
    json_["hair"] = hair_json;
    live_.modifiers = std::make_shared<const std::vector<glm::vec4>>(scene_.hair.modifiers);
    uploaded_modifiers_ = live_.modifiers;
    live_.paint = initial_paint(scene_.paint, scene_.hair.points.size());
    uploaded_paint_ = live_.paint; // set_hair uploaded hair.point_modifiers, the gradient times this
    committed_ = live_;
    if (history_.undo_count() + history_.redo_count() > 0)
        note("new hair: the undo history was cleared (its strokes were on the old strands)");
    history_.clear();
    shadow_uploaded_ = false; // the old hair's shadows: unshadowed until the new ones are computed
    frame_hair();
    if (shadows_.enabled) restart_shadows();
    mark_dirty();
}

// ---- self-shadowing

void Editor::set_shadows(bool on) {
    if (on == shadows_.enabled) return;
    shadows_.enabled = on;
    if (!on && view_ == DebugView::Transmittance) view_ = DebugView::Shaded;
    if (on) restart_shadows();
    mark_dirty();
}

void Editor::set_shadow_extinction(float sigma) {
    check_setting(shadow_settings_spec(), "extinction", "shadows", sigma);
    if (sigma == shadows_.extinction) return;
    shadows_.extinction = sigma;
    if (shadows_.enabled) restart_shadows();
    mark_dirty();
}

bool Editor::shadows_in_use() const {
    return shadows_.enabled && shadow_uploaded_ && shadow_lights_ == scene_.lights.size();
}

void Editor::restart_shadows() {
    if (shadow_job_) { // the running one finishes first
        shadow_restart_ = true;
        return;
    }
    std::shared_ptr<SelfShadowing> state = shadowing_ ? shadowing_ : std::make_shared<SelfShadowing>();
    shadowing_.reset();
    StrandSet hair = scene_.hair;
    HeadMesh head = scene_.head;
    std::vector<SrbfLight> lights = scene_.lights;
    ShadowOptions options = shadows_;
    shadow_job_ = std::make_unique<BackgroundJob<std::shared_ptr<SelfShadowing>>>(
        "self-shadowing", [state, hair = std::move(hair), head = std::move(head), lights = std::move(lights),
                           options](JobProgress& progress) {
            state->update(
                hair, lights, options, [&](const std::string& stage, float f) { progress.report(stage, f); }, &head);
            return state;
        });
}

bool Editor::busy() const { return light_job_ || shadow_job_ || pending_lights_ || shadow_restart_; }

std::vector<Editor::JobLine> Editor::job_lines() const {
    std::vector<JobLine> lines;
    if (light_job_)
        lines.push_back(
            {light_job_->what() + ": " + light_job_->progress().stage(), light_job_->progress().fraction()});
    if (shadow_job_)
        lines.push_back(
            {shadow_job_->what() + ": " + shadow_job_->progress().stage(), shadow_job_->progress().fraction()});
    return lines;
}

void Editor::poll_jobs() {
    if (light_job_ && light_job_->done()) {
        std::optional<LightResult> r = light_job_->take_result();
        std::string error = r ? "" : light_job_->error();
        std::string what = light_job_->what();
        light_job_.reset();
        if (r) {
            try {
                apply_lights(std::move(r->lights), r->rotation_deg);
                json_["lights"] = r->lights_json; // only now: a failed fit leaves the scene's lights as they were
                note(what + ": done (" + scene_.lights_description + ")");
            } catch (const std::exception& e) {
                note(what + " failed: " + e.what() + "; the old lights stay");
            }
        } else {
            note(what + " failed: " + error + "; the old lights stay");
        }
        if (pending_lights_) {
            nlohmann::json next = *pending_lights_;
            pending_lights_.reset();
            start_lights(next);
        }
    }
    if (shadow_job_ && shadow_job_->done()) {
        std::optional<std::shared_ptr<SelfShadowing>> r = shadow_job_->take_result();
        std::string error = r ? "" : shadow_job_->error();
        shadow_job_.reset();
        if (r && *r) {
            shadowing_ = *r;
            try {
                renderer_.set_shadowing(&shadowing_->volume(), &shadowing_->grid(), shadows_.extinction);
                shadow_uploaded_ = true;
                shadow_lights_ = size_t(shadowing_->grid().lights);
            } catch (const std::exception& e) {
                note(std::string("self-shadowing cannot be used: ") + e.what());
                shadow_uploaded_ = false;
                shadows_.enabled = false;
            }
            mark_dirty(false);
        } else {
            note("self-shadowing failed: " + error);
            shadows_.enabled = false;
            mark_dirty(false);
        }
        if (shadow_restart_) {
            shadow_restart_ = false;
            if (shadows_.enabled) restart_shadows();
        }
    }
}

} // namespace hairshade
