// Orbit, zoom, pan and framing on the engine's Camera.
#include "orbit_controls.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hairshade {

namespace {

// An eye given explicitly (camera.eye) becomes the equivalent orbit about the target.
void to_orbit(Camera& c) {
    if (!c.eye) return;
    glm::vec3 d = *c.eye - c.target;
    float length = glm::length(d);
    if (length > 0.0f) {
        c.distance = length;
        c.pitch_deg = glm::degrees(std::asin(std::clamp(d.y / length, -1.0f, 1.0f)));
        c.yaw_deg = glm::degrees(std::atan2(d.x, d.z));
    }
    c.eye.reset();
}

} // namespace

void orbit_camera(Camera& c, float yaw_deg, float pitch_deg) {
    to_orbit(c);
    c.yaw_deg = std::fmod(c.yaw_deg + yaw_deg, 360.0f);
    c.pitch_deg = std::clamp(c.pitch_deg + pitch_deg, -89.0f, 89.0f);
}

void zoom_camera(Camera& c, float factor) {
    to_orbit(c);
    factor = std::clamp(factor, 0.05f, 20.0f);
    if (c.orthographic) {
        c.ortho_height *= factor;
        return;
    }
    // the planes keep their distances from the target
    float before = c.distance;
    c.distance = std::max(before * factor, 1e-3f);
    float shift = c.distance - before;
    c.far_plane = std::max(c.far_plane + shift, 1e-2f);
    c.near_plane = std::max(c.near_plane + shift, 1e-3f * c.distance);
}

void pan_camera(Camera& c, float dx_px, float dy_px, float viewport_height) {
    to_orbit(c);
    c = panned_by_pixels(c, glm::vec2(-dx_px, dy_px), viewport_height); // the view follows the drag
}

void frame_camera_on(Camera& c, const Bounds& b, float aspect) {
    to_orbit(c);
    frame_bounds(c, b, aspect);
}

} // namespace hairshade
