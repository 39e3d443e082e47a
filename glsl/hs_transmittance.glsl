// Optical depth through the hair density volume by a cone march over its mip pyramid, and T = exp(-sigma tau).
#ifndef HS_TRANSMITTANCE_GLSL
#define HS_TRANSMITTANCE_GLSL
#include "hs_common.glsl"

// seed §2 (Ren et al. 2010, effective transmittance): the optical depth tau(x, w) = integral of the density
// (fibre projected area per unit volume, 1/length: expected fibres crossed) from x towards the light,
// T = exp(-sigma tau), and for an SRBF light the depth averaged over its lobe, whose footprint widens
// with the distance from x — here a cone traced through the volume's mip pyramid, each sample at the
// level whose voxel matches the cone's diameter.
//
// Units inside the march: level-0 voxels (the voxels are cubic, so this is world space scaled by
// 1/voxel and directions stay unit vectors); the density lookup takes texture coordinates.

// Steps per march by default: llvmpipe stops every loop of a shader invocation after 65,535 iterations
// in total, and the reference method marches once per environment direction.
const int HS_SHADOW_MAX_STEPS = 64;
const int HS_SHADOW_STEP_LIMIT = 1024; // hard bound of the loop, whatever max_steps asks
// Start of the march, level-0 voxels from the point: a fibre in the middle of its voxel sees on average
// half of that voxel's own depth, and the fibre's own splat (one voxel either side) is half skipped.
const float HS_SHADOW_OFFSET = 0.5f;
// The march stops once sigma tau exceeds ln(1e4): T is then below 1e-4, the error at most 1e-4.
const float HS_SHADOW_TAU_CUTOFF = 9.2103404f;
// Widest cone traced (60 degrees): wider lobes sample the coarsest levels at once anyway.
const float HS_SHADOW_MAX_CONE = 1.0471976f;

// The volume as the march sees it: the pyramid's texture (sampled through hs_density_lod), where it
// sits, its level-0 size and its last mip level.
struct HsDensityGrid {
    vec3 origin;     // world position of texture coordinate 0
    vec3 dims;       // level-0 voxels along x, y, z
    float voxel;     // level-0 voxel edge, world units
    float max_level; // number of mip levels - 1
};

// textureLod of the density pyramid (GL_LINEAR_MIPMAP_LINEAR, GL_CLAMP_TO_BORDER, border 0): a 3D
// texture in glsl/hs_density_gl.glsl, engine/hair/density_volume.cpp's sampler in the C++ mirror.
#ifndef __cplusplus
float hs_density_lod(vec3 uvw, float level);
#endif

// Cone half-angle of an SRBF light of bandwidth lambda. G = exp(2 (cos t - 1) / lambda^2)
// = exp(-4 sin^2(t/2) / lambda^2) ~ exp(-t^2 / lambda^2): a lobe whose angular standard deviation per
// axis is lambda / sqrt(2). A trilinear sample of the level whose voxel is D spreads over box(D) * tent(D),
// variance D^2/12 + D^2/6 = D^2/4 per axis; at distance s the lobe spreads with variance
// (s tan(lambda/sqrt 2))^2, so D = 2 s tan(alpha) with alpha = lambda / sqrt(2) — exactly, the angle
// where G = e^{-1/2}: sin(alpha/2) = lambda / (2 sqrt 2). Clamped to HS_SHADOW_MAX_CONE.
float hs_srbf_cone_half_angle(float lambda) {
    return min(2.0f * hs_safe_asin(0.35355339f * max(lambda, 0.0f)), HS_SHADOW_MAX_CONE);
}

// Distance along d from p (inside or outside) to where the ray leaves [0, hi] on one axis.
float hs_slab_exit(float p, float d, float hi) {
    if (d > 0.0f) return (hi - p) / d;
    if (d < 0.0f) return -p / d;
    return 3.0e38f;
}

// Distance along the unit dir from p (level-0 voxels) to where the ray leaves the box [0, dims]; <= 0
// when it is already outside and going away.
float hs_box_exit(vec3 p, vec3 dir, vec3 dims) {
    return min(hs_slab_exit(p.x, dir.x, dims.x), min(hs_slab_exit(p.y, dir.y, dims.y), hs_slab_exit(p.z, dir.z, dims.z)));
}

// The smallest step growth k (step = k t, a cone of diameter 2 k t) whose march from HS_SHADOW_OFFSET
// to t_end takes at most n steps of at least half a voxel: 0 when half-voxel steps fit. The count is
// (1/2k - t0)/0.5 half-voxel steps until k t = 1/2, then ln(2 k t_end) / ln(1 + k) growing ones; a
// fixed-point iteration of k = (1 + ln(2 k t_end) k / ln(1 + k)) / (n + 1) (t0 = 1/2), four rounds from
// below the root (then within 1%, for n = 8 .. 256 and paths up to 2,000 voxels), 5% margin: n or n - 1
// steps, n + 1 just past the threshold, where hs_optical_depth's last step takes the sliver left.
float hs_budget_growth(float t_end, int n) {
    float m = float(n);
    if (t_end - HS_SHADOW_OFFSET <= 0.5f * m) return 0.0f;
    float k = (1.0f + log(max(2.0f * t_end / m, 1.0f))) / m;
    k = (1.0f + log(max(2.0f * k * t_end, 1.0f)) * k / log(1.0f + k)) / (m + 1.0f);
    k = (1.0f + log(max(2.0f * k * t_end, 1.0f)) * k / log(1.0f + k)) / (m + 1.0f);
    k = (1.0f + log(max(2.0f * k * t_end, 1.0f)) * k / log(1.0f + k)) / (m + 1.0f);
    k = (1.0f + log(max(2.0f * k * t_end, 1.0f)) * k / log(1.0f + k)) / (m + 1.0f);
    return 1.05f * k;
}

// Optical depth from the world point x along the unit direction dir (towards the light), averaged over
// a cone of half-angle cone_half_angle (radians; 0 = a thin ray). The march starts HS_SHADOW_OFFSET
// voxels from x and ends where the ray leaves the volume, after at most max_steps steps (a last one
// then covers what is left), or once the depth exceeds tau_max. Step h = half the cone's diameter at
// its start, at least half a level-0 voxel; each sample at the step's middle, at the mip level whose
// voxel is the cone's diameter there (level 0 while the cone is thinner than a voxel). A path too long
// for max_steps half-voxel steps widens the cone to the narrowest one that fits the budget
// (hs_budget_growth): a thin ray stays sharp near x, where neighbouring fibres shadow, and blurs far
// from it, as a cone would.
float hs_optical_depth(HsDensityGrid g, vec3 x, vec3 dir, float cone_half_angle, int max_steps, float tau_max) {
    vec3 p = (x - g.origin) / g.voxel;
    float t_end = hs_box_exit(p, dir, g.dims);
    float t = HS_SHADOW_OFFSET;
    if (!(t < t_end)) return 0.0f;
    int n = clamp(max_steps, 1, HS_SHADOW_STEP_LIMIT);
    float growth = max(tan(clamp(cone_half_angle, 0.0f, HS_SHADOW_MAX_CONE)), hs_budget_growth(t_end, n));
    float tau_limit = tau_max / g.voxel;
    float tau = 0.0f; // in level-0 voxels x density
    for (int i = 0; i < n; ++i) {
        float h = min(max(0.5f, growth * t), t_end - t);
        float s = t + 0.5f * h;
        tau += hs_density_lod((p + s * dir) / g.dims, min(log2(max(2.0f * growth * s, 1.0f)), g.max_level)) * h;
        t += h;
        if (t >= t_end || tau > tau_limit) break;
    }
    if (t < t_end && tau <= tau_limit) { // the budget ran out (only by rounding): one step for the rest
        float s = 0.5f * (t + t_end);
        tau += hs_density_lod((p + s * dir) / g.dims, min(log2(max(t_end - t, 1.0f)), g.max_level)) * (t_end - t);
    }
    return tau * g.voxel;
}

// T = exp(-sigma tau) (seed §2's exp(-sigma int rho)) with sigma = extinction >= 0, shadow.extinction: the
// fraction of the light a crossed fibre takes out of the beam, times the fraction of the fibres counted
// as if across the ray that a ray really crosses (engine/hair/transmittance.h, default 0.6). The march is
// cut off at T < 1e-4.
float hs_transmittance(HsDensityGrid g, vec3 x, vec3 dir, float cone_half_angle, float extinction, int max_steps) {
    float sigma = max(extinction, 0.0f);
    float tau_max = sigma > 0.0f ? HS_SHADOW_TAU_CUTOFF / sigma : 3.0e38f;
    return exp(-sigma * hs_optical_depth(g, x, dir, cone_half_angle, max_steps, tau_max));
}

// Texture coordinate of a world point on a grid of dims voxels of edge voxel from origin whose samples
// sit at the voxel centres (the transmittance grid: GL_LINEAR, GL_CLAMP_TO_EDGE).
vec3 hs_grid_uvw(vec3 x, vec3 origin, vec3 dims, float voxel) { return (x - origin) / (dims * voxel); }

#endif
