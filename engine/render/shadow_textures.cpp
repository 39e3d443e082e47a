// ShadowTextures: the pyramid as glsl/hs_density_gl.glsl expects it, the grid as hs_light_transmittance reads it.
#include "render/shadow_textures.h"

#include <algorithm>
#include <string>
#include <vector>

#include "gpu/gl_textures.h"
#include "input_error.h"

namespace hairshade {

namespace {

Sampling density_sampling(GLint min_filter) {
    Sampling s;
    s.min_filter = min_filter;
    s.wrap_s = s.wrap_t = s.wrap_r = GL_CLAMP_TO_BORDER;
    return s;
}

} // namespace

GlTexture density_texture(const DensityVolume& volume) {
    std::vector<glm::ivec3> dims;
    std::vector<PixelData> levels;
    for (int l = 0; l < volume.level_count(); ++l) {
        dims.push_back(volume.level_dims(l));
        levels.push_back({GL_RED, GL_FLOAT, volume.levels[size_t(l)].data()});
    }
    return texture_3d_mipmapped(GL_R32F, dims, levels, density_sampling(GL_LINEAR_MIPMAP_LINEAR));
}

void ShadowTextures::clear() {
    const float zero = 0.0f, one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    density = texture_3d(GL_R32F, glm::ivec3(1), {GL_RED, GL_FLOAT, &zero}, density_sampling(GL_LINEAR));
    transmittance = texture_3d(GL_RGBA16F, glm::ivec3(1), {GL_RGBA, GL_FLOAT, one});
    has_shadowing_ = false;
    lights_ = 0;
}

void ShadowTextures::set(const DensityVolume& volume, const TransmittanceGrid& grid, float extinction) {
    GLint max_3d = 0;
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_3d);
    int blocks = std::max(1, (grid.lights + 3) / 4);
    glm::ivec3 stacked(grid.dims.x, grid.dims.y, grid.dims.z * blocks);
    if (std::max({volume.dims.x, volume.dims.y, volume.dims.z, stacked.x, stacked.y, stacked.z}) > max_3d)
        throw InputError("self-shadowing needs 3D textures of " + std::to_string(std::max(stacked.z, volume.dims.x)) +
                         " texels a side, more than this GL's GL_MAX_3D_TEXTURE_SIZE (" + std::to_string(max_3d) +
                         "): use fewer lights or a coarser shadows.resolution");
    density = density_texture(volume);
    // the transmittance: four lights a texel, light j in z block j / 4 (1 past the last light)
    std::vector<float> texels(size_t(stacked.x) * stacked.y * stacked.z * 4, 1.0f);
    for (int b = 0; b < blocks; ++b)
        for (int z = 0; z < grid.dims.z; ++z)
            for (int y = 0; y < grid.dims.y; ++y)
                for (int x = 0; x < grid.dims.x; ++x)
                    for (int c = 0; c < 4 && 4 * b + c < grid.lights; ++c)
                        texels[((size_t(b * grid.dims.z + z) * stacked.y + y) * stacked.x + x) * 4 + c] =
                            grid.at(x, y, z, 4 * b + c);
    transmittance = texture_3d(GL_RGBA16F, stacked, {GL_RGBA, GL_FLOAT, texels.data()});
    density_origin_ = volume.origin, density_voxel_ = volume.voxel, extinction_ = extinction;
    grid_origin_ = grid.origin, grid_dims_ = glm::vec3(grid.dims), grid_voxel_ = grid.voxel, grid_blocks_ = blocks;
    lights_ = size_t(grid.lights);
    has_shadowing_ = true;
}

void ShadowTextures::set_uniforms(GlProgram& p) const {
    p.set("u_density_origin", density_origin_);
    p.set("u_density_voxel", density_voxel_);
    p.set("u_extinction", extinction_);
    p.set("u_grid_origin", grid_origin_);
    p.set("u_grid_dims", grid_dims_);
    p.set("u_grid_voxel", grid_voxel_);
    p.set("u_grid_blocks", grid_blocks_);
}

} // namespace hairshade
