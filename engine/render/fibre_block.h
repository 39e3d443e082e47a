// The fibre parameters as one std140 uniform block (HsFiberBlock at HS_BINDING_FIBER, glsl/hair_radiance.glsl).
#pragma once
#include "gpu/gl_objects.h"
#include "scattering/fiber_params.h"

namespace hairshade {

class FibreBlock {
public:
    FibreBlock() { set(FiberParams{}); }
    // Validates (scattering/fiber_params.h) and uploads p in the shader's units (radians, float).
    void set(const FiberParams& p);
    GLuint buffer() const { return buffer_.get(); }

private:
    GlBuffer buffer_;
};

} // namespace hairshade
