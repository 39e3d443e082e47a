// GLSL side of the density lookup declared in hs_transmittance.glsl: the pyramid as a mipmapped 3D texture.
#ifndef HS_DENSITY_GL_GLSL
#define HS_DENSITY_GL_GLSL
#include "hs_transmittance.glsl"
#include "hs_bindings.glsl"

// GL_TEXTURE_3D, GL_R32F (or GL_R16F), levels 0 .. DensityVolume::levels.size() - 1 uploaded as they are,
// GL_TEXTURE_MAX_LEVEL = levels.size() - 1, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR magnification,
// GL_CLAMP_TO_BORDER on s, t, r with border colour 0 (GL's default).
layout(binding = HS_UNIT_DENSITY) uniform sampler3D hs_density;

float hs_density_lod(vec3 uvw, float level) { return textureLod(hs_density, uvw, level).r; }

// The march's view of the bound texture, given where DensityVolume puts it (origin, voxel).
HsDensityGrid hs_density_grid(vec3 origin, float voxel) {
    HsDensityGrid g;
    g.origin = origin;
    g.dims = vec3(textureSize(hs_density, 0));
    g.voxel = voxel;
    g.max_level = float(textureQueryLevels(hs_density) - 1);
    return g;
}

#endif
