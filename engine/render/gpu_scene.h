// Everything a frame reads that outlives it: hair, head, lights, fibre block, textures, shadows; bound in one place.
#pragma once
#include "render/convolution_table_texture.h"
#include "render/fibre_block.h"
#include "render/frame_checks.h"
#include "render/frame_targets.h"
#include "render/hair_buffers.h"
#include "render/head_buffers.h"
#include "render/light_buffers.h"
#include "render/shading_textures.h"
#include "render/shadow_textures.h"

namespace hairshade {

struct GpuScene {
    HairBuffers hair;
    HeadBuffers head; // empty: no head
    LightBuffers lights;
    FibreBlock fibre;
    ShadingTextures textures;
    ShadowTextures shadows;
    ConvolutionTableTexture conv_table; // method table: built for the fibre's parameters on first use

    FrameInputs inputs() const;
    // Method table: whether some strand is one the table does not hold (painted, or the fibres eccentric),
    // so that its program must shade those by xu (HS_TABLE_XU).
    bool table_needs_xu() const { return hair.painted() || conv_table.eccentric(); }
    // The hair's vertex array, every buffer and texture at its binding of glsl/hs_bindings.glsl, with the
    // frame targets the later passes sample (the linear image, the visibility target).
    void bind(const FrameTargets& targets) const;
};

} // namespace hairshade
