// Regression tests of what fuzzing found (issue 18; README, "Reliability"): each input that reached a caller
// as something other than an InputError, or broke a promise, now gets an InputError naming the problem. The
// inputs themselves are also in tests/fuzz/corpus/<target>/crash_*, which the FuzzReplay tests replay.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "input_error_of.h"
#include "scene/params_json.h"
#include "scene/scene.h"
#include "srbf/srbf_lights.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;
using test::input_error_of;

std::string write_temp(const std::string& name, const std::string& text) {
    const fs::path dir = fs::path(::testing::TempDir()) / "fuzz_findings";
    fs::create_directories(dir);
    std::ofstream(dir / name, std::ios::binary) << text;
    return (dir / name).string();
}

// fuzz_lights, fuzz_script, fuzz_preset: a number beyond a double ("1e3082") was nlohmann's out_of_range,
// not a parse error, and left read_json_file as an "internal error" (exit 1) for every JSON file read.
TEST(FuzzFindings, JsonFileWithANumberBeyondADoubleIsAnInputError) {
    const std::string lights = write_temp("huge_number_lights.json", R"({"srbf": [{"xi": [0, 11e308, 0]}]})");
    std::string e = input_error_of([&] { lights_from_json(read_json_file(lights, "lights file"), lights); });
    EXPECT_NE(e.find("lights file " + lights + " is not valid JSON"), std::string::npos) << e;
    EXPECT_NE(e.find("number overflow"), std::string::npos) << e;
    const std::string script = write_temp("huge_number_script.json", R"([{"paint":-1e3082}])");
    e = input_error_of([&] { read_json_file(script, "script"); });
    EXPECT_NE(e.find("script " + script + " is not valid JSON"), std::string::npos) << e;
}

// fuzz_scene: a --set value of bytes that are not UTF-8 became a JSON string, and the message that showed
// it (nlohmann's dump) threw type_error 316 instead.
TEST(FuzzFindings, OverrideValueThatIsNotUtf8IsAnInputError) {
    nlohmann::json scene = nlohmann::json::object();
    const std::string e = input_error_of([&] { apply_override(scene, "sigma_a=0.3,\xff\xfe"); });
    EXPECT_NE(e.find("is not valid UTF-8 text"), std::string::npos) << e;
    EXPECT_FALSE(scene.contains("params")) << "a rejected override leaves the scene as it was";
}

// A --set number beyond a double ("eta=1e400") was out_of_range from json::parse, which parse_value did not
// catch: now it is read as text, which the parameter's check names.
TEST(FuzzFindings, OverrideNumberBeyondADoubleIsAnInputError) {
    nlohmann::json scene = nlohmann::json::object();
    EXPECT_EQ(input_error_of([&] { apply_override(scene, "eta=1e400"); }), "");
    const std::string e = input_error_of([&] { params_from_json(scene["params"]); });
    EXPECT_NE(e.find("params.eta: expected a number (got \"1e400\")"), std::string::npos) << e;
}

} // namespace
} // namespace hairshade
