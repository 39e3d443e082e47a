// Camera matrices, framing of a hair's bounds, and the camera keys' table.
#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hairshade {

glm::vec3 Camera::eye_position() const {
    if (eye) return *eye;
    float yaw = glm::radians(yaw_deg), pitch = glm::radians(pitch_deg);
    return target +
           distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

glm::vec3 Camera::forward() const { return glm::normalize(target - eye_position()); }

glm::mat4 Camera::view() const {
    glm::vec3 f = forward();
    glm::vec3 up = std::abs(f.y) > 0.999f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    return glm::lookAt(eye_position(), target, up);
}

glm::mat4 Camera::projection(float aspect) const {
    if (orthographic) {
        float h = 0.5f * ortho_height, w = h * aspect;
        return glm::ortho(-w, w, -h, h, near_plane, far_plane);
    }
    return glm::perspective(glm::radians(fov_deg), aspect, near_plane, far_plane);
}

float view_height_at(const Camera& c, float depth) {
    return c.orthographic ? c.ortho_height : 2.0f * depth * std::tan(0.5f * glm::radians(c.fov_deg));
}

Camera panned_by_pixels(const Camera& c, glm::vec2 pixels, float image_height) {
    glm::mat3 rotation = glm::transpose(glm::mat3(c.view())); // the camera's axes in world coordinates
    glm::vec3 right = rotation[0], up = rotation[1];
    float world_per_px = view_height_at(c, glm::length(c.target - c.eye_position())) / std::max(image_height, 1.0f);
    glm::vec3 d = world_per_px * (pixels.x * right + pixels.y * up);
    Camera out = c;
    out.target += d;
    if (out.eye) *out.eye += d;
    return out;
}

const std::vector<SettingSpec<Camera>>& camera_settings_spec() {
    using C = Camera;
    static const std::vector<SettingSpec<C>> specs = {
        {"yaw_deg", &C::yaw_deg, any_value(), "deg", "orbit: about +y; 0 looks along -z from +z"},
        {"pitch_deg", &C::pitch_deg, closed(-89, 89), "deg", "orbit: up from the horizontal"},
        {"distance", &C::distance, above(0), "world units",
         "orbit: eye to target (without distance, eye and ortho_height the camera frames the hair)"},
        {"target", &C::target, any_value(), "world units", "the point looked at (framing sets it)"},
        {"eye", optional_vec3_field<&C::eye>(), any_value(), "world units",
         "look from here at target instead of the orbit"},
        {"fov_deg", &C::fov_deg, open(1, 170), "deg", "vertical field of view (perspective)"},
        {"orthographic", &C::orthographic, any_value(), "", "an orthographic projection instead of perspective"},
        {"ortho_height", &C::ortho_height, above(0), "world units", "orthographic: the height the image spans"},
    };
    return specs;
}

void validate(const Camera& c) { check_ranges(c, camera_settings_spec(), "camera"); }

void frame_bounds(Camera& c, const Bounds& b, float aspect) {
    c.target = b.center();
    c.eye.reset();
    // the box's corners in the camera's axes (right, up, towards the eye) about the target
    c.distance = 1.0f;
    glm::mat3 rotation = glm::mat3(c.view());
    float half_y = std::tan(0.5f * glm::radians(c.fov_deg)), half_x = half_y * aspect;
    float need = 0.0f, extent_x = 1e-3f, extent_y = 1e-3f, depth = 0.0f;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
        glm::vec3 q = rotation * (corner - c.target);
        // perspective: the corner fits when |q.x| <= (d - q.z) tan(half fov)
        need = std::max(need, q.z + std::max(std::abs(q.x) / half_x, std::abs(q.y) / half_y));
        extent_x = std::max(extent_x, std::abs(q.x));
        extent_y = std::max(extent_y, std::abs(q.y));
        depth = std::max(depth, std::abs(q.z));
    }
    const float margin = 1.06f;
    float r = std::max(b.radius(), 1e-3f);
    c.distance = c.orthographic ? depth + 2.0f * r : margin * need;
    c.ortho_height = margin * 2.0f * std::max(extent_y, extent_x / aspect);
    c.near_plane = std::max(c.distance - 1.5f * r, 1e-3f * c.distance);
    c.far_plane = c.distance + 1.5f * r;
}

} // namespace hairshade
