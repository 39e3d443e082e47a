// Environment maps in the renderer: the fit cache, the map's reference directions, scene files with a map,
// and the choice of the number of lights.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "constants.h"
#include "glsl_mirror.h"
#include "gpu/gl_context.h"
#include "input_error.h"
#include "render/choose_lights.h"
#include "scene/scene_upload.h"
#include "scene/scene.h"
#include "fit/fit_cache.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

// A 128 x 64 map that is exactly two SRBFs over a dim constant.
EnvironmentMap two_light_map() {
    std::vector<SrbfLight> lights = {{glm::normalize(glm::vec3(0.4f, 0.6f, 0.7f)), 0.35f, {6.0f, 5.0f, 4.0f}},
                                     {glm::normalize(glm::vec3(-0.6f, 0.2f, -0.75f)), 0.5f, {1.0f, 1.5f, 2.5f}}};
    EnvironmentMap map;
    map.radiance =
        equirect_image([&](const glm::vec3& w) { return srbf_radiance(lights, w) + glm::vec3(0.02f); }, 128, 64);
    map.source = "two-light test map";
    return map;
}

fs::path temp_dir(const std::string& name) {
    fs::path d = fs::path(::testing::TempDir()) / ("envlights_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

TEST(FitCache, SecondFitComesFromTheCacheAndKeysFollowTheInputs) {
    EnvironmentMap map = two_light_map();
    SrbfFitOptions o;
    o.lights = 2;
    o.fit_width = 64;
    std::string dir = temp_dir("cache").string();
    bool cached = true;
    SrbfFitResult a = fit_srbf_lights_cached(map, o, dir, &cached);
    EXPECT_FALSE(cached);
    SrbfFitResult b = fit_srbf_lights_cached(map, o, dir, &cached);
    EXPECT_TRUE(cached);
    ASSERT_EQ(a.lights.size(), b.lights.size());
    for (size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_NEAR(a.lights[i].lambda, b.lights[i].lambda, 1e-6f);
        EXPECT_NEAR(a.lights[i].L.x, b.lights[i].L.x, 1e-5f * a.lights[i].L.x);
    }
    std::string key = fit_cache_key(map, o);
    EnvironmentMap rotated = map;
    rotated.rotation_deg = 30.0f;
    EXPECT_NE(fit_cache_key(rotated, o), key);
    SrbfFitOptions more = o;
    more.lights = 3;
    EXPECT_NE(fit_cache_key(map, more), key);
    EnvironmentMap brighter = map;
    brighter.radiance.pixels[100] += 1.0f;
    EXPECT_NE(fit_cache_key(brighter, o), key);
    // a damaged entry is refitted, not trusted
    std::ofstream(dir + "/" + key + ".json") << "{ not json";
    fit_srbf_lights_cached(map, o, dir, &cached);
    EXPECT_FALSE(cached);
}

TEST(EnvironmentDirections, MapBinningKeepsThePowerAndPutsItWhereTheLightIs) {
    EnvironmentMap map = two_light_map();
    std::vector<EnvDirection> dirs = cube_directions(map, 1536);
    ASSERT_EQ(dirs.size(), 1536u);
    glm::dvec3 total(0.0), expected(0.0);
    for (const EnvDirection& d : dirs) total += glm::dvec3(d.radiance_solid_angle);
    for (int y = 0; y < map.radiance.height; ++y)
        for (int x = 0; x < map.radiance.width; ++x)
            for (int c = 0; c < 3; ++c) expected[c] += map.radiance.at(x, y, c) * map.texel_solid_angle(y);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(total[c], expected[c], 1e-5 * expected[c]);
    // the brightest direction is next to the first light's centre
    size_t best = 0;
    for (size_t k = 0; k < dirs.size(); ++k)
        if (dirs[k].radiance_solid_angle.x > dirs[best].radiance_solid_angle.x) best = k;
    EXPECT_GT(glm::dot(dirs[best].direction, glm::normalize(glm::vec3(0.4f, 0.6f, 0.7f))), 0.99f);
}

TEST(SceneEnvironment, AMapIsFittedAndItsErrorsAreNamed) {
    setenv("HAIRSHADE_CACHE_DIR", temp_dir("scene_cache").c_str(), 1);
    nlohmann::json j = read_scene_file(default_scene_path());
    j["hair"]["procedural"]["strands"] = 100;
    j["lights"] = {{"env", std::string(HAIRSHADE_SOURCE_DIR) + "/data/envmaps/studio.exr"},
                   {"count", 3},
                   {"fit_width", 32},
                   {"rotation_deg", 20}};
    Scene s = build_scene(j, ".");
    ASSERT_TRUE(s.environment);
    EXPECT_EQ(s.lights.size(), 3u);
    EXPECT_FLOAT_EQ(s.environment->rotation_deg, 20.0f);
    EXPECT_NE(s.lights_description.find("fitted with 3 SRBFs"), std::string::npos);
    // the errors hair sees first, then the radiance error with what it measures
    const std::string& d = s.lights_description;
    EXPECT_LT(d.find("diffuse error"), d.find("radiance")) << d;
    EXPECT_LT(d.find("glossy"), d.find("radiance")) << d;
    EXPECT_NE(d.find("relative L2 of the map's radiance, dominated by small bright sources"), std::string::npos) << d;
    Image background = environment_background(s);
    EXPECT_EQ(background.width, s.environment->radiance.width);
    // a map wider than the background's limit (kMaxBackgroundWidth, 4096; here a limit of 16 for a small map) is
    // box-filtered down: the rotated background keeps the map's mean radiance over the sphere
    const int limit = 16;
    Image reduced = environment_background(s, limit);
    EXPECT_EQ(reduced.width, limit);
    EXPECT_EQ(reduced.height, limit / 2);
    auto sphere_mean = [](const Image& im) {
        double sum = 0.0, weight = 0.0;
        for (int y = 0; y < im.height; ++y) {
            double w = std::cos(kPi * ((y + 0.5) / im.height - 0.5));
            for (int x = 0; x < im.width; ++x) sum += w * im.at(x, y, 1), weight += w;
        }
        return sum / weight;
    };
    EXPECT_NEAR(sphere_mean(reduced), sphere_mean(background), 0.03 * sphere_mean(background));
    auto message = [&](nlohmann::json lights) {
        nlohmann::json k = j;
        k["lights"] = lights;
        try {
            build_scene(k, ".");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message({{"env", "/nowhere/map.exr"}}).find("/nowhere/map.exr"), std::string::npos);
    EXPECT_NE(message({{"env", "x.exr"}, {"preset", "studio"}}).find("one of"), std::string::npos);
    EXPECT_NE(message({{"env", std::string(HAIRSHADE_SOURCE_DIR) + "/data/envmaps/studio.exr"}, {"count", 0}})
                  .find("lights.count"),
              std::string::npos);
    EXPECT_NE(message({{"env", std::string(HAIRSHADE_SOURCE_DIR) + "/data/envmaps/studio.exr"}, {"count", "many"}})
                  .find("auto"),
              std::string::npos);
    unsetenv("HAIRSHADE_CACHE_DIR");
}

// lights.count "auto" is a step the caller passes: building the scene never renders by itself.
TEST(SceneEnvironment, AutoLightCountIsTheCallersStep) {
    setenv("HAIRSHADE_CACHE_DIR", temp_dir("scene_auto_cache").c_str(), 1);
    nlohmann::json j = read_scene_file(default_scene_path());
    j["hair"]["procedural"]["strands"] = 100;
    j["lights"] = {{"env", std::string(HAIRSHADE_SOURCE_DIR) + "/data/envmaps/studio.exr"},
                   {"count", "auto"},
                   {"fit_width", 32},
                   {"budget", 0.2}};
    try {
        build_scene(j, ".");
        ADD_FAILURE() << "lights.count \"auto\" without a step built a scene";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("auto"), std::string::npos) << e.what();
    }
    // a step that answers without rendering: the scene fits what it chose and says why
    int calls = 0;
    double budget_seen = 0.0;
    LightCountStep step = [&](const EnvironmentMap& map, const FiberParams&, double budget, const SrbfFitOptions& o,
                              const LightTrialFn& trial) {
        ++calls;
        budget_seen = budget;
        EXPECT_EQ(o.fit_width, 32);
        EXPECT_GT(map.radiance.width, 0);
        LightCountChoice c;
        c.lights = 2, c.image_error = 0.1;
        c.trials.push_back({2, 0.1, 0.0});
        if (trial) trial(c.trials.back());
        return c;
    };
    std::vector<std::string> lines;
    Scene s = build_scene(
        j, ".", [&](const std::string& stage, double) { lines.push_back(stage); }, step);
    EXPECT_EQ(calls, 1);
    EXPECT_DOUBLE_EQ(budget_seen, 0.2);
    EXPECT_EQ(s.lights.size(), 2u);
    EXPECT_NE(s.lights_description.find("N chosen"), std::string::npos) << s.lights_description;
    ASSERT_FALSE(lines.empty());
    EXPECT_EQ(lines.front().rfind("choose: N = 2", 0), 0u) << lines.front();
    unsetenv("HAIRSHADE_CACHE_DIR");
}

TEST(ChooseLights, StopsAtTheFirstCountWithinTheBudget) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    std::string cache = temp_dir("choose_cache").string();
    setenv("HAIRSHADE_CACHE_DIR", cache.c_str(), 1);
    EnvironmentMap map = two_light_map();
    SrbfFitOptions o;
    o.fit_width = 64;
    LightCountChoice c =
        choose_light_count(map, FiberParams{}, 0.5, o, {}, 384); // few directions: a test of the search
    ASSERT_FALSE(c.trials.empty());
    EXPECT_LE(c.image_error, 0.5);
    EXPECT_EQ(c.trials.back().lights, c.lights);
    for (size_t i = 0; i + 1 < c.trials.size(); ++i) EXPECT_GT(c.trials[i].image_error, 0.5); // earlier ones were over
    // a tighter budget needs at least as many lights
    LightCountChoice tight = choose_light_count(map, FiberParams{}, 0.08, o, {}, 384);
    EXPECT_GE(tight.lights, c.lights);
    for (const LightCountTrial& t : tight.trials)
        std::printf("[ choose   ] N = %d: hair error %.4f\n", t.lights, t.image_error);
    unsetenv("HAIRSHADE_CACHE_DIR");
}

} // namespace
} // namespace hairshade
