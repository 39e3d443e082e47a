// `hairshade fit-env` as a user runs it: a lights file with the fit's errors, and bad input (message, exit 2, no file).
#include <gtest/gtest.h>

#include "cli_run.h"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "image/image.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"

namespace hairshade {
namespace {

using namespace cli_test;

fs::path fresh_dir(const std::string& name) { return cli_test::fresh_dir("fit_env_cli", name); }
CliRun run_fit_env(const std::string& args, const fs::path& dir) { return run_hairshade("fit-env " + args, dir); }

// A small map of three coloured lights, written as EXR into `dir`.
fs::path write_small_map(const fs::path& dir, int width = 64, int height = 32) {
    const std::vector<SrbfLight> lights = {{glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f)), 0.3f, {6.0f, 5.0f, 4.0f}},
                                           {glm::normalize(glm::vec3(-0.7f, 0.1f, 0.5f)), 0.5f, {1.0f, 2.0f, 3.0f}},
                                           {glm::normalize(glm::vec3(0.2f, -0.9f, 0.3f)), 0.8f, {0.5f, 0.4f, 0.2f}}};
    const fs::path file = dir / "map.exr";
    write_image(file.string(),
                equirect_image([&](const glm::vec3& w) { return srbf_radiance(lights, w); }, width, height));
    return file;
}

TEST(FitEnvCli, WritesLightsWithTheFitsErrorsAndAPreview) {
    const fs::path in = fresh_dir("ok_in"), dir = fresh_dir("ok");
    const fs::path map = write_small_map(in), out = dir / "lights.json", preview = dir / "fit.exr";
    const CliRun r = run_fit_env(
        "--in " + map.string() + " --lights 3 --seed 7 --out " + out.string() + " --preview " + preview.string(), dir);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("optimise"), std::string::npos) << "progress on stderr: " << r.err;
    EXPECT_NE(r.out.find(out.string()), std::string::npos) << r.out;
    // the summary leads with the errors hair sees and says what the radiance error measures
    EXPECT_LT(r.out.find("diffuse error"), r.out.find("radiance")) << r.out;
    EXPECT_NE(r.out.find("relative L2 of the map's radiance, dominated by small bright sources"), std::string::npos)
        << r.out;
    EXPECT_EQ(entries_of(dir), (std::vector<std::string>{"fit.exr", "lights.json"})) << "no temporary files left";

    const nlohmann::json j = nlohmann::json::parse(slurp(out));
    ASSERT_TRUE(j.contains("srbf") && j["srbf"].is_array());
    EXPECT_EQ(j["srbf"].size(), 3u);
    EXPECT_EQ(lights_from_json(j, out.string()).size(), 3u) << "the renderer's reader takes the file as it is";
    ASSERT_TRUE(j.contains("fit") && j["fit"].is_object());
    const nlohmann::json& fit = j["fit"];
    EXPECT_EQ(fit.at("lights").get<int>(), 3);
    EXPECT_EQ(fit.at("seed").get<int>(), 7);
    EXPECT_EQ(fit.at("source").get<std::string>(), map.string());
    for (const char* key : {"radiance_rel_l2", "diffuse_rel_error", "glossy_rel_error", "seconds"}) {
        ASSERT_TRUE(fit.contains(key) && fit[key].is_number()) << key;
        EXPECT_GE(fit[key].get<double>(), 0.0) << key;
    }
    EXPECT_LT(fit["radiance_rel_l2"].get<double>(), 0.05) << "three lights fitted with three";

    const Image p = read_image(preview.string());
    EXPECT_EQ(p.width, 64);
    EXPECT_EQ(p.height, 32);
}

void expect_refused(const CliRun& r, const fs::path& dir, const std::string& message) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_TRUE(entries_of(dir).empty()) << "nothing may be written";
}

TEST(FitEnvCli, RefusesLightCountsOutsideOneTo128) {
    const fs::path in = fresh_dir("count_in"), dir = fresh_dir("count");
    const fs::path map = write_small_map(in);
    for (const char* n : {"0", "129", "-3", "many"})
        expect_refused(
            run_fit_env("--in " + map.string() + " --lights " + n + " --out " + (dir / "l.json").string(), dir), dir,
            "--lights");
}

TEST(FitEnvCli, RefusesAMissingMap) {
    const fs::path dir = fresh_dir("missing");
    const std::string missing = (dir.parent_path() / "no_such_map.exr").string();
    expect_refused(run_fit_env("--in " + missing + " --lights 4 --out " + (dir / "l.json").string(), dir), dir,
                   missing);
}

TEST(FitEnvCli, RefusesAMapThatIsNotTwoToOne) {
    const fs::path in = fresh_dir("shape_in"), dir = fresh_dir("shape");
    const fs::path map = write_small_map(in, 48, 32);
    expect_refused(run_fit_env("--in " + map.string() + " --lights 4 --out " + (dir / "l.json").string(), dir), dir,
                   "48x32");
}

TEST(FitEnvCli, RefusesNanTexelsUnlessAskedToRepair) {
    const fs::path in = fresh_dir("nan_in"), dir = fresh_dir("nan");
    const fs::path map = in / "nan.exr";
    Image img = read_image(write_small_map(in).string());
    img.at(3, 5, 1) = std::numeric_limits<float>::quiet_NaN();
    write_image(map.string(), img);
    const std::string args = "--in " + map.string() + " --lights 2 --out " + (dir / "l.json").string();
    expect_refused(run_fit_env(args, dir), dir, "NaN");
    // the way out is named as the user gives it: this command's option (and a scene's key), not the C++ enum
    const CliRun refused = run_fit_env(args, dir);
    expect_refused(refused, dir, "--repair");
    EXPECT_NE(refused.err.find("lights.repair"), std::string::npos) << refused.err;
    EXPECT_EQ(refused.err.find("RepairPolicy"), std::string::npos) << refused.err;
    const CliRun repaired = run_fit_env(args + " --repair --quiet", dir);
    EXPECT_EQ(repaired.code, 0) << repaired.err;
    EXPECT_NE(repaired.err.find("repaired"), std::string::npos) << repaired.err;
    EXPECT_TRUE(fs::exists(dir / "l.json"));
}

TEST(FitEnvCli, RefusesAnUnwritableOrWrongDestinationBeforeFitting) {
    const fs::path in = fresh_dir("dest_in"), dir = fresh_dir("dest");
    const std::string map = write_small_map(in).string();
    expect_refused(run_fit_env("--in " + map + " --lights 2 --out " + (dir / "no_folder" / "l.json").string(), dir),
                   dir, "does not exist");
    expect_refused(run_fit_env("--in " + map + " --lights 2 --out " + (dir / "l.txt").string(), dir), dir, ".json");
    expect_refused(run_fit_env("--in " + map + " --lights 2 --out " + (dir / "l.json").string() + " --preview " +
                                   (dir / "p.png").string(),
                               dir),
                   dir, ".exr");
}

} // namespace
} // namespace hairshade
