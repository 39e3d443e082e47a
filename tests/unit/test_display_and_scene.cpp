// CPU pieces of the renderer: display encoding, the latitude-longitude mapping, cube directions,
// camera framing, procedural hair, scene files and --set overrides.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "constants.h"
#include "glsl_mirror.h"
#include "hair/procedural.h"
#include "input_error.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

TEST(Display, SrgbAndToneCurvesAtKnownValues) {
    EXPECT_NEAR(sl::hs_srgb_encode(0.5f), 0.735357f, 1e-5f);
    EXPECT_NEAR(sl::hs_srgb_encode(0.001f), 0.01292f, 1e-6f);
    EXPECT_NEAR(sl::hs_srgb_encode(1.0f), 1.0f, 1e-6f);
    EXPECT_NEAR(sl::hs_tone_curve(1.0f, sl::HS_TONEMAP_ACES), 2.54f / 3.16f, 1e-6f);
    EXPECT_NEAR(sl::hs_tone_curve(1.0f, sl::HS_TONEMAP_REINHARD), 0.5f, 1e-6f);
    EXPECT_EQ(sl::hs_tone_curve(3.0f, sl::HS_TONEMAP_CLAMP), 1.0f);
    EXPECT_EQ(sl::hs_tone_curve(-1.0f, sl::HS_TONEMAP_ACES), 0.0f);
    // one stop of exposure doubles the linear value before the curve
    glm::vec3 a = sl::hs_display_encode(glm::vec3(0.1f), 1.0f, sl::HS_TONEMAP_CLAMP);
    EXPECT_NEAR(a.x, sl::hs_srgb_encode(0.2f), 1e-6f);
}

TEST(Environment, EquirectMappingRoundTripsAndPointsTheWayDocumented) {
    for (float u = 0.05f; u < 1.0f; u += 0.1f)
        for (float v = 0.05f; v < 1.0f; v += 0.1f) {
            glm::vec2 back = sl::hs_equirect_uv(sl::hs_equirect_direction(glm::vec2(u, v)));
            EXPECT_NEAR(back.x, u, 1e-5f);
            EXPECT_NEAR(back.y, v, 1e-5f);
        }
    glm::vec3 centre = sl::hs_equirect_direction(glm::vec2(0.5f, 0.5f)),
              top = sl::hs_equirect_direction(glm::vec2(0.3f, 0.0f));
    EXPECT_NEAR(centre.z, -1.0f, 1e-6f); // the map's centre looks along -z
    EXPECT_NEAR(top.y, 1.0f, 1e-6f);     // row 0 is the zenith
}

TEST(Environment, CubeDirectionsCoverTheSphereOnce) {
    std::vector<EnvDirection> d = cube_directions([](const glm::vec3&) { return glm::vec3(1.0f); }, 6144);
    ASSERT_EQ(d.size(), 6144u);
    double total = 0.0;
    glm::dvec3 mean(0.0);
    for (const EnvDirection& e : d) {
        total += e.radiance_solid_angle.x;
        mean += glm::dvec3(e.direction) * double(e.radiance_solid_angle.x);
        EXPECT_NEAR(glm::length(e.direction), 1.0f, 1e-6f);
    }
    EXPECT_NEAR(total, kFourPi, 1e-4); // solid angles are exact
    EXPECT_LT(glm::length(mean), 1e-4);
    // a constant environment of radiance 1 gives E = pi on a plane: the cosine-weighted sum
    double irradiance = 0.0;
    for (const EnvDirection& e : d) irradiance += std::max(0.0f, e.direction.y) * e.radiance_solid_angle.x;
    EXPECT_NEAR(irradiance, kPi, 2e-3);
    EXPECT_THROW(cube_directions([](const glm::vec3&) { return glm::vec3(1.0f); }, 3), InputError);
}

TEST(Environment, LightsJsonRoundTripsAndRejectsBadEntries) {
    std::vector<SrbfLight> lights = studio_lights(7);
    std::vector<SrbfLight> back = lights_from_json(lights_to_json(lights), "lights");
    ASSERT_EQ(back.size(), lights.size());
    for (size_t i = 0; i < lights.size(); ++i) EXPECT_NEAR(back[i].lambda, lights[i].lambda, 1e-6f);
    auto bad = [](const char* text) { return lights_from_json(nlohmann::json::parse(text), "f.json"); };
    EXPECT_THROW(bad(R"({"srbf": [{"xi": [0, 0, 0], "lambda": 1, "L": [1, 1, 1]}]})"), InputError);
    EXPECT_THROW(bad(R"({"srbf": [{"xi": [0, 1, 0], "lambda": -1, "L": [1, 1, 1]}]})"), InputError);
    EXPECT_THROW(bad(R"({"srbf": [{"xi": [0, 1, 0], "lambda": 1, "L": [1, -1, 1]}]})"), InputError);
    EXPECT_THROW(bad(R"({"srbf": []})"), InputError);
    EXPECT_THROW(bad(R"({"lights": []})"), InputError);
    EXPECT_THROW(studio_lights(0), InputError);
}

TEST(Camera, FramingKeepsEveryCornerOfTheBoundsInView) {
    StrandSet hair = generate_hair(ProceduralHair{});
    Bounds b = bounds_of(hair);
    for (float yaw : {0.0f, 25.0f, 90.0f, 200.0f})
        for (bool ortho : {false, true}) {
            Camera c;
            c.yaw_deg = yaw, c.pitch_deg = 15.0f, c.orthographic = ortho;
            frame_bounds(c, b, 4.0f / 3.0f);
            glm::mat4 vp = c.projection(4.0f / 3.0f) * c.view();
            float widest = 0.0f;
            for (int i = 0; i < 8; ++i) {
                glm::vec4 p = vp * glm::vec4((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                                             (i & 4) ? b.max.z : b.min.z, 1.0f);
                glm::vec3 ndc = glm::vec3(p) / p.w;
                EXPECT_LE(std::abs(ndc.x), 1.0f);
                EXPECT_LE(std::abs(ndc.y), 1.0f);
                EXPECT_LE(std::abs(ndc.z), 1.0f); // inside near and far
                widest = std::max({widest, std::abs(ndc.x), std::abs(ndc.y)});
            }
            EXPECT_GT(widest, 0.8f) << "the bounds should fill the view, yaw " << yaw;
        }
}

TEST(ProceduralHair, DeterministicCountsAndErrors) {
    ProceduralHair spec;
    spec.strands = 300, spec.segments = 9;
    StrandSet a = generate_hair(spec), b = generate_hair(spec);
    EXPECT_EQ(a.strand_count(), 300u);
    EXPECT_EQ(a.segment_count(), 2700u);
    EXPECT_EQ(a.points, b.points);
    spec.seed = 2;
    EXPECT_NE(generate_hair(spec).points, a.points);
    spec.style = "mohawk";
    EXPECT_THROW(generate_hair(spec), InputError);
    std::vector<glm::vec3> t = strand_tangents(a);
    for (const glm::vec3& v : t) EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f);
}

TEST(Scene, OverridesReachTheirKeysAndUnknownKeysAreNamed) {
    nlohmann::json j = read_scene_file(default_scene_path());
    apply_override(j, "eta=1.6");
    apply_override(j, "sigma_a=0.3,0.5,1.2");
    apply_override(j, "render.exposure=1.5");
    apply_override(j, "camera.yaw_deg=40");
    apply_override(j, "hair.procedural.strands=200");
    apply_override(j, "render.tone_curve=reinhard");
    const std::string scenes = default_scene_path().substr(0, default_scene_path().find_last_of('/'));
    Scene s = build_scene(j, scenes);
    EXPECT_DOUBLE_EQ(s.params.eta, 1.6);
    EXPECT_DOUBLE_EQ(s.params.sigma_a[2], 1.2);
    EXPECT_FLOAT_EQ(s.render.exposure, 1.5f);
    EXPECT_FLOAT_EQ(s.camera.yaw_deg, 40.0f);
    EXPECT_EQ(s.hair.strand_count(), 200u);
    EXPECT_EQ(s.render.tone_curve, ToneCurve::Reinhard);
    EXPECT_TRUE(s.render.multiple_scattering);                    // the default scene's shading.multiple_scattering
    EXPECT_EQ(int(s.render.tone_curve), sl::HS_TONEMAP_REINHARD); // the value the shader receives
    auto message = [&](const std::string& a) {
        nlohmann::json k = j;
        try {
            apply_override(k, a);
            build_scene(k, scenes);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("nosuch=1").find("unknown parameter 'nosuch'"), std::string::npos);
    EXPECT_NE(message("render.nosuch=1").find("known under render"), std::string::npos);
    EXPECT_NE(message("eta").find("key=value"), std::string::npos);
    EXPECT_NE(message("eta=9").find("eta"), std::string::npos);
    EXPECT_NE(message("render.samples=0").find("render.samples"), std::string::npos);
    EXPECT_NE(message("camera.pitch_deg=95").find("pitch"), std::string::npos);
    EXPECT_NE(message("render.method=magic").find("magic"), std::string::npos);
    EXPECT_NE(message("eta=abc").find("\"abc\""), std::string::npos) << message("eta=abc");
    EXPECT_NE(message("render.exposure=bright").find("render.exposure must be a number (got \"bright\")"),
              std::string::npos);
}

} // namespace
} // namespace hairshade
