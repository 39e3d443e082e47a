// `hairshade render --method pathtrace` as a user runs it: a tiny linear EXR with rays/s and the error
// estimate printed, the same image for a seed, the scene file's render.method, and bad options (exit 2).
#include <gtest/gtest.h>

#include "cli_run.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hair/transmittance.h"
#include "image/image.h"

namespace hairshade {
namespace {

using namespace cli_test;

// A small head, few samples: a second or so.
const std::string kSmall = "render --width 40 --height 30 --set hair.procedural.strands=300 "
                           "--set hair.procedural.segments=8 --quiet ";

fs::path fresh(const std::string& name) { return cli_test::fresh_dir("pathtrace_cli", name); }

TEST(PathTraceCli, WritesALinearExrAndPrintsRaysPerSecondAndTheErrorEstimate) {
    const fs::path dir = fresh("exr");
    const fs::path file = dir / "pt.exr";
    CliRun r = run_hairshade(kSmall + "--method pathtrace --spp 4 --max-depth 2 --seed 3 --out " + file.string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("40x30 pathtrace, 4 spp"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("rays/s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("error estimate:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("relative L1 over the hair per pixel"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("over 8x8 pixel blocks' means"), std::string::npos) << r.out;
    EXPECT_EQ(entries_of(dir), std::vector<std::string>{"pt.exr"});
    Image img = read_image(file.string());
    ASSERT_EQ(img.width, 40);
    ASSERT_EQ(img.height, 30);
    double sum = 0.0;
    for (float v : img.pixels) {
        ASSERT_TRUE(std::isfinite(v) && v >= 0.0f) << v;
        sum += v;
    }
    EXPECT_GT(sum, 0.0);

    // the same seed again, and with another thread count: the same file contents; another seed differs
    const fs::path again = dir / "again.exr", other = dir / "other.exr";
    ASSERT_EQ(run_hairshade(
                  kSmall + "--method pathtrace --spp 4 --max-depth 2 --seed 3 --threads 1 --out " + again.string(), dir)
                  .code,
              0);
    ASSERT_EQ(
        run_hairshade(kSmall + "--method pathtrace --spp 4 --max-depth 2 --seed 4 --out " + other.string(), dir).code,
        0);
    EXPECT_EQ(read_image(again.string()).pixels, img.pixels);
    EXPECT_NE(read_image(other.string()).pixels, img.pixels);
}

// Where no hair is, the path tracer's camera rays see what the raster's background pass draws.
TEST(PathTraceCli, TheBackgroundIsTheRastersBackground) {
    const fs::path dir = fresh("background");
    const fs::path pt = dir / "pt.exr", xu = dir / "xu.exr";
    ASSERT_EQ(run_hairshade(kSmall + "--method pathtrace --spp 4 --pixel-filter msaa4 --out " + pt.string(), dir).code,
              0);
    ASSERT_EQ(run_hairshade(kSmall + "--method xu --out " + xu.string(), dir).code, 0);
    const Image a = read_image(pt.string()), b = read_image(xu.string());
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    double diff = 0.0, sum = 0.0;
    for (int y = 0; y < 3; ++y) // the top rows: sky above the framed head
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                diff += std::abs(a.at(x, y, c) - b.at(x, y, c));
                sum += b.at(x, y, c);
            }
    std::printf("background rows: pathtrace and xu differ by %.2e relative L1\n", diff / sum);
    EXPECT_GT(sum, 0.0);
    EXPECT_LT(diff / sum, 0.01) << "the top rows differ by " << diff / sum;
}

TEST(PathTraceCli, TheSceneKeyRenderMethodPathtraceRunsIt) {
    const fs::path dir = fresh("scene_key");
    CliRun r = run_hairshade(
        kSmall + "--set render.method=pathtrace --spp 2 --max-depth 1 --out " + (dir / "x.png").string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("pathtrace, 2 spp"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::exists(dir / "x.png"));
}

// shading.energy_conserving halves each scattering's S: at depth 1 (the hair alone, no head, no background)
// the image is half the seed model's for the same seed, bit for bit up to rounding; at depth 3 the paths
// that scatter again are halved again, so the image is less than half.
TEST(PathTraceCli, EnergyConservingHalvesEachScattering) {
    const fs::path dir = fresh("energy_conserving");
    const std::string blond = kSmall + "--set head.enabled=false --set render.background=false "
                                       "--set sigma_a=0.125,0.21,0.411 --method pathtrace --spp 4 --seed 5 ";
    auto sum_of = [&](const std::string& depth, bool conserving) {
        const fs::path out = dir / ("d" + depth + (conserving ? "_ec" : "") + ".exr");
        CliRun r =
            run_hairshade(blond + "--max-depth " + depth + (conserving ? " --set shading.energy_conserving=true" : "") +
                              " --out " + out.string(),
                          dir);
        EXPECT_EQ(r.code, 0) << r.err;
        double sum = 0.0;
        for (float v : read_image(out.string()).pixels) sum += v;
        return sum;
    };
    const double seed1 = sum_of("1", false), half1 = sum_of("1", true);
    const double seed3 = sum_of("3", false), half3 = sum_of("3", true);
    std::printf("energy conserving over the seed's model: depth 1 %.6f, depth 3 %.4f; the seed's depth 3 over its "
                "depth 1 %.3f\n",
                half1 / seed1, half3 / seed3, seed3 / seed1);
    ASSERT_GT(seed1, 0.0);
    EXPECT_NEAR(half1 / seed1, 0.5, 1e-5);
    EXPECT_GT(seed3, 1.05 * seed1); // blond: multiple scattering shows at depth 3
    EXPECT_LT(half3 / seed3, 0.49);
}

// The default extinction's calibration (engine/hair/transmittance.h): on the default scene's hair and head,
// blond, the reference (the exact S, each direction shadowed through the density volume) and the path
// tracer's single scattering with its shadow rays traced through the real fibres agree in total; the old
// default 0.6 (TT's forward light let through the fibres) made the reference 18-30% brighter.
TEST(PathTraceCli, TheDensityShadowsAtTheDefaultExtinctionMatchTheRayTracedOnes) {
    const fs::path dir = fresh("shadow_calibration");
    const std::string scene = "render --quiet --scene " + std::string(HAIRSHADE_SOURCE_DIR) +
                              "/data/scenes/default.json --width 64 --height 48 --set render.background=false "
                              "--set render.error_budget=0 --set sigma_a=0.125,0.21,0.411 ";
    auto total = [&](const std::string& args, const std::string& name) {
        const fs::path out = dir / (name + ".exr");
        CliRun r = run_hairshade(scene + args + " --out " + out.string(), dir);
        EXPECT_EQ(r.code, 0) << r.err;
        double sum = 0.0;
        for (float v : read_image(out.string()).pixels) sum += v;
        return sum;
    };
    const double traced = total("--method pathtrace --spp 32 --max-depth 1 --pixel-filter msaa4 --seed 2", "traced");
    auto reference = [&](float extinction, const std::string& name) {
        return total("--set render.method=reference --set render.reference_directions=1536 --set shadows.extinction=" +
                         std::to_string(extinction),
                     name);
    };
    const double calibrated = reference(kDefaultShadowExtinction, "default"), old = reference(0.6f, "old");
    std::printf(
        "the reference's total over the ray-traced shadows': %.3f at the default extinction %.2f, %.3f at 0.6\n",
        calibrated / traced, kDefaultShadowExtinction, old / traced);
    ASSERT_GT(traced, 0.0);
    EXPECT_NEAR(calibrated / traced, 1.0, 0.06);
    EXPECT_GT(old / traced, 1.1);
}

TEST(PathTraceCli, BadSppOrMaxDepthExitsTwoNamingItAndWritesNothing) {
    struct Case {
        const char* name;
        std::string args;
        const char* message;
    };
    const Case cases[] = {
        {"spp_zero", "--spp 0", "--spp must be a whole number 1 .. 1000000 (got \"0\")"},
        {"spp_negative", "--spp -5", "--spp must be a whole number"},
        {"spp_not_a_number", "--spp many", "(got \"many\")"},
        {"spp_fraction", "--spp 2.5", "(got \"2.5\")"},
        {"max_depth_zero", "--spp 2 --max-depth 0", "--max-depth must be a whole number 1 .. 1000 (got \"0\")"},
        {"max_depth_not_a_number", "--spp 2 --max-depth deep", "--max-depth must be a whole number"},
        {"seed_not_a_number", "--spp 2 --seed x", "--seed must be a whole number"},
        {"unknown_filter", "--spp 2 --pixel-filter gauss", "unknown pixel filter 'gauss'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path dir = fresh(c.name);
        CliRun r = run_hairshade(kSmall + "--method pathtrace " + c.args + " --out " + (dir / "x.exr").string(), dir);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected \"" << c.message << "\" in: " << r.err;
        EXPECT_TRUE(entries_of(dir).empty());
    }
    // the path tracer's options without it are a mistake, not ignored
    const fs::path dir = fresh("spp_without_pathtrace");
    CliRun r = run_hairshade(kSmall + "--method xu --spp 8 --out " + (dir / "x.exr").string(), dir);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("--spp is an option of --method pathtrace"), std::string::npos) << r.err;
    EXPECT_TRUE(entries_of(dir).empty());
}

} // namespace
} // namespace hairshade
