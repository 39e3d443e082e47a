// Self-shadowing on the GPU: the density pyramid (the reference's march) and the transmittance grid
// packed four lights a texel (xu), with the uniforms that place them; 1-texel stand-ins until set.
#pragma once
#include <cstddef>

#include <glm/vec3.hpp>

#include "gpu/gl_objects.h"
#include "gpu/gl_program.h"
#include "hair/density_volume.h"
#include "hair/transmittance.h"

namespace hairshade {

// The density pyramid as glsl/hs_density_gl.glsl expects it: every level as DensityVolume holds it,
// GL_TEXTURE_MAX_LEVEL the last, trilinear mipmapping, GL_CLAMP_TO_BORDER with border 0.
GlTexture density_texture(const DensityVolume& volume);

class ShadowTextures {
public:
    ShadowTextures() { clear(); }
    void clear();
    // Throws InputError when a texture would exceed GL_MAX_3D_TEXTURE_SIZE.
    void set(const DensityVolume& volume, const TransmittanceGrid& grid, float extinction);

    bool has_shadowing() const { return has_shadowing_; }
    size_t lights() const { return lights_; } // the lights the grid was computed for
    // u_density_*, u_extinction (glsl/hair_radiance.glsl, reference) and u_grid_* (xu).
    void set_uniforms(GlProgram& p) const;

    GlTexture density, transmittance;

private:
    bool has_shadowing_ = false;
    size_t lights_ = 0;
    glm::vec3 density_origin_{0.0f}, grid_origin_{0.0f}, grid_dims_{1.0f};
    float density_voxel_ = 1.0f, grid_voxel_ = 1.0f, extinction_ = 0.0f;
    int grid_blocks_ = 1;
};

} // namespace hairshade
