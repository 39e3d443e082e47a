// The convolution table of the current fibre parameters as the 3D texture glsl/hs_conv_table_gl.glsl
// samples (method table); rebuilt, on the first table frame after a parameter edit, on the GPU.
#pragma once
#include <memory>

#include "approx/convolution_table.h"
#include "gpu/gl_objects.h"
#include "gpu/gl_program.h"
#include "render/fibre_block.h"
#include "render/shading_textures.h"
#include "scattering/fiber_params.h"

namespace hairshade {

enum class TableBuild {
    Gpu, // glsl/conv_table_build.frag: a fragment a texel (faster on llvmpipe, which spreads it over its threads)
    Cpu, // engine/approx/convolution_table.h's builder, the C++ mirror of the same code
};

class ConvolutionTableTexture {
public:
    // Marks the table stale when p differs from the parameters it was built for (eccentricity aside:
    // the table is for circular fibres; the shader shades eccentric fibres by xu).
    void set_params(const FiberParams& p);
    void set_build(TableBuild b);
    // Builds (from xu's closed form) and uploads when stale. The GPU build samples Xu's tables and the
    // fibre block (uploaded with the same parameters) and leaves the GL state as it found it.
    void ensure_built(const ShadingTextures& xu_tables, const FibreBlock& fibre) const;
    GLuint get() const { return texture_.get(); }
    bool eccentric() const { return params_.eccentricity != 1.0; } // the fibres, which the table is not for
    double last_build_ms() const { return build_ms_; }             // the last build and upload, wall time
    int builds() const { return builds_; }

private:
    std::vector<float> build_on_gpu(const ShadingTextures& xu_tables, const FibreBlock& fibre) const;

    FiberParams params_;
    TableBuild build_ = TableBuild::Gpu;
    mutable bool stale_ = true;
    mutable GlTexture texture_;
    mutable std::unique_ptr<GlProgram> program_;
    mutable double build_ms_ = 0.0;
    mutable int builds_ = 0;
};

} // namespace hairshade
