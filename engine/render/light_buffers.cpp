// LightBuffers: the std430 records of gpu_layout.h and the power sums.
#include "render/light_buffers.h"

#include "glsl_mirror.h"
#include "gpu/gl_buffers.h"
#include "render/gpu_layout.h"

namespace hairshade {

LightBuffers::LightBuffers() {
    upload_ssbo(lights_, std::vector<gpu::Light>{});
    upload_ssbo(directions_, std::vector<gpu::Direction>{});
}

void LightBuffers::set_lights(const std::vector<SrbfLight>& lights) {
    std::vector<gpu::Light> data;
    for (const SrbfLight& l : lights) data.push_back({glm::vec4(l.xi, l.lambda), glm::vec4(l.L, 0.0f)});
    upload_ssbo(lights_, data);
    light_count_ = lights.size();
    light_power_ = 0.0;
    for (const SrbfLight& l : lights)
        light_power_ += double(sl::hs_luminance(l.L)) * double(sl::hs_srbf_integral(l.lambda));
}

void LightBuffers::set_directions(const std::vector<EnvDirection>& directions) {
    std::vector<gpu::Direction> data;
    for (const EnvDirection& d : directions)
        data.push_back({glm::vec4(d.direction, 0.0f), glm::vec4(d.radiance_solid_angle, 0.0f)});
    upload_ssbo(directions_, data);
    direction_count_ = directions.size();
    direction_power_ = 0.0;
    for (const EnvDirection& d : directions) direction_power_ += double(sl::hs_luminance(d.radiance_solid_angle));
}

} // namespace hairshade
