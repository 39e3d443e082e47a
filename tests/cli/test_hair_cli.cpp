// `hairshade render --hair`: the bundled .hair file, a .data file, procedural styles; bad hair files exit 2 and write nothing.
#include <gtest/gtest.h>

#include "cli_run.h"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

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

} // namespace
} // namespace hairshade
