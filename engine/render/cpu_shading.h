// The CPU mirror of one hair sample's shading (the shaders' glsl/hs_shading.glsl compiled as C++), for
// tests that check GPU readbacks pixel by pixel.
#pragma once
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "approx/convolution_table.h"
#include "approx/xu.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// What a sample sees: its strand's modifiers and major axis, its tangent and the direction to the eye.
struct SampleGeometry {
    glm::vec4 modifiers{1.0f};
    glm::vec3 major_axis{0.0f, 0.0f, 1.0f};
    glm::vec3 tangent{1.0f, 0.0f, 0.0f};
    glm::vec3 wo{0.0f, 0.0f, 1.0f};
};

// Method xu: sum over the lights of L_j I(wo; xi_j, lambda_j), lobes weighted by gains; by the variant's
// convolution (the improved one has no m).
glm::vec3 shade_xu_cpu(const FiberParams& p, const SampleGeometry& g, const std::vector<SrbfLight>& lights,
                       const glm::vec3& gains, int m, XuVariant variant = XuVariant::Seed);

// Method table: the convolution table of p for a strand it holds (modifiers 1, circular fibres), else xu
// (variant's; at m intervals for the seed's), as glsl/hair_radiance.glsl's HS_TABLE branch.
glm::vec3 shade_table_cpu(const ConvolutionTable& table, const FiberParams& p, const SampleGeometry& g,
                          const std::vector<SrbfLight>& lights, const glm::vec3& gains, int m,
                          XuVariant variant = XuVariant::Seed);

// Dual scattering (glsl/hs_dual_scattering.glsl) of methods xu and table: sum over the lights of
// hs_shade_srbf_dual, light j with direct fraction (effective transmittance) direct[j] and n[j] fibres
// crossed towards it.
glm::vec3 shade_dual_cpu(const FiberParams& p, const SampleGeometry& g, const std::vector<SrbfLight>& lights,
                         const std::vector<float>& direct, const std::vector<float>& n);

// Method reference: sum over the directions of L dw S cos theta_i.
glm::vec3 shade_reference_cpu(const FiberParams& p, const SampleGeometry& g, const std::vector<EnvDirection>& dirs,
                              const glm::vec3& gains);

// The display pass: exposure (stops), tone curve (HS_TONEMAP_*), sRGB.
glm::vec3 display_encode_cpu(const glm::vec3& linear, float exposure, int tone_curve);

} // namespace hairshade
