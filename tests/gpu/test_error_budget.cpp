// render.error_budget: scenes whose right choice differs (black hair, blond hair, a distant view) each get a
// different configuration, cheaper than the full one and within the budget in the probe; a budget of 0 is the
// full configuration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gpu/gl_context.h"
#include "input_error.h"
#include "scene/error_budget.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

// A small shadowed, dual-scattering head under 8 studio lights at 64 x 48: the probe is the scene's size.
nlohmann::json small_scene(double eumelanin) {
    nlohmann::json j = {
        {"hair",
         {{"procedural", {{"style", "head"}, {"strands", 800}, {"segments", 12}, {"radius", 0.04}, {"wave", 0.6}}},
          {"melanin", {{"eumelanin", eumelanin}}}}},
        {"lights", {{"preset", "studio"}, {"count", 8}}},
        {"camera", {{"yaw_deg", 25}, {"pitch_deg", 8}, {"fov_deg", 30}}},
        {"shadows", {{"enabled", true}}},
        {"shading", {{"multiple_scattering", true}}},
        {"render", {{"width", 64}, {"height", 48}, {"samples", 4}}},
    };
    return j;
}

BudgetChoice choose(const nlohmann::json& j, double budget, const char* name) {
    Scene s = build_scene(j, ".");
    BudgetChoice c = choose_within_budget(s, j["lights"], budget, [&](const std::string& line, double) {
        std::printf("[ %-8s ] %s\n", name, line.c_str() + std::string(kProgressLine).size());
    });
    std::printf("[ %-8s ] %s\n", name, c.summary().c_str());
    return c;
}

void expect_cheaper_within_budget(const BudgetChoice& c) {
    EXPECT_FALSE(c.assignments().empty()) << c.summary();
    EXPECT_LT(c.relative_cost, 1.0) << c.summary();
    EXPECT_LE(c.error, c.allowance) << c.summary();
    // the choice is the last trial kept, and its error is the one measured for it; every trial is allowed the
    // budget, and the level of detail's the budget plus the noise floor measured before it
    const BudgetTrial* last = nullptr;
    for (const BudgetTrial& t : c.trials) {
        if (t.label == "full") continue;
        if (t.accepted) last = &t;
        bool visibility = t.label.rfind("level of detail", 0) == 0;
        if (visibility) {
            ASSERT_GE(c.noise_floor, 0.0) << "the level of detail was tried without a noise floor";
        }
        EXPECT_DOUBLE_EQ(t.allowance, c.budget + (visibility ? c.noise_floor : 0.0)) << t.label;
        if (visibility) {
            EXPECT_DOUBLE_EQ(t.block_allowance, c.budget + c.block_noise_floor) << t.label;
        } else {
            EXPECT_TRUE(std::isinf(t.block_allowance)) << t.label;
        }
        bool within = t.error <= t.allowance && t.block_error <= t.block_allowance;
        EXPECT_EQ(t.accepted, within) << t.label;
    }
    ASSERT_NE(last, nullptr);
    EXPECT_DOUBLE_EQ(last->error, c.error);
    EXPECT_DOUBLE_EQ(last->allowance, c.allowance);
}

class ErrorBudget : public ::testing::Test {
protected:
    void SetUp() override { ctx_ = create_headless_context(Backend::Auto); }
    std::unique_ptr<GlContext> ctx_;
};

TEST_F(ErrorBudget, BlackBlondAndDistantHairGetDifferentCheaperChoices) {
    const double budget = 0.05;
    BudgetChoice black = choose(small_scene(8.0), budget, "black");
    BudgetChoice blond = choose(small_scene(0.3), budget, "blond");
    nlohmann::json far = small_scene(1.3);
    far["camera"]["distance"] = 600.0; // the head a few pixels across: fibres far below a pixel
    BudgetChoice distant = choose(far, budget, "distant");
    expect_cheaper_within_budget(black);
    expect_cheaper_within_budget(blond);
    expect_cheaper_within_budget(distant);

    // black hair: TT and TRT barely show through its absorption, and neither does its multiple scattering
    EXPECT_TRUE(black.chosen.lobe_gains.y == 0.0f || black.chosen.lobe_gains.z == 0.0f) << black.summary();
    EXPECT_FALSE(black.chosen.multiple_scattering) << black.summary();
    // blond: multiple scattering carries much of its light, and is kept; its TT too (48% of the probe). Its
    // TRT was kept too until the extinction's calibration (0.6 to 0.9) moved light from the single scattering's
    // lobes to the dual term: TRT off is now 4.8% from the full probe, within the 5% budget, and switched off
    EXPECT_TRUE(blond.chosen.multiple_scattering) << blond.summary();
    EXPECT_GT(blond.chosen.lobe_gains.y, 0.0f) << blond.summary();
    // far away the fibres are far below half a pixel, so the level of detail is tried, after every shading step;
    // the full configuration's own pixels are then a sampling of sub-pixel coverage (its noise floor, measured
    // 43% per probe pixel and 29% over 4x4 blocks), and drawing a quarter of the strands, widened, differs from
    // it by less than the same view panned by a few fibre widths does: it is kept, and pays most of the frame
    ASSERT_GT(distant.noise_floor, 0.0) << distant.summary();
    ASSERT_GT(distant.block_noise_floor, 0.0) << distant.summary();
    EXPECT_LT(distant.block_noise_floor, distant.noise_floor) << "the blocks average the pixels' noise";
    EXPECT_EQ(distant.trials.back().label.rfind("level of detail", 0), 0u) << distant.summary();
    EXPECT_GT(distant.chosen.lod_min_width_px, 0.0f) << distant.summary();
    EXPECT_LT(distant.chosen.lod_min_width_px, 0.5f) << "the strands drawn are still far below a pixel";
    // a scene whose fibres are wider than half a pixel never tries it, and measures no floor
    nlohmann::json near = small_scene(1.3);
    near["render"]["width"] = 128, near["render"]["height"] = 96;
    near["hair"]["procedural"]["strands"] = 200;
    near["hair"]["procedural"]["radius"] = 0.4; // about 1.4 pixels wide
    BudgetChoice close_up = choose(near, budget, "close-up");
    EXPECT_LT(close_up.noise_floor, 0.0) << close_up.summary();
    for (const BudgetTrial& t : close_up.trials) {
        EXPECT_NE(t.label.rfind("level of detail", 0), 0u) << close_up.summary();
    }
    // brown hair far away: its TT still shows, unlike black hair's
    EXPECT_GT(distant.chosen.lobe_gains.y, 0.0f) << distant.summary();
    EXPECT_EQ(black.full.lod_min_width_px, 0.0f);
    // three different choices
    EXPECT_NE(black.assignments(), blond.assignments());
    EXPECT_NE(black.assignments(), distant.assignments());
    EXPECT_NE(blond.assignments(), distant.assignments());
}

TEST_F(ErrorBudget, ZeroIsTheFullConfigurationAndABadBudgetIsRefused) {
    nlohmann::json j = small_scene(1.3);
    Scene s = build_scene(j, ".");
    BudgetChoice c = choose_within_budget(s, j["lights"], 0.0);
    EXPECT_TRUE(c.trials.empty());
    EXPECT_TRUE(c.assignments().empty());
    EXPECT_EQ(c.chosen.lights, 8);
    EXPECT_EQ(c.chosen.max_shades, s.render.max_shades);
    EXPECT_TRUE(c.chosen.multiple_scattering);
    EXPECT_EQ(c.chosen.lobe_gains, glm::vec3(1.0f));
    for (double bad : {-0.1, 1.5, std::nan("")}) {
        EXPECT_THROW(choose_within_budget(s, j["lights"], bad), InputError) << bad;
    }
    // the scene key: out of range, or not a number
    for (const char* bad :
         {"render.error_budget=-0.1", "render.error_budget=2", "render.error_budget=nan", "render.error_budget=lots"}) {
        nlohmann::json k = j;
        apply_override(k, bad);
        EXPECT_THROW(build_scene(k, "."), InputError) << bad;
    }
}

TEST(ErrorBudgetChoice, AssignmentsTurnTheFullConfigurationIntoTheChosenOne) {
    BudgetChoice c;
    c.full.lights = 16, c.full.max_shades = 4, c.full.multiple_scattering = true;
    c.chosen = c.full;
    EXPECT_TRUE(c.assignments().empty());
    c.chosen.lights = 4, c.chosen.method = ShadingMethod::Table, c.chosen.max_shades = 1;
    c.chosen.lobe_gains = {1.0f, 0.0f, 1.0f}, c.chosen.multiple_scattering = false, c.chosen.lod_min_width_px = 1.0f;
    c.chosen.shadow_resolution = 48;
    std::vector<std::string> want = {"lights.count=4",
                                     "render.method=table",
                                     "render.max_shades=1",
                                     "render.lod_min_width_px=1",
                                     "render.lobe_gains=[1,0,1]",
                                     "shading.multiple_scattering=false",
                                     "shadows.resolution=48"};
    EXPECT_EQ(c.assignments(), want);
    // each is a scene key the scene file takes
    nlohmann::json j = small_scene(1.3);
    for (const std::string& a : c.assignments()) apply_override(j, a);
    EXPECT_EQ(j["render"]["lobe_gains"], nlohmann::json::parse("[1,0,1]"));
    EXPECT_EQ(j["lights"]["count"], 4);
}

TEST(ErrorBudgetChoice, TheDefaultStepsAreInTheMeasuredCostOrder) {
    std::vector<BudgetStep> steps = default_budget_steps();
    ASSERT_GE(steps.size(), 8u);
    double previous = 0.0;
    for (const BudgetStep& s : steps) {
        double best = 1.0;
        for (const BudgetAlternative& a : s.alternatives) {
            EXPECT_GT(a.cost_factor, 0.0) << a.label;
            EXPECT_LE(a.cost_factor, 1.0) << a.label;
            best = std::min(best, a.cost_factor);
        }
        bool visibility = changes_visibility(s);
        // the level of detail last, after every step that leaves the strands as they are
        if (visibility) {
            EXPECT_EQ(&s, &steps.back()) << s.knob;
            continue;
        }
        EXPECT_GE(best, previous) << s.knob;
        previous = best;
    }
    EXPECT_EQ(steps.back().knob, "level of detail");
}

} // namespace
} // namespace hairshade
