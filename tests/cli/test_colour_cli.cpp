// `hairshade render` with issue 15's hair keys on the sheet (vertical strands, roots at the top): a root-to-tip
// gradient changes only the part of the strands past its start, pheomelanin and a dye redden, and each key at
// its default leaves the image bit for bit.
#include <gtest/gtest.h>

#include "cli_run.h"

#include <cmath>
#include <fstream>
#include <string>

#include "image/image.h"

namespace hairshade {
namespace {

using namespace cli_test;

const char* kSheet = R"({
  "hair": {"procedural": {"style": "sheet", "strands": 400, "segments": 16, "radius": 0.02, "seed": 1}},
  "lights": {"preset": "studio", "count": 3},
  "camera": {"yaw_deg": 0, "pitch_deg": 0, "fov_deg": 30},
  "params": {"sigma_a": [0.15, 0.25, 0.45]},
  "render": {"samples": 4, "max_shades": 1, "width": 64, "height": 48, "background": false}
})";

// The sheet rendered (linear EXR) with `sets` in `dir`.
Image render_sheet(const fs::path& dir, const std::string& name, const std::string& sets) {
    std::ofstream(dir / "sheet.json") << kSheet;
    const fs::path out = dir / (name + ".exr");
    CliRun r = run_hairshade(
        "render --scene " + (dir / "sheet.json").string() + " " + sets + " --quiet --out " + out.string(), dir);
    EXPECT_EQ(r.code, 0) << r.err;
    return fs::exists(out) ? read_image(out.string()) : Image();
}

// The mean of channel c (or of all three for c = 3) over rows [y0, y1), columns 16 .. 48 (the sheet).
double mean(const Image& im, int y0, int y1, int c) {
    double sum = 0.0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 16; x < 48; ++x)
            for (int k = 0; k < 3; ++k)
                if (c == 3 || k == c) sum += im.at(x, y, k), ++n;
    return sum / n;
}

TEST(ColourCli, GradientPheomelaninAndDyeChangeTheImageAsTheySay) {
    const fs::path dir = fresh_dir("colour_cli", "sheet");
    Image base = render_sheet(dir, "base", "");
    ASSERT_EQ(base.width, 64);
    ASSERT_EQ(base.height, 48);
    // defaults: bit for bit
    Image same = render_sheet(dir, "same", "--set hair.gradient.melanin=1 --set hair.dye=0,0,0");
    EXPECT_EQ(same.pixels, base.pixels) << "default gradient and dye changed the image";
    // a gradient to 0.1 x sigma_a at the tip from half way: the roots' half as it was, the tips lighter
    Image graded = render_sheet(dir, "graded", "--set hair.gradient.melanin=0.1 --set hair.gradient.start=0.5");
    double root_change = 0.0;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) root_change += std::abs(graded.at(x, y, c) - base.at(x, y, c));
    EXPECT_EQ(root_change, 0.0) << "the gradient changed the roots' half";
    // blond hair at 64x48, measured: the tips (rows 38 .. 46) 1.12x, half way down the gradient 1.05x
    const double tips = mean(graded, 38, 46, 3) / mean(base, 38, 46, 3);
    const double middle = mean(graded, 26, 34, 3) / mean(base, 26, 34, 3);
    EXPECT_GT(tips, 1.08) << "the tips are not lighter";
    EXPECT_GT(middle, 1.0) << "the gradient's middle is not lighter";
    EXPECT_GT(tips, middle + 0.03) << "no gradient toward the tips";
    // pheomelanin reddens: red over blue rises against eumelanin alone of about the same darkness (hair.melanin
    // replaces the scene's sigma_a)
    Image eu = render_sheet(dir, "eu", "--set hair.melanin.eumelanin=1.3");
    Image red = render_sheet(dir, "red", "--set hair.melanin.eumelanin=0.3 --set hair.melanin.pheomelanin=1.5");
    double eu_ratio = mean(eu, 4, 44, 0) / mean(eu, 4, 44, 2), red_ratio = mean(red, 4, 44, 0) / mean(red, 4, 44, 2);
    EXPECT_GT(red_ratio, 1.06 * eu_ratio) // measured 1.11x
        << "pheomelanin did not redden (R/B " << red_ratio << " vs " << eu_ratio << ")";
    // a dye absorbing blue: blue falls, red stays (the red channel's absorption is unchanged)
    Image dyed = render_sheet(dir, "dyed", "--set hair.dye=0,0,1.5");
    EXPECT_LT(mean(dyed, 4, 44, 2), 0.8 * mean(base, 4, 44, 2)) << "the dye did not absorb blue"; // measured 0.65x
    EXPECT_NEAR(mean(dyed, 4, 44, 0), mean(base, 4, 44, 0), 0.02 * mean(base, 4, 44, 0)) << "the dye changed red";
}

// table: points the gradient leaves at 1 take the table, the others xu in the same pass (as painted strands do)
TEST(ColourCli, TableShadesGradedPointsByXuAndTheRestByTheTable) {
    const fs::path dir = fresh_dir("colour_cli", "table");
    Image table = render_sheet(dir, "table", "--method table");
    Image xu = render_sheet(dir, "xu", "");
    Image graded =
        render_sheet(dir, "graded", "--method table --set hair.gradient.melanin=0.1 --set hair.gradient.start=0.5");
    Image xu_graded = render_sheet(dir, "xu_graded", "--set hair.gradient.melanin=0.1 --set hair.gradient.start=0.5");
    ASSERT_EQ(graded.width, 64);
    double root_change = 0.0, tip_from_xu = 0.0, tip_table_vs_xu = 0.0;
    for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) {
                if (y < 20) root_change += std::abs(graded.at(x, y, c) - table.at(x, y, c));
                if (y >= 38 && y < 46) {
                    tip_from_xu += std::abs(graded.at(x, y, c) - xu_graded.at(x, y, c));
                    tip_table_vs_xu += std::abs(table.at(x, y, c) - xu.at(x, y, c));
                }
            }
    EXPECT_EQ(root_change, 0.0) << "the table's roots changed";
    EXPECT_GT(tip_table_vs_xu, 0.0) << "table and xu agree exactly: the comparison below says nothing";
    EXPECT_EQ(tip_from_xu, 0.0) << "graded tips under table are not xu's";
    // the graded tips are xu's, so lighter than xu's ungraded ones (table's own differ from xu's)
    EXPECT_GT(mean(graded, 38, 46, 3), 1.08 * mean(xu, 38, 46, 3)) << "the tips are not lighter";
}

} // namespace
} // namespace hairshade
