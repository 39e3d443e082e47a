// The camera: an orbit about a target (or an explicit eye), perspective or orthographic, and framing.
#pragma once
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "hair/strands.h"
#include "render/setting_spec.h"

namespace hairshade {

struct Camera {
    glm::vec3 target{0.0f};
    float yaw_deg = 0.0f;         // about +y; 0 looks along -z from +z
    float pitch_deg = 0.0f;       // up from the horizontal
    float distance = 50.0f;       // eye to target
    std::optional<glm::vec3> eye; // when set, look from here at target (overrides the orbit)
    float fov_deg = 30.0f;        // vertical, perspective
    bool orthographic = false;
    float ortho_height = 20.0f; // world units across the image's height
    float near_plane = 0.1f;
    float far_plane = 1000.0f;

    glm::vec3 eye_position() const;
    glm::vec3 forward() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
};

// The scene's camera keys (camera.*): every member but the near and far planes, which framing sets. A scene
// without distance, eye and ortho_height frames the hair (frame_bounds); target and eye are vec3s.
const std::vector<SettingSpec<Camera>>& camera_settings_spec();

// Throws InputError naming the first camera key out of its range ("camera.pitch_deg must be -89 .. 89 deg").
void validate(const Camera& c);

// Points the camera at the bounds' centre and sets distance (or ortho_height) so that the bounding
// sphere fits the view with a small margin, and near/far planes around it. Keeps yaw, pitch, fov.
void frame_bounds(Camera& c, const Bounds& b, float aspect);

// World units across the image's height at `depth` from the eye (the orthographic height, at any depth).
float view_height_at(const Camera& c, float depth);

// The camera moved sideways in its image plane by `pixels` (x right, y up) of an image `image_height` pixels high,
// measured at the target's depth (the editor's pan; the error budget's noise floor, by a fraction of a pixel).
Camera panned_by_pixels(const Camera& c, glm::vec2 pixels, float image_height);

} // namespace hairshade
