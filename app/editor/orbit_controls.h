// Viewport camera moves: orbit about the target, zoom toward it, pan across the view, and framing the hair.
#pragma once
#include "hair/strands.h"
#include "render/camera.h"

namespace hairshade {

// Turns the orbit by yaw and pitch degrees (pitch kept within +-89). An explicit eye becomes an orbit first.
void orbit_camera(Camera& c, float yaw_deg, float pitch_deg);
// Scales the distance (perspective) or the height seen (orthographic) by `factor` (> 1 moves away),
// keeping the near and far planes around the target.
void zoom_camera(Camera& c, float factor);
// Moves the target (and the eye with it) by dx, dy pixels of a viewport `viewport_height` pixels high,
// so that what is under the cursor at the target's depth follows it.
void pan_camera(Camera& c, float dx_px, float dy_px, float viewport_height);
// frame_bounds, keeping yaw and pitch.
void frame_camera_on(Camera& c, const Bounds& b, float aspect);

} // namespace hairshade
