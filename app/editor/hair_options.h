// The hair panel's seating (hair.up_axis .. hair.thickness), child-strand (hair.children.*) and variation controls, to and from the scene's hair JSON.
#pragma once
#include <cstdint>

#include <nlohmann/json.hpp>

namespace hairshade {

struct HairOptions {
    // seating, for hair files
    int up_axis = 0;   // 0: y, 1: z
    int placement = 0; // 0: auto, 1: none
    float rotation_deg[3] = {0.0f, 0.0f, 0.0f};
    float offset[3] = {0.0f, 0.0f, 0.0f};
    float scale = 1.0f;
    float thickness = 0.0f; // 0: the file's
    // children, for any hair
    int children = 0;
    float child_radius = 0.5f, jitter = 0.0f, clump = 0.0f, length_variation = 0.0f;
    int child_seed = 1;
    // per-strand variation (hair.variation.*), for any hair
    float variation_melanin = 0.0f, variation_beta_R = 0.0f;
    int variation_seed = 1;
    // root-to-tip gradients (hair.gradient.*): the tip's factors, where they begin
    float gradient_melanin = 1.0f, gradient_beta_R = 1.0f, gradient_start = 0.0f;
};

// The options a scene's hair JSON gives (defaults for keys it lacks or values of another type).
HairOptions hair_options_of(const nlohmann::json& hair);

// `hair` (a hair.file or hair.procedural object) with the options' keys: the seating keys only for a file
// and only where they differ from the defaults, hair.children only with a count, hair.variation only with an amount, hair.gradient only with a factor other than 1; keys the options do not
// hold (hair.radius, a file's hair.scale when unchanged) are kept.
nlohmann::json with_hair_options(nlohmann::json hair, const HairOptions& o);

} // namespace hairshade
