// Script actions applied to the editor, in order, one a frame.
#include "script_runner.h"

#include <cstdio>
#include <fstream>

#include <unistd.h>

#include "gpu/gl_objects.h"
#include "input_error.h"

namespace hairshade {

namespace {

int lobe_index(const std::string& name) { return name == "R" ? 0 : name == "TT" ? 1 : 2; }

int steps(const nlohmann::json& v) { return v.is_boolean() ? 1 : v.get<int>(); }

// The process's resident memory (kB, from /proc/self/statm; 0 where it cannot be read).
long resident_kb() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    if (!(statm >> size >> resident)) return 0;
    return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

} // namespace

bool ScriptRunner::finished(const Editor& editor) const {
    return next_ >= script_.actions.size() && wait_frames_ <= 0 && std::chrono::steady_clock::now() >= wait_until_ &&
           !editor.busy() && !editor.needs_render();
}

void ScriptRunner::step(Editor& editor, LoopRequests& loop, const ProgressFn& progress) {
    if (wait_frames_ > 0) {
        --wait_frames_;
        return;
    }
    if (std::chrono::steady_clock::now() < wait_until_) return;
    if (next_ >= script_.actions.size() || editor.busy() || editor.needs_render()) return;
    const ScriptAction& a = script_.actions[next_++];
    std::printf("script: %s %s\n", a.describe().c_str(), a.spec.dump().c_str());
    std::fflush(stdout);
    try {
        run(a, editor, loop, progress);
    } catch (const RenderCancelled&) {
        throw InputError("script " + script_.path + ", " + a.describe() + ": the render was cancelled");
    } catch (const std::exception& e) {
        throw InputError("script " + script_.path + ", " + a.describe() + ": " + e.what());
    }
}

void ScriptRunner::run(const ScriptAction& a, Editor& editor, LoopRequests& loop, const ProgressFn& progress) {
    const nlohmann::json& s = a.spec;
    const nlohmann::json& v = s[a.name];
    const std::string& n = a.name;
    if (n == "set") {
        editor.set(v.get<std::string>());
    } else if (n == "orbit") {
        editor.orbit(v[0].get<float>(), v[1].get<float>());
    } else if (n == "zoom") {
        editor.zoom(v.get<float>());
    } else if (n == "pan") {
        editor.pan(v[0].get<float>(), v[1].get<float>());
    } else if (n == "frame") {
        if (v.get<bool>()) editor.frame_hair();
    } else if (n == "shadows") {
        editor.set_shadows(v.get<bool>());
    } else if (n == "view") {
        editor.set_view(parse_debug_view(v.get<std::string>()));
    } else if (n == "method") {
        editor.set_method(parse_method(v.get<std::string>()));
    } else if (n == "lobe") {
        Appearance ap = editor.appearance();
        int k = lobe_index(v.get<std::string>());
        if (s.contains("on")) ap.lobe_on[size_t(k)] = s["on"].get<bool>();
        if (s.contains("gain")) ap.lobe_gains[k] = s["gain"].get<float>();
        editor.edit_appearance(ap);
        editor.commit_edit();
    } else if (n == "exposure") {
        Appearance ap = editor.appearance();
        ap.exposure = v.get<float>();
        editor.edit_appearance(ap);
        editor.commit_edit();
    } else if (n == "melanin") {
        glm::vec3 dye(0.0f);
        if (s.contains("dye")) dye = {s["dye"][0].get<float>(), s["dye"][1].get<float>(), s["dye"][2].get<float>()};
        editor.set_melanin({v[0].get<double>(), v[1].get<double>()}, dye);
        editor.commit_edit();
    } else if (n == "lights") {
        editor.request_light_count(v.get<int>());
    } else if (n == "env") {
        editor.set_environment_map(script_.resolve(v.get<std::string>()));
    } else if (n == "env_rotation") {
        editor.set_environment_rotation(v.get<float>());
    } else if (n == "hair") {
        std::string h = v.get<std::string>();
        const std::string prefix = "procedural:";
        if (h.rfind(prefix, 0) == 0) {
            nlohmann::json current = editor.hair_json();
            nlohmann::json procedural = current.value("procedural", nlohmann::json::object());
            procedural["style"] = h.substr(prefix.size());
            editor.load_hair({{"procedural", procedural}});
        } else {
            editor.load_hair({{"file", script_.resolve(h)}});
        }
    } else if (n == "paint") {
        Brush b = editor.brush;
        if (s.contains("radius")) b.radius_px = s["radius"].get<float>();
        b.paint_colour = s.contains("sigma_a_scale");
        b.paint_highlight = s.contains("beta_R_scale");
        if (b.paint_colour)
            b.sigma_a_scale = {s["sigma_a_scale"][0].get<float>(), s["sigma_a_scale"][1].get<float>(),
                               s["sigma_a_scale"][2].get<float>()};
        if (b.paint_highlight) b.beta_R_scale = s["beta_R_scale"].get<float>();
        b.strength = s.value("strength", 1.0f);
        b.falloff = s.value("falloff", b.falloff);
        b.erase = s.value("erase", false);
        if (s.contains("mask")) b.mask_from = s["mask"][0].get<float>(), b.mask_to = s["mask"][1].get<float>();
        std::vector<glm::vec2> points;
        for (const nlohmann::json& p : v) points.emplace_back(p[0].get<float>(), p[1].get<float>());
        size_t painted = editor.paint_stroke(points, b);
        std::printf("script: painted %zu point%s\n", painted, painted == 1 ? "" : "s");
    } else if (n == "undo") {
        for (int i = 0; i < steps(v); ++i)
            if (!editor.undo()) throw InputError("nothing (more) to undo");
    } else if (n == "redo") {
        for (int i = 0; i < steps(v); ++i)
            if (!editor.redo()) throw InputError("nothing (more) to redo");
    } else if (n == "save_preset") {
        editor.save_preset(script_.resolve(v.get<std::string>()));
    } else if (n == "load_preset") {
        editor.load_preset(script_.resolve(v.get<std::string>()));
    } else if (n == "screenshot") {
        int w = editor.viewport().width, h = editor.viewport().height;
        if (s.contains("size")) w = s["size"][0].get<int>(), h = s["size"][1].get<int>();
        editor.screenshot(script_.resolve(v.get<std::string>()), w, h, progress);
    } else if (n == "window_screenshot") {
        loop.window_screenshot = script_.resolve(v.get<std::string>());
    } else if (n == "budget") {
        budget_.run_to_end(editor, v.get<double>()); // every probe render within this action
        std::printf("script: %s\n", budget_.line().c_str());
    } else if (n == "wait") {
        wait_frames_ = v.get<long>();
    } else if (n == "wait_ms") {
        wait_until_ = std::chrono::steady_clock::now() + std::chrono::milliseconds(v.get<long>());
    } else if (n == "panel") {
        loop.show_panel = v.get<bool>();
    } else if (n == "resize") {
        loop.window_size = std::make_pair(v.at(0).get<int>(), v.at(1).get<int>());
    } else if (n == "paint_mode") {
        editor.paint_mode = v.get<bool>(); // the brush circle, at the last dab while the mouse is elsewhere
    } else if (n == "viewport_scale") {
        editor.set_viewport_scale(v.get<float>());
    } else if (n == "refinement") {
        if (v == "auto") {
            editor.force_refinement(std::nullopt, 0);
        } else {
            RefinementOptions o;
            o.items_per_step = v.value("items_per_step", 0);
            o.bands = v.value("bands", 1);
            editor.force_refinement(o, v.value("steps_per_frame", 0));
        }
    } else if (n == "report") {
        const FrameReport& f = editor.last_frame();
        std::printf("report %s: %s\n", v.get<std::string>().c_str(), editor.status_line().c_str());
        const Camera& c = editor.camera();
        std::printf("report %s: frame_ms=%.1f gpu_timed=%d wall_ms=%.1f first_frame_ms=%.1f refined_ms=%.1f "
                    "ui_frame_max_ms=%.1f ui_frame_after_first_max_ms=%.1f refine_frames=%d table_parts=%d "
                    "shading_passes=%d visibility_ran=%d width=%d "
                    "height=%d yaw_deg=%.2f "
                    "pitch_deg=%.2f distance=%.3f undo=%zu redo=%zu\n",
                    v.get<std::string>().c_str(), f.frame_ms(), f.stats.gpu_timed ? 1 : 0, f.stats.wall_ms,
                    f.first_frame_ms, f.refined_ms, f.ui_frame_max_ms, f.ui_frame_after_first_max_ms, f.refine_frames,
                    f.table_parts, f.stats.shading_passes, f.stats.visibility_ran ? 1 : 0, f.width, f.height, c.yaw_deg,
                    c.pitch_deg, c.distance, editor.undo_count(), editor.redo_count());
        std::printf("report %s: rss_kb=%ld gl_objects=%ld\n", v.get<std::string>().c_str(), resident_kb(),
                    gl_live_objects.load());
        std::fflush(stdout);
    } else {
        throw InputError("unknown action");
    }
}

} // namespace hairshade
