// The light storage buffers: the SRBF lights (xu) and the environment's directions (reference), with
// their counts and luminance power (the transmittance view's normalisation).
#pragma once
#include <cstddef>
#include <vector>

#include "gpu/gl_objects.h"
#include "image/env_sampling.h"
#include "srbf/srbf_lights.h"

namespace hairshade {

class LightBuffers {
public:
    LightBuffers(); // empty buffers, every binding valid before the first upload

    void set_lights(const std::vector<SrbfLight>& lights);
    void set_directions(const std::vector<EnvDirection>& directions);

    size_t light_count() const { return light_count_; }
    size_t direction_count() const { return direction_count_; }
    double light_power() const { return light_power_; } // sum of luminance x SRBF integral
    double direction_power() const { return direction_power_; }
    GLuint lights() const { return lights_.get(); }
    GLuint directions() const { return directions_.get(); }

private:
    GlBuffer lights_, directions_;
    size_t light_count_ = 0, direction_count_ = 0;
    double light_power_ = 0.0, direction_power_ = 0.0;
};

} // namespace hairshade
