// The binding points of glsl/hs_bindings.glsl as the linked programs see them, and the std140 fibre block's
// layout against its C++ mirror (gpu::FiberBlock).
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "gpu/gl_context.h"
#include "gpu/gl_program.h"
#include "render/gpu_layout.h"

namespace hairshade {
namespace {

GLint sampler_unit(const GlProgram& p, const char* name) {
    GLint loc = glGetUniformLocation(p.id(), name);
    EXPECT_GE(loc, 0) << name << " is not active in " << p.name();
    GLint unit = -1;
    if (loc >= 0) glGetUniformiv(p.id(), loc, &unit);
    return unit;
}

GLint storage_binding(const GlProgram& p, const char* block) {
    GLuint index = glGetProgramResourceIndex(p.id(), GL_SHADER_STORAGE_BLOCK, block);
    EXPECT_NE(index, GL_INVALID_INDEX) << block << " is not active in " << p.name();
    const GLenum prop = GL_BUFFER_BINDING;
    GLint binding = -1;
    if (index != GL_INVALID_INDEX)
        glGetProgramResourceiv(p.id(), GL_SHADER_STORAGE_BLOCK, index, 1, &prop, 1, nullptr, &binding);
    return binding;
}

TEST(Bindings, ProgramsUseTheSharedBindingPoints) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    for (bool reference : {false, true}) {
        std::vector<std::string> defines;
        if (reference) defines.push_back("HS_REFERENCE");
        GlProgram deferred("fullscreen.vert", "hair_deferred.frag", defines);
        EXPECT_EQ(sampler_unit(deferred, "u_visibility_tangent"), HS_UNIT_VISIBILITY_TANGENT);
        EXPECT_EQ(sampler_unit(deferred, "u_visibility_position"), HS_UNIT_VISIBILITY_POSITION);
        EXPECT_EQ(sampler_unit(deferred, "u_environment"), HS_UNIT_ENVIRONMENT);
        EXPECT_EQ(storage_binding(deferred, "HsStrands"), HS_BINDING_STRANDS);
        if (reference) {
            EXPECT_EQ(sampler_unit(deferred, "hs_density"), HS_UNIT_DENSITY);
            EXPECT_EQ(storage_binding(deferred, "HsDirections"), HS_BINDING_DIRECTIONS);
        } else {
            EXPECT_EQ(sampler_unit(deferred, "hs_tex_C"), HS_UNIT_TABLE_C);
            // the K tables are read on the CPU only, by the per-edit fit tables the shader samples instead
            EXPECT_EQ(sampler_unit(deferred, "hs_tex_xu_TT"), HS_UNIT_XU_FIT_TT);
            EXPECT_EQ(sampler_unit(deferred, "hs_tex_xu_TRT"), HS_UNIT_XU_FIT_TRT);
            EXPECT_EQ(sampler_unit(deferred, "hs_tex_C4"), HS_UNIT_TABLE_C4);
            EXPECT_EQ(sampler_unit(deferred, "u_transmittance"), HS_UNIT_TRANSMITTANCE);
            EXPECT_EQ(storage_binding(deferred, "HsLights"), HS_BINDING_LIGHTS);
        }
    }
    // dual scattering's table, in the programs built with it
    GlProgram dual("fullscreen.vert", "hair_deferred.frag", {"HS_DUAL"});
    EXPECT_EQ(sampler_unit(dual, "hs_tex_dual"), HS_UNIT_DUAL_SCATTERING);
    GlProgram visibility("hair_ribbon.vert", "hair_visibility.frag");
    EXPECT_EQ(storage_binding(visibility, "HsPoints"), HS_BINDING_POINTS);
    GlProgram display("fullscreen.vert", "display.frag");
    EXPECT_EQ(sampler_unit(display, "u_linear"), HS_UNIT_LINEAR);
    GlProgram background("fullscreen.vert", "background.frag");
    EXPECT_EQ(sampler_unit(background, "u_environment"), HS_UNIT_ENVIRONMENT);
    GlProgram picking("fullscreen.vert", "strand_ids.frag");
    EXPECT_EQ(sampler_unit(picking, "u_visibility_tangent"), HS_UNIT_VISIBILITY_TANGENT);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(Bindings, FibreBlockMirrorsTheStd140Layout) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    GlProgram p("hair_ribbon.vert", "hair_forward.frag");
    GLuint block = glGetUniformBlockIndex(p.id(), "HsFiberBlock");
    ASSERT_NE(block, GL_INVALID_INDEX);
    GLint size = 0, binding = -1;
    glGetActiveUniformBlockiv(p.id(), block, GL_UNIFORM_BLOCK_DATA_SIZE, &size);
    glGetActiveUniformBlockiv(p.id(), block, GL_UNIFORM_BLOCK_BINDING, &binding);
    EXPECT_EQ(size_t(size), sizeof(gpu::FiberBlock));
    EXPECT_EQ(binding, HS_BINDING_FIBER);
    const std::pair<const char*, size_t> members[] = {
        {"u_fiber.eta", offsetof(gpu::FiberBlock, eta)},
        {"u_fiber.alpha_R", offsetof(gpu::FiberBlock, alpha_R)},
        {"u_fiber.beta_R", offsetof(gpu::FiberBlock, beta_R)},
        {"u_fiber.sigma_a", offsetof(gpu::FiberBlock, sigma_a)},
        {"u_fiber.eccentricity", offsetof(gpu::FiberBlock, eccentricity)},
        {"u_fiber.w_c", offsetof(gpu::FiberBlock, w_c)},
        {"u_fiber.delta_eta", offsetof(gpu::FiberBlock, delta_eta)},
        {"u_fiber.k_G", offsetof(gpu::FiberBlock, k_G)},
        {"u_fiber.delta_h_M", offsetof(gpu::FiberBlock, delta_h_M)},
    };
    for (const auto& [name, offset] : members) {
        GLuint index = GL_INVALID_INDEX;
        glGetUniformIndices(p.id(), 1, &name, &index);
        ASSERT_NE(index, GL_INVALID_INDEX) << name;
        GLint gl_offset = -1;
        glGetActiveUniformsiv(p.id(), 1, &index, GL_UNIFORM_OFFSET, &gl_offset);
        EXPECT_EQ(size_t(gl_offset), offset) << name;
    }
}

} // namespace
} // namespace hairshade
