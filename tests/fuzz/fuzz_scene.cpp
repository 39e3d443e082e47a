// Fuzz target: scene JSON with --set overrides (engine/scene/scene.cpp: apply_override, build_scene).
// Input: the scene's JSON text, then optionally a line "--" and one `key=value` override a line.
#include <filesystem>
#include <sstream>

#include "fuzz_util.h"
#include "scene/scene.h"

namespace {

using nlohmann::json;

// Keeps an execution fast: procedural hair at most 64 strands of 16 segments (larger values are
// valid and only slow; values out of range or of the wrong type are left for the scene to reject).
void keep_hair_small(json& scene) {
    if (!scene.is_object()) return;
    json& hair = scene["hair"];
    if (hair.is_null()) hair = json::object();
    if (!hair.is_object() || hair.contains("file")) return;
    json& p = hair["procedural"];
    if (p.is_null()) p = json::object();
    if (!p.is_object()) return;
    for (auto [key, most] : {std::pair<const char*, double>{"strands", 64}, {"segments", 16}, {"layers", 2}}) {
        if (!p.contains(key)) p[key] = most;
        if (p[key].is_number() && p[key].get<double>() > most) p[key] = most;
    }
}

// An empty folder that relative paths in the scene resolve against (so that nothing real is read).
const std::string& empty_dir() {
    static const std::string dir = [] {
        std::string d = std::filesystem::temp_directory_path() / ("hairshade_fuzz_scene_" + std::to_string(getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    const std::string text = fuzz::input_as_text(data, size);
    const size_t split = text.find("\n--\n");
    json scene;
    try {
        scene = json::parse(text.substr(0, split));
    } catch (const json::exception&) {
        return 0; // read_scene_file's InputError; the JSON parser is not ours
    }
    fuzz::expect_input_error_only("fuzz_scene", [&] {
        if (!scene.is_object()) throw InputError("not an object"); // read_scene_file's check
        if (split != std::string::npos) {
            std::istringstream lines(text.substr(split + 4));
            for (std::string line; std::getline(lines, line);) apply_override(scene, line);
        }
        keep_hair_small(scene);
        build_scene(scene, empty_dir());
    });
    return 0;
}
