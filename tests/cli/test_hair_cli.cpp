// `hairshade render --hair`: the bundled .hair file, a .data file, procedural styles; bad hair files exit 2 and write nothing.
#include <gtest/gtest.h>

#include "cli_run.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "image/image.h"

namespace hairshade {
namespace {

using namespace cli_test;

const std::string kBundledHair = std::string(HAIRSHADE_SOURCE_DIR) + "/data/hair/curly.hair";
const std::string kSmall = "--width 64 --height 48 --quiet";

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("hair_cli", name); }

void expect_rendered(const CliRun& r, const fs::path& file) {
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("64x48"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_EQ(entries_of(file.parent_path()), std::vector<std::string>{file.filename().string()});
}

TEST(HairCli, RendersTheBundledHairFile) {
    const fs::path dir = fresh_dir("bundled");
    const fs::path file = dir / "x.png";
    CliRun r = run_hairshade("render --hair " + kBundledHair + " " + kSmall + " --out " + file.string(), dir);
    expect_rendered(r, file);
    EXPECT_NE(r.out.find("1000 strands, 32000 segments"), std::string::npos) << r.out;
}

TEST(HairCli, AHairPathIsRelativeToTheWorkingDirectory) {
    const fs::path dir = fresh_dir("relative");
    const fs::path file = dir / "x.png";
    CliRun r = run_hairshade("render --hair data/hair/curly.hair " + kSmall + " --out " + file.string(), dir,
                             "cd " + std::string(HAIRSHADE_SOURCE_DIR) + " &&");
    expect_rendered(r, file);
}

TEST(HairCli, RendersAUscDataFileAndWarnsOfOnePointStrands) {
    const fs::path dir = fresh_dir("usc");
    const fs::path data = dir.parent_path() / "usc_input.data";
    {
        // 30 strands falling from a ring, every third of them a single point
        std::vector<unsigned char> bytes;
        auto put = [&](const void* p, size_t n) {
            bytes.insert(bytes.end(), (const unsigned char*)p, (const unsigned char*)p + n);
        };
        int32_t strands = 30;
        put(&strands, 4);
        for (int k = 0; k < strands; ++k) {
            int32_t n = k % 3 == 0 ? 1 : 12;
            put(&n, 4);
            for (int i = 0; i < n; ++i) {
                float p[3] = {0.1f * float(k % 10), -0.05f * float(i), 0.1f * float(k / 10)};
                put(p, 12);
            }
        }
        std::ofstream(data, std::ios::binary).write((const char*)bytes.data(), std::streamsize(bytes.size()));
    }
    const fs::path file = dir / "x.png";
    CliRun r = run_hairshade("render --hair " + data.string() + " " + kSmall + " --out " + file.string(), dir);
    expect_rendered(r, file);
    EXPECT_NE(r.out.find("20 strands"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("warning: hair file " + data.string() + ": skipped 10 of 30 strands that have a single point"),
              std::string::npos)
        << r.err;
}

TEST(HairCli, RendersTheProceduralStyles) {
    for (const char* style : {"straight", "wavy", "curly"}) {
        SCOPED_TRACE(style);
        const fs::path dir = fresh_dir(std::string("procedural_") + style);
        const fs::path file = dir / "x.png";
        CliRun r = run_hairshade(std::string("render --hair procedural:") + style + " " + kSmall +
                                     " --set hair.procedural.strands=300 --set hair.procedural.segments=16 --out " +
                                     file.string(),
                                 dir);
        expect_rendered(r, file);
        EXPECT_NE(r.out.find("300 strands"), std::string::npos) << r.out;
    }
}

TEST(HairCli, BadHairFilesExitTwoNameTheFileAndWriteNothing) {
    const fs::path inputs = fresh_dir("bad_inputs");
    std::ofstream(inputs / "garbage.hair")
        << "this is not a hair file, but it is long enough to hold a header of 128 bytes, "
           "so the magic is what is wrong with it............................";
    std::ofstream(inputs / "short.hair") << "HAIR";
    std::ofstream(inputs / "hair.obj") << "v 0 0 0";
    struct Case {
        const char* name;
        std::string hair;
        const char* problem;
    };
    const Case cases[] = {
        {"bad_magic", (inputs / "garbage.hair").string(), "bad magic"},
        {"truncated", (inputs / "short.hair").string(), "truncated header"},
        {"missing", (inputs / "missing.data").string(), "cannot open"},
        {"unknown_extension", (inputs / "hair.obj").string(), "unknown extension"},
        {"unknown_style", "procedural:mohawk", "unknown procedural hair style 'mohawk'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path dir = fresh_dir(c.name);
        CliRun r = run_hairshade("render --hair " + c.hair + " " + kSmall + " --out " + (dir / "x.png").string(), dir);
        EXPECT_EQ(r.code, 2) << r.err;
        if (c.hair.rfind("procedural:", 0) != 0) {
            EXPECT_NE(r.err.find("hair file " + c.hair + ": "), std::string::npos) << r.err;
        }
        EXPECT_NE(r.err.find(c.problem), std::string::npos) << "expected \"" << c.problem << "\" in: " << r.err;
        EXPECT_TRUE(entries_of(dir).empty()) << "the output folder should stay empty";
    }
}

// Pixels of the hair over a black background (render.background false): any channel above 0.01.
size_t lit_pixels(const Image& img) {
    size_t n = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) n += std::max({img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)}) > 0.01f;
    return n;
}

const std::string kNoBackground = " --set render.background=false --set lights.count=4";

// data/hair/straight_zup.hair is procedural:straight (64 strands, 8 segments, seed 3, radius 0.05) made z-up,
// ten times larger and 1500 up: seated with hair.up_axis z it renders as the style itself does.
TEST(HairCli, AZUpFileRendersSeatedAsItsProceduralStyle) {
    const fs::path dir = fresh_dir("zup");
    const std::string zup = std::string(HAIRSHADE_SOURCE_DIR) + "/data/hair/straight_zup.hair";
    CliRun seated = run_hairshade("render --hair " + zup + " --set hair.up_axis=z" + kNoBackground + " " + kSmall +
                                      " --out " + (dir / "seated.exr").string(),
                                  dir);
    ASSERT_EQ(seated.code, 0) << seated.err;
    EXPECT_EQ(seated.err.find("warning"), std::string::npos) << seated.err;
    CliRun side = run_hairshade(
        "render --hair " + zup + kNoBackground + " " + kSmall + " --out " + (dir / "side.exr").string(), dir);
    ASSERT_EQ(side.code, 0) << side.err;
    EXPECT_NE(side.err.find("set hair.up_axis z"), std::string::npos) << side.err;
    CliRun style = run_hairshade("render --hair procedural:straight --set hair.procedural.strands=64 "
                                 "--set hair.procedural.segments=8 --set hair.procedural.seed=3 "
                                 "--set hair.procedural.radius=0.05" +
                                     kNoBackground + " " + kSmall + " --out " + (dir / "style.exr").string(),
                                 dir);
    ASSERT_EQ(style.code, 0) << style.err;
    Image a = read_image((dir / "seated.exr").string()), b = read_image((dir / "style.exr").string());
    EXPECT_GT(lit_pixels(a), 300u);
    EXPECT_LT(relative_difference(a, b).l1, 0.05) << "seated where the style grows";
    EXPECT_GT(relative_difference(read_image((dir / "side.exr").string()), b).l1, 0.3) << "on its side";
}

TEST(HairCli, BadSeatingValuesExitTwo) {
    const fs::path dir = fresh_dir("bad_seating");
    for (const char* bad : {"hair.up_axis=x", "hair.scale=0", "hair.scale=NaN", "hair.placement=head",
                            "hair.rotation=1,2", "hair.children.clump=2"}) {
        SCOPED_TRACE(bad);
        CliRun r = run_hairshade("render --hair " + kBundledHair + " --set " + bad + " " + kSmall + " --out " +
                                     (dir / "x.png").string(),
                                 dir);
        EXPECT_EQ(r.code, 2) << r.err;
        EXPECT_NE(r.err.find(std::string(bad).substr(0, std::string(bad).find('='))), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir / "x.png"));
    }
}

// data/hair/guides.hair: 48 guide curves (procedural:wavy, 16 segments); with children the hair fills in.
TEST(HairCli, AGuidesFileRendersWithChildren) {
    const fs::path dir = fresh_dir("children");
    const std::string guides = std::string(HAIRSHADE_SOURCE_DIR) + "/data/hair/guides.hair";
    CliRun bare = run_hairshade(
        "render --hair " + guides + kNoBackground + " " + kSmall + " --out " + (dir / "guides.exr").string(), dir);
    ASSERT_EQ(bare.code, 0) << bare.err;
    EXPECT_NE(bare.out.find("48 strands"), std::string::npos) << bare.out;
    CliRun full = run_hairshade("render --hair " + guides +
                                    " --set hair.children.count=16 --set hair.children.radius=1.5 "
                                    "--set hair.children.clump=0.3" +
                                    kNoBackground + " " + kSmall + " --out " + (dir / "children.exr").string(),
                                dir);
    ASSERT_EQ(full.code, 0) << full.err;
    EXPECT_NE(full.out.find("816 strands"), std::string::npos) << full.out;
    size_t before = lit_pixels(read_image((dir / "guides.exr").string()));
    size_t after = lit_pixels(read_image((dir / "children.exr").string()));
    EXPECT_GT(after, before + before / 2) << before << " -> " << after;
}

// hair.variation: per-strand melanin and beta_R factors reach the image through the strands' modifiers.
TEST(HairCli, PerStrandVariationChangesTheImage) {
    const fs::path dir = fresh_dir("variation");
    const std::string hair = "render --hair procedural:head --set hair.procedural.strands=1500 "
                             "--set hair.procedural.segments=8" +
                             kNoBackground + " " + kSmall;
    CliRun plain = run_hairshade(hair + " --out " + (dir / "plain.exr").string(), dir);
    ASSERT_EQ(plain.code, 0) << plain.err;
    CliRun varied = run_hairshade(hair + " --set hair.variation.melanin=0.8 --set hair.variation.beta_R=0.5 --out " +
                                      (dir / "varied.exr").string(),
                                  dir);
    ASSERT_EQ(varied.code, 0) << varied.err;
    CliRun again = run_hairshade(hair + " --set hair.variation.melanin=0.8 --set hair.variation.beta_R=0.5 --out " +
                                     (dir / "again.exr").string(),
                                 dir);
    ASSERT_EQ(again.code, 0) << again.err;
    Image a = read_image((dir / "plain.exr").string()), b = read_image((dir / "varied.exr").string());
    EXPECT_GT(relative_difference(a, b).l1, 0.02);
    EXPECT_EQ(relative_difference(b, read_image((dir / "again.exr").string())).l1, 0.0) << "deterministic";
    CliRun bad = run_hairshade(hair + " --set hair.variation.melanin=2 --out " + (dir / "bad.exr").string(), dir);
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("hair.variation.melanin"), std::string::npos) << bad.err;
}

} // namespace
} // namespace hairshade
