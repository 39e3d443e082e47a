// The density pyramid as a mipmapped 3D texture and the GLSL march on the GPU against the C++ mirror and CPU sampler.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "gpu/gl_buffers.h"
#include "gpu/gl_context.h"
#include "gpu/gl_objects.h"
#include "gpu/shader_source.h"
#include "hair/procedural.h"
#include "hair/transmittance.h"
#include "render/shadow_textures.h"

namespace hairshade {
namespace {

GLuint compile_compute(const std::string& file) {
    ShaderSource src = assemble_shader(file, "#version 430 core\n");
    GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    const char* text = src.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    char log[4096] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    glDeleteShader(shader);
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    EXPECT_TRUE(ok) << log;
    return program;
}

// Random points inside the volume, directions, cones (thin to wide) and step budgets; and direct
// lookups at random coordinates (some outside [0, 1], in the border) and levels (some outside the range).
TEST(TransmittanceGpu, MarchAndSamplerMatchTheMirror) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    ProceduralHair h;
    h.strands = 1500, h.radius = 0.02f, h.wave = 0.6f;
    DensityVolume v = build_density_volume(generate_hair(h), DensityOptions{64, 2});
    const float sigma = kDefaultShadowExtinction;
    const int n = 2048;
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::vector<glm::vec4> q;
    for (int i = 0; i < n; ++i) {
        glm::vec3 x = v.origin + glm::vec3(u(rng), u(rng), u(rng)) * v.extent();
        float z = 2.0f * u(rng) - 1.0f, a = 6.2831853f * u(rng), r = std::sqrt(1.0f - z * z);
        glm::vec3 d(r * std::cos(a), z, r * std::sin(a));
        float cone = i % 4 == 0 ? 0.0f : srbf_cone_half_angle(0.05f + 1.5f * u(rng));
        float steps = i % 3 == 0 ? 16.0f : float(kShadowMaxSteps);
        q.push_back(glm::vec4(x, cone));
        q.push_back(glm::vec4(d, steps));
        q.push_back(glm::vec4(1.2f * u(rng) - 0.1f, 1.2f * u(rng) - 0.1f, 1.2f * u(rng) - 0.1f, 7.0f * u(rng) - 1.0f));
    }
    GlTexture tex = density_texture(v); // the renderer's upload, as glsl/hs_density_gl.glsl expects it
    GlProgramHandle program(
        compile_compute(std::string(HAIRSHADE_SOURCE_DIR) + "/tests/glsl/check_transmittance.comp"));
    GlBuffer in, out;
    upload_ssbo(in, q);
    upload_buffer(out, GL_SHADER_STORAGE_BUFFER, nullptr, n * sizeof(glm::vec4));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.get());
    glUseProgram(program.get());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, tex.get());
    glUniform1i(glGetUniformLocation(program.get(), "hs_density"), 0);
    glUniform3f(glGetUniformLocation(program.get(), "density_origin"), v.origin.x, v.origin.y, v.origin.z);
    glUniform1f(glGetUniformLocation(program.get(), "density_voxel"), v.voxel);
    glUniform1f(glGetUniformLocation(program.get(), "extinction"), sigma);
    glUniform1i(glGetUniformLocation(program.get(), "query_count"), n);
    glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> r(static_cast<size_t>(n));
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, out.get());
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(n * sizeof(glm::vec4)), r.data());
    ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    double worst_lookup = 0.0, worst_tau = 0.0, worst_t = 0.0, peak = 0.0;
    for (float d : v.levels[0]) peak = std::max(peak, double(d));
    for (int i = 0; i < n; ++i) {
        glm::vec4 a = q[size_t(3 * i)], b = q[size_t(3 * i + 1)], c = q[size_t(3 * i + 2)];
        EXPECT_EQ(r[size_t(i)].w, float(v.level_count() - 1));
        float lookup = sample_density(v, glm::vec3(c), c.w);
        float tau = optical_depth_along(v, glm::vec3(a), glm::vec3(b), a.w, int(b.w));
        float t = transmittance_along(v, glm::vec3(a), glm::vec3(b), a.w, sigma, int(b.w));
        worst_lookup = std::max(worst_lookup, std::abs(double(r[size_t(i)].z) - lookup) / peak);
        worst_tau = std::max(worst_tau, std::abs(double(r[size_t(i)].x) - tau) / std::max(1.0, double(tau)));
        worst_t = std::max(worst_t, std::abs(double(r[size_t(i)].y) - t));
    }
    std::printf(
        "[ mirror   ] %s: worst lookup %.2e of the peak density, tau %.2e relative (absolute below 1), T %.2e\n",
        ctx->info().renderer.c_str(), worst_lookup, worst_tau, worst_t);
    EXPECT_LT(worst_lookup, 1e-3);
    EXPECT_LT(worst_tau, 1e-3);
    EXPECT_LT(worst_t, 1e-3);
}

} // namespace
} // namespace hairshade
