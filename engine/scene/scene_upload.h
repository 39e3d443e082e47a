// Hands a built scene to the renderer: hair, head, lights, parameters, the background and the reference's directions.
#pragma once
#include "render/hair_renderer.h"
#include "scene/scene.h"

namespace hairshade {

// The environment is the scene's map when its lights were fitted to one (rotated as the scene says),
// else the sum of its SRBF lights. The reference's directions are uploaded only when the scene's
// method is the reference.
void upload_scene(HairRenderer& renderer, const Scene& scene);

// The reference's directions for the scene: the map's cube-map texels when the lights were fitted to one,
// else those of the lights' sum.
std::vector<EnvDirection> reference_directions(const Scene& scene, int count);

// The widest background image uploaded: a wider map is box-filtered to this width for the background (its lights
// and the reference's directions still come from the full map).
constexpr int kMaxBackgroundWidth = 4096;

// The background image: the map (rotation baked in; at most max_width wide) or the lights' sum,
// latitude-longitude.
Image environment_background(const Scene& scene, int max_width = kMaxBackgroundWidth);

} // namespace hairshade
