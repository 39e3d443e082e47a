// `hairshade render --method directional | kajiya-kay` (issue 16's baselines): each renders a finite, non-negative
// image of the self-shadowed head, darker for darker hair, near xu's for the directional lights; the scene key takes
// them too, and a misspelt name exits 2.
#include <gtest/gtest.h>

#include "cli_run.h"

#include <cmath>
#include <string>

#include "image/image.h"

namespace hairshade {
namespace {

using namespace cli_test;

// A small self-shadowed head with its head, 4 lights of the studio map, no background: the mean is over hair and head.
const std::string kScene = "--width 64 --height 48 --set hair.procedural.strands=400 --set hair.procedural.segments=8 "
                           "--set render.background=false --set lights.count=4 --shadows --quiet";

// Renders `method` with `sets` (linear EXR) and returns the image's mean, checking every value finite and >= 0.
double rendered_mean(const std::string& name, const std::string& method_args, const std::string& sets) {
    const fs::path dir = fresh_dir("baseline_cli", name);
    const fs::path out = dir / "x.exr";
    CliRun r = run_hairshade("render " + kScene + " " + method_args + " " + sets + " --out " + out.string(), dir);
    EXPECT_EQ(r.code, 0) << r.err;
    if (!fs::exists(out)) return -1.0;
    Image im = read_image(out.string());
    double sum = 0.0;
    for (float v : im.pixels) {
        EXPECT_TRUE(std::isfinite(v) && v >= 0.0f) << name << ": " << v;
        sum += v;
    }
    return sum / double(im.pixels.size());
}

std::string sigma_of(double eumelanin) { // the default brown (1.3) scaled, as scripts/pareto_report.py does
    double k = eumelanin / 1.3;
    return "--set sigma_a=" + std::to_string(0.54 * k) + "," + std::to_string(0.91 * k) + "," +
           std::to_string(1.78 * k);
}

TEST(BaselineMethodsCli, RenderFiniteImagesDarkerForDarkerHair) {
    for (const std::string method : {"directional", "kajiya-kay"}) {
        double blond = rendered_mean(method + "_blond", "--method " + method, sigma_of(0.3));
        double brown = rendered_mean(method + "_brown", "--method " + method, sigma_of(1.3));
        double black = rendered_mean(method + "_black", "--method " + method, sigma_of(8.0));
        std::printf("[ baselines ] %s: blond %.4g brown %.4g black %.4g\n", method.c_str(), blond, brown, black);
        EXPECT_GT(black, 0.0) << method;
        EXPECT_GT(brown, black) << method;
        EXPECT_GT(blond, brown) << method;
    }
}

// The directional lights see the same exact S as the convolution and differ only by the light's width: near xu's
// image in total (4 lights of the studio map), which a wrong power or a wrong S would not be.
TEST(BaselineMethodsCli, DirectionalIsNearXuInTotal) {
    double xu = rendered_mean("xu", "--method xu", "");
    double directional = rendered_mean("directional", "--set render.method=directional", "");
    std::printf("[ baselines ] mean: xu %.4g directional %.4g\n", xu, directional);
    EXPECT_GT(directional, 0.7 * xu);
    EXPECT_LT(directional, 1.3 * xu);
}

TEST(BaselineMethodsCli, AMisspeltMethodExits2) {
    for (const std::string args : {"--method kajiya_kay", "--set render.method=directonal"}) {
        const fs::path dir = fresh_dir("baseline_cli", "bad");
        CliRun r = run_hairshade("render " + kScene + " " + args + " --out " + (dir / "x.png").string(), dir);
        EXPECT_EQ(r.code, 2) << args << ": " << r.err;
        EXPECT_FALSE(fs::exists(dir / "x.png")) << args;
    }
}

} // namespace
} // namespace hairshade
