// Scene to renderer uploads.
#include "scene/scene_upload.h"

#include "glsl_mirror.h"

namespace hairshade {

Image environment_background(const Scene& scene) {
    if (!scene.environment)
        return equirect_image([&](const glm::vec3& w) { return srbf_radiance(scene.lights, w); }, 512, 256);
    const EnvironmentMap& map = *scene.environment;
    if (map.rotation_deg == 0.0f) return map.radiance;
    Image rotated(map.radiance.width, map.radiance.height, 3);
    for (int y = 0; y < rotated.height; ++y)
        for (int x = 0; x < rotated.width; ++x) {
            glm::vec2 uv((float(x) + 0.5f) / float(rotated.width), (float(y) + 0.5f) / float(rotated.height));
            glm::vec3 L = map.lookup(sl::hs_equirect_direction(uv));
            for (int c = 0; c < 3; ++c) rotated.at(x, y, c) = L[c];
        }
    return rotated;
}

void upload_scene(HairRenderer& renderer, const Scene& scene) {
    renderer.set_hair(scene.hair);
    renderer.set_head(scene.head);
    renderer.set_lights(scene.lights);
    renderer.set_params(scene.params);
    renderer.set_environment(environment_background(scene));
    if (scene.render.method == ShadingMethod::Reference)
        renderer.set_reference_directions(reference_directions(scene, scene.render.reference_directions));
}

std::vector<EnvDirection> reference_directions(const Scene& scene, int count) {
    if (scene.environment) return cube_directions(*scene.environment, count);
    return cube_directions([&](const glm::vec3& w) { return srbf_radiance(scene.lights, w); }, count);
}

} // namespace hairshade
