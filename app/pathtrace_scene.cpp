// A scene path traced: scene -> its map (or the lights' sum) as the light -> Embree path tracer -> linear and display images.
#include "pathtrace_scene.h"

#include <memory>

#include <glm/gtc/matrix_inverse.hpp>

#include "image/env_sampling.h"
#include "render/cpu_shading.h"
#include "scene/scene_upload.h"

namespace hairshade {

bool wants_pathtrace(const nlohmann::json& scene) {
    auto r = scene.find("render");
    if (r == scene.end() || !r->is_object()) return false;
    auto m = r->find("method");
    return m != r->end() && m->is_string() && m->get<std::string>() == "pathtrace";
}

PathTraceFrame path_trace_scene(nlohmann::json j, const std::string& base_dir, PathTraceSettings pt,
                                const ProgressFn& fit_progress, const ProgressFn& progress,
                                const StrandSet* hair_arrays) {
    // the path tracer lights by the map itself, so a fitted scene needs no more than one SRBF (fast, cached)
    j["render"].erase("method");
    nlohmann::json& lights = j["lights"];
    if (lights.is_object() && lights.contains("env")) lights["count"] = 1;
    PathTraceFrame f;
    f.scene = build_scene(j, base_dir, fit_progress, {}, hair_arrays);
    const Scene& scene = f.scene;
    const RenderSettings& rs = scene.render;
    pt.width = rs.width, pt.height = rs.height;
    pt.occlusion = scene.shadows.enabled;
    pt.background = rs.background;
    pt.lobe_gains = scattering_gains(rs); // halved when shading.energy_conserving
    validate(pt);
    f.settings = pt;

    // the light: the map the lights were fitted to, else the lights' own sum (as the raster's background)
    std::unique_ptr<EnvironmentLight> light;
    const Image background = environment_background(scene); // exactly what the raster's background shows
    if (scene.environment) {
        light.reset(new EnvironmentLight(scene.environment->radiance, scene.environment->rotation_deg, background));
        f.light_text = scene.environment->source + " (" + std::to_string(scene.environment->radiance.width) + "x" +
                       std::to_string(scene.environment->radiance.height) + ", every texel)";
    } else {
        light.reset(new EnvironmentLight(
            equirect_image([&](const glm::vec3& w) { return srbf_radiance(scene.lights, w); }, 1024, 512), 0.0f,
            background));
        f.light_text = scene.lights_description + " as a 1024x512 map";
    }
    PathTraceCamera cam;
    cam.inverse_view_projection =
        glm::inverse(scene.camera.projection(float(rs.width) / float(rs.height)) * scene.camera.view());

    f.result = path_trace(scene.hair, scene.head, scene.params, *light, cam, pt, rs.width_scale, progress);
    const Image& r = f.result.image;
    f.display = Image(r.width, r.height, 3);
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) {
            glm::vec3 c(r.at(x, y, 0), r.at(x, y, 1), r.at(x, y, 2));
            glm::vec3 d = display_encode_cpu(c, rs.exposure, int(rs.tone_curve));
            for (int k = 0; k < 3; ++k) f.display.at(x, y, k) = d[k];
        }
    return f;
}

} // namespace hairshade
