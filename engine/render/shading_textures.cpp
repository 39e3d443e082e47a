// ShadingTextures: the tables as glsl/hs_tables_gl.glsl samples them, the environment as hs_equirect_uv does.
#include "render/shading_textures.h"

#include <stdexcept>
#include <vector>

#include "approx/xu_tables.h"
#include "glsl_mirror.h"
#include "gpu/gl_textures.h"

namespace hairshade {

ShadingTextures::ShadingTextures() {
    const XuTables& t = xu_tables();
    table_C = texture_2d_array(GL_R32F, sl::HS_CK_SIGMA_SIZE, sl::HS_CK_PHI_SIZE, sl::HS_CK_ORDERS,
                               {GL_RED, GL_FLOAT, t.ck.data()});
    // C_1 .. C_4 and C_5, C_6 as two RGBA layers: the R lobe's six lookups in two fetches
    const int ns = sl::HS_CK_SIGMA_SIZE, np = sl::HS_CK_PHI_SIZE;
    std::vector<float> packed(size_t(ns) * np * 2 * 4, 0.0f);
    for (int k = 1; k < sl::HS_CK_ORDERS; ++k)
        for (size_t texel = 0; texel < size_t(ns) * np; ++texel)
            packed[(size_t((k - 1) / 4) * ns * np + texel) * 4 + size_t((k - 1) % 4)] =
                t.ck[size_t(k) * ns * np + texel];
    for (size_t texel = 0; texel < size_t(ns) * np; ++texel) // xu improved's V(kappa, x): layer 1, channel 2
        packed[(size_t(ns) * np + texel) * 4 + 2] = t.vm_partial[texel];
    table_C4 = texture_2d_array(GL_RGBA32F, ns, np, 2, {GL_RGBA, GL_FLOAT, packed.data()});
    table_K_TT = texture_2d(GL_RGB32F, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE, {GL_RGB, GL_FLOAT, t.k_tt.data()});
    table_K_TRT = texture_2d(GL_RGB32F, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE, {GL_RGB, GL_FLOAT, t.k_trt.data()});
    table_R_fit =
        texture_2d_array(GL_RGBA32F, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE, 2, {GL_RGBA, GL_FLOAT, t.r_fit.data()});
    set_environment(Image(2, 1, 3));
}

void ShadingTextures::set_environment(const Image& img) {
    if (img.channels != 3 || img.width < 1 || img.height < 1)
        throw std::invalid_argument("environment image must be RGB");
    // row 0 (the zenith) first: texture t = 0 is the top, as hs_equirect_uv expects
    Sampling s;
    s.wrap_s = GL_REPEAT;
    environment = texture_2d(GL_RGB32F, img.width, img.height, {GL_RGB, GL_FLOAT, img.pixels.data()}, s);
}

} // namespace hairshade
