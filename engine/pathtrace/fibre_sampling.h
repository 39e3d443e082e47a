// Importance sampling of the exact Marschner S cos theta_i for the path tracer: the lobe p by its
// attenuation, theta_i from M_p, phi by a uniform offset h (as pbrt's hair BSDF samples), evaluated by the
// one definition of S in glsl/hs_marschner.glsl through the C++ mirror.
#pragma once
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "pathtrace/random.h"
#include "scattering/fiber_params.h"

namespace hairshade {

// A scattered direction and its weight S cos theta_i / pdf (RGB, lobe gains applied).
struct FibreSample {
    glm::vec3 wi{0.0f};
    glm::vec3 weight{0.0f};
    float pdf = 0.0f; // solid angle
};

// Shares of the azimuthal sampler's mixture within a lobe: the offset h (the lobe's own N_p shape), TRT's
// glints (Gaussians of width w_c about +-phi_c), and uniform phi, which keeps the pdf positive wherever S
// is (the glint's tails, eccentric fibres' eta*, the R and TT range edges).
struct AzimuthMixture {
    float offset = 0.95f;
    float glint = 0.0f; // TRT only
    float uniform = 0.05f;
};

// S cos theta_i of one fibre seen from wo, and its sampler. Directions are world vectors: the fibre frame is
// hs_fiber_frame(tangent, major_axis) (DESIGN §3: u the tangent, v the major axis at phi = 0).
class FibreScattering {
public:
    FibreScattering(const FiberParams& params, const glm::vec4& modifiers, const glm::vec3& gains,
                    const glm::vec3& tangent, const glm::vec3& major_axis, const glm::vec3& wo);

    // S(wi, wo) cos theta_i, lobes weighted by the gains: what L(wi) d omega_i is multiplied by.
    glm::vec3 eval(const glm::vec3& wi) const;
    // The sampler's density over solid angle at wi (the lobe mixture).
    float pdf(const glm::vec3& wi) const;
    // Draws wi; false when the sample falls outside the sphere (theta_i beyond +-90 deg: weight 0).
    bool sample(Rng& rng, FibreSample& out) const;
    // The probabilities with which R, TT and TRT are chosen (by their mean attenuation over h at wo).
    glm::vec3 lobe_probabilities() const { return lobe_prob_; }

    static AzimuthMixture mixture(int p);

private:
    glm::vec3 to_local(const glm::vec3& w) const;
    glm::vec3 to_world(const glm::vec3& w) const;
    float pdf_local(const glm::vec3& wi) const;

    FiberParams params_;
    glm::vec4 modifiers_;
    glm::vec3 gains_;
    glm::vec3 u_, v_, w_; // the fibre frame
    glm::vec3 wo_local_;
    float theta_o_ = 0.0f, phi_o_ = 0.0f;
    glm::vec3 lobe_prob_{0.0f};
};

// The fibre's albedo seen from theta_o (radians): int S cos theta_i d omega_i per channel, estimated from
// `samples` of the sampler (deterministic), the lobes weighted by `gains`. Marschner's model is not energy
// conserving: without absorption it is 1.6 to 2.0, and above 1 a path's throughput grows at each scattering
// (gains of 1/2, shading.energy_conserving: 0.67 to 1.08).
glm::dvec3 fibre_albedo(const FiberParams& params, double theta_o, const glm::vec3& gains = glm::vec3(1.0f),
                        int samples = 20000);

} // namespace hairshade
