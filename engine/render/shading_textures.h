// The textures the shading samples: Xu's tables (C, K_TT, K_TRT) and the environment map.
#pragma once
#include "gpu/gl_objects.h"
#include "image/image.h"

namespace hairshade {

struct ShadingTextures {
    ShadingTextures(); // uploads the tables; the environment black until set
    // Linear RGB latitude-longitude, row 0 (the zenith) first. Throws std::invalid_argument unless RGB.
    void set_environment(const Image& equirect);

    GlTexture table_C, table_C4, table_K_TT, table_K_TRT, environment; // table_C4: C_1..C_6 packed in RGBA layers
    GlTexture table_R_fit; // xu's improved variant (glsl/hs_xu_improved.glsl); its V(kappa, x) is table_C4's
};

} // namespace hairshade
