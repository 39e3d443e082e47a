// Scene to renderer uploads.
#include "scene/scene_upload.h"

#include "glsl_mirror.h"

namespace hairshade {

Image environment_background(const Scene& scene, int max_width) {
    if (!scene.environment)
        return equirect_image([&](const glm::vec3& w) { return srbf_radiance(scene.lights, w); }, 512, 256);
    // the background needs no more than this: a larger map (16384 x 8192 is 1.6 GB as RGB32F) is box-filtered down
    // first, which also keeps its texture within every GL's size limit and llvmpipe's memory
    const bool large = scene.environment->radiance.width > max_width;
    const EnvironmentMap reduced = large ? downsample(*scene.environment, max_width & ~1) : EnvironmentMap{};
    const EnvironmentMap& map = large ? reduced : *scene.environment;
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
