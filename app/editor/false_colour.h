// The error view: the method's image (xu's, table's, a baseline's) against the reference's, per pixel relative difference in false colour.
#pragma once
#include "image/image.h"

namespace hairshade {

struct ErrorView {
    Image colours; // display RGB in [0, 1]: the colour ramp over the hair, dark grey where neither image has hair
    double hair_l1 = 0.0; // relative L1 of the method against the reference over the hair pixels
    double worst = 0.0;   // the largest per-pixel relative difference
    size_t hair_pixels = 0;
};

// Both linear RGB, the same size, rendered without background (a pixel that is black in both is not hair).
// A pixel's error is |Y_xu - Y_ref| / max(Y_ref, floor), Y the luminance and floor 5% of the mean Y_ref over
// the hair (so that nearly black pixels do not dominate); `full_scale` (e.g. 0.2) is the top of the ramp.
// Throws std::invalid_argument when the shapes differ.
ErrorView error_view(const Image& xu, const Image& reference, float full_scale);

// The ramp: t in [0, 1] -> blue, cyan, green, yellow, red.
void false_colour(float t, float rgb[3]);

} // namespace hairshade
