// The fibre parameters as the shaders read them: one std140 uniform block (HsFiberBlock at HS_BINDING_FIBER,
// glsl/hair_radiance.glsl), the per-edit tables of Xu's light-independent fits (glsl/hs_xu_fits.glsl) and of
// dual scattering (glsl/hs_dual_scattering.glsl), which share their sigma_a nodes.
#pragma once
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gpu/gl_objects.h"
#include "scattering/fiber_params.h"

namespace hairshade {

class FibreBlock {
public:
    FibreBlock() { set(FiberParams{}); }
    // Validates (scattering/fiber_params.h), uploads p in the shader's units (radians, float) and rebuilds
    // the fit tables for it.
    void set(const FiberParams& p);
    // The strands' sigma_a scales (modifiers.xyz): rebuilds the fit tables when they no longer cover them.
    void set_strand_modifiers(const std::vector<glm::vec4>& modifiers);
    // The same from the range of the sigma_a scales a shade sees (strands' times points').
    void set_sigma_scale_range(const glm::vec3& lo, const glm::vec3& hi);

    GLuint buffer() const { return buffer_.get(); }
    GLuint fit_tt() const { return fit_tt_.get(); }
    GLuint fit_trt() const { return fit_trt_.get(); }
    GLuint fit_tt_improved() const { return fit_tt_improved_.get(); }   // xu's improved variant's TT nodes
    GLuint fit_trt_improved() const { return fit_trt_improved_.get(); } // and TRT's
    GLuint dual_scattering() const { return dual_.get(); }              // 2D array, RGBA, 2 layers
    glm::vec3 fit_axes() const { return fit_axes_; } // u_xu_fit_axes: sigma_first, sigma_size, cos2_size
    const std::vector<glm::vec2>& fit_split() const { return fit_split_; } // u_xu_fit_split
    double fit_build_ms() const { return fit_build_ms_; }                  // the last rebuild, CPU and upload
    double dual_build_ms() const { return dual_build_ms_; }                // the dual-scattering table's part of it

private:
    void rebuild_fits();

    GlBuffer buffer_;
    GlTexture fit_tt_, fit_trt_, fit_tt_improved_, fit_trt_improved_, dual_;
    FiberParams params_;
    glm::vec3 scale_min_{1.0f}, scale_max_{1.0f};
    glm::vec3 fit_axes_{0.0f};
    std::vector<glm::vec2> fit_split_;
    double fit_build_ms_ = 0.0, dual_build_ms_ = 0.0;
    // what the dual-scattering table was built for (its parameters and sigma_a nodes), to keep it otherwise
    bool dual_built_ = false;
    FiberParams dual_params_;
    glm::ivec2 dual_sigma_nodes_{-1};
};

} // namespace hairshade
