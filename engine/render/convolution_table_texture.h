// The convolution table of the current fibre parameters as the 3D texture glsl/hs_conv_table_gl.glsl
// samples (method table), from the closed form of the frame's xu variant; rebuilt, on the first table frame
// after a parameter or variant edit, on the GPU.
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
    // Builds (from xu's closed form, `variant`'s) and uploads when stale for `variant`. The GPU build samples
    // Xu's tables and the fibre block (uploaded with the same parameters) and leaves the GL state as it found it.
    void ensure_built(const ShadingTextures& xu_tables, const FibreBlock& fibre, XuVariant variant) const;
    // The GPU build in parts, so that an edit does not stall the editor: the next `rows` of the build
    // target's rows (build_rows_total() in all) drawn; then three parts (whatever `rows`) each read back one
    // lobe's target and upload it into the table's layout. True when the table is built (at once when it is
    // not stale). A parameter or variant edit meanwhile starts the build again.
    bool build_some(const ShadingTextures& xu_tables, const FibreBlock& fibre, XuVariant variant, int rows) const;
    bool stale(XuVariant variant) const { return stale_ || texture_.get() == 0 || variant != variant_; }
    static int build_rows_total(); // the GPU build target's height
    int build_rows_done() const { return rows_done_; }
    GLuint get() const { return texture_.get(); }
    bool eccentric() const { return params_.eccentricity != 1.0; } // the fibres, which the table is not for
    double last_build_ms() const { return build_ms_; }             // the last build and upload, wall time
    int builds() const { return builds_; }

private:
    void restart() const; // the build starts again (parameters or variant changed)
    void draw_rows(const ShadingTextures& xu_tables, const FibreBlock& fibre, int row_begin, int row_end) const;
    // One lobe's target read back and uploaded, in the table's layout, into pending_ (allocated at lobe 0).
    void upload_lobe(int lobe) const;
    void upload(const std::vector<float>& texels) const; // the whole table (the CPU build)
    void built(GlTexture table) const;                   // the table in use, no longer stale

    FiberParams params_;
    TableBuild build_ = TableBuild::Gpu;
    mutable bool stale_ = true;
    mutable GlTexture texture_;
    mutable XuVariant variant_ = XuVariant::Improved; // the variant the table is built (or being built) from
    mutable std::unique_ptr<GlProgram> program_[2];   // by XuVariant
    mutable GlTexture lobes_[3];                      // the GPU build's targets, while a build is in parts
    mutable GlFramebuffer build_fb_;
    mutable GlVertexArray empty_vao_; // the build's fullscreen triangle reads no attributes
    mutable int rows_done_ = 0;
    mutable int lobes_done_ = 0;    // of the parts after the rows: lobes read back and uploaded
    mutable GlTexture pending_;     // the table being uploaded, the lobes so far
    mutable double parts_ms_ = 0.0; // the parts' time so far
    mutable double build_ms_ = 0.0;
    mutable int builds_ = 0;
};

} // namespace hairshade
