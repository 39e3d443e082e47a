// Two independent integrators of one model agree: the path tracer with occlusion off at depth 1 (Embree's
// round curves, Monte Carlo over the map) converges to the GL reference method (ribbons, the map's cube
// directions) on the same hair, map, camera and pixel grid, within its own error estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include <glad/gl.h>

#include "gpu/gl_context.h"
#include "image/env_map.h"
#include "image/env_sampling.h"
#include "pathtrace/env_light.h"
#include "pathtrace/path_tracer.h"
#include "render/camera.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

constexpr int kSize = 48;
constexpr float kPixel = 0.25f;          // world units a pixel
constexpr float kRadius = 2.2f * kPixel; // 4.4 pixels wide: the middle rows of each strand fully covered

// Six straight strands across the view, tilted from -60 to 60 degrees in depth (theta_o varies), with
// their major axes and painted modifiers varied.
StrandSet tilted_strands() {
    StrandSet s;
    s.strand_start.push_back(0);
    for (int k = 0; k < 6; ++k) {
        const float a = glm::radians(-60.0f + 24.0f * float(k));
        const glm::vec3 t(std::cos(a), 0.0f, std::sin(a));
        const glm::vec3 c(0.0f, 0.5f * kSize * kPixel - (4.5f + 8.0f * float(k)) * kPixel, 0.0f);
        for (int i = 0; i <= 4; ++i) {
            s.points.push_back(c + (-20.0f + 10.0f * float(i)) * t);
            s.radius.push_back(kRadius);
        }
        s.strand_start.push_back(uint32_t(s.points.size()));
        s.major_axis.push_back(glm::normalize(glm::vec3(0.0f, std::cos(0.5f * float(k)), std::sin(0.5f * float(k)))));
        s.modifiers.push_back(
            glm::vec4(0.6f + 0.15f * float(k), 1.0f, 1.4f - 0.1f * float(k), 0.8f + 0.08f * float(k)));
    }
    finalize_strands(s, "test strands");
    return s;
}

Image sky_with_sun(int width) {
    const glm::vec3 sun = glm::normalize(glm::vec3(-0.5f, 0.6f, 0.6f));
    Image img(width, width / 2, 3);
    EnvironmentMap probe;
    probe.radiance = img;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const glm::vec3 d = probe.texel_direction(x, y);
            const float g = std::exp(30.0f * (glm::dot(d, sun) - 1.0f)); // lambda ~ 0.26
            const glm::vec3 L =
                glm::vec3(0.4f + 0.3f * d.y, 0.35f, 0.3f - 0.1f * d.x) + glm::vec3(20.0f, 16.0f, 12.0f) * g;
            for (int c = 0; c < 3; ++c) img.at(x, y, c) = L[c];
        }
    return img;
}

// Whether this driver puts 4x MSAA samples where the path tracer's msaa4 filter does (the standard pattern).
bool standard_msaa4_pattern() {
    GLuint fbo = 0, rb = 0;
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 4, 4);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
    bool standard = true;
    for (int i = 0; i < 4; ++i) {
        GLfloat pos[2] = {-1.0f, -1.0f};
        glGetMultisamplefv(GL_SAMPLE_POSITION, GLuint(i), pos);
        bool found = false;
        for (const auto& p : kMsaa4Positions)
            found = found || (std::abs(p[0] - pos[0]) < 1e-3f && std::abs(p[1] - pos[1]) < 1e-3f);
        standard = standard && found;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(1, &rb);
    return standard;
}

TEST(PathTraceVsReference, SingleScatteringWithoutOcclusionConvergesToTheReference) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    const bool standard = standard_msaa4_pattern();
    std::printf("4x MSAA sample positions: %s\n",
                standard ? "the standard pattern (msaa4 filter)" : "other (box filter)");

    const StrandSet hair = tilted_strands();
    const Image sky = sky_with_sun(256);
    EnvironmentMap map;
    map.radiance = sky;
    FiberParams params;
    RenderSettings rs;
    rs.width = rs.height = kSize;
    rs.method = ShadingMethod::Reference;
    rs.background = false;
    Camera camera;
    camera.orthographic = true;
    camera.eye = glm::vec3(0.0f, 0.0f, 30.0f);
    camera.ortho_height = kSize * kPixel;
    camera.near_plane = 1.0f, camera.far_plane = 60.0f;
    HairRenderer renderer;
    renderer.set_hair(hair);
    renderer.set_params(params);
    renderer.set_environment(sky);
    renderer.set_reference_directions(cube_directions(map, 6144));
    renderer.render(camera, rs);
    const Image reference = renderer.read_linear();

    const EnvironmentLight light(sky, 0.0f);
    PathTraceSettings st;
    st.width = rs.width, st.height = rs.height;
    st.spp = 256;
    st.max_depth = 1;
    st.occlusion = false;
    st.background = false;
    st.filter = standard ? PixelFilter::Msaa4 : PixelFilter::Box;
    const PathTraceCamera cam{glm::inverse(camera.projection(1.0f) * camera.view())};
    const PathTraceResult pt = path_trace(hair, HeadMesh{}, params, light, cam, st);

    // The pixels every sample of which hits a fibre in both (at the edges the ribbons' and the round curves'
    // coverage differ, which is geometry, not the integral); and all pixels either has hair in.
    std::vector<float> covered(pt.hair_coverage.size(), 0.0f), any(pt.hair_coverage.size(), 0.0f);
    int n_covered = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const size_t i = size_t(y) * kSize + size_t(x);
            const bool in_reference = reference.at(x, y, 0) + reference.at(x, y, 1) + reference.at(x, y, 2) > 0.0f;
            const bool inside = pt.hair_coverage[i] == 1.0f && in_reference && y > 0 && y + 1 < kSize &&
                                pt.hair_coverage[i - kSize] == 1.0f && pt.hair_coverage[i + kSize] == 1.0f;
            covered[i] = inside ? 1.0f : 0.0f;
            any[i] = pt.hair_coverage[i] > 0.0f || in_reference ? 1.0f : 0.0f;
            n_covered += inside ? 1 : 0;
        }
    const double d = relative_l1_over(pt.image, reference, reference, covered);
    const double estimate = 0.5 * relative_l1_over(pt.half_a, pt.half_b, pt.image, covered);
    const double d_any = relative_l1_over(pt.image, reference, reference, any);
    std::printf("pathtrace (%d spp, %s filter) against the reference: covered pixels (%d) relative L1 %.4f, its "
                "error estimate there %.4f; all hair pixels %.4f (estimate %.4f)\n",
                st.spp, pixel_filter_name(st.filter), n_covered, d, estimate, d_any, pt.error_estimate());
    EXPECT_GT(n_covered, 250);
    EXPECT_LT(estimate, 0.05); // enough samples for the comparison to mean something
    EXPECT_LT(d, 1.5 * estimate);
    EXPECT_LT(d_any, 2.0 * pt.error_estimate() + 0.03); // plus the edges' geometry
}

} // namespace
} // namespace hairshade
