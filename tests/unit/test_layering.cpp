// The engine's folders as link targets in one direction: engine/CMakeLists.txt's targets and their links
// form no cycle, every folder's sources sit in one target, and every include goes down the graph.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace hairshade {
namespace {

namespace fs = std::filesystem;

const fs::path kEngine = fs::path(HAIRSHADE_SOURCE_DIR) / "engine";

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The engine's CMake targets: the folder of each source, and each target's hairshade_* links.
struct TargetGraph {
    std::map<std::string, std::string> folder_target;          // "render" -> "render"
    std::map<std::string, std::set<std::string>> links;        // "render" -> {"gpu", "fit"}
    std::map<std::string, std::vector<std::string>> conflicts; // a folder listed under two targets
};

TargetGraph read_targets() {
    std::string cmake = read_text(kEngine / "CMakeLists.txt");
    // drop comments, then read each add_library(...) and target_link_libraries(...) call
    cmake = std::regex_replace(cmake, std::regex("#[^\n]*"), "");
    TargetGraph g;
    std::regex call(R"((add_library|target_link_libraries)\s*\(\s*hairshade_(\w+)([^)]*)\))");
    for (auto it = std::sregex_iterator(cmake.begin(), cmake.end(), call); it != std::sregex_iterator(); ++it) {
        std::string kind = (*it)[1], target = (*it)[2], rest = (*it)[3];
        g.links[target];
        std::istringstream words(rest);
        for (std::string w; words >> w;) {
            if (kind == "add_library" && w.find('/') != std::string::npos) {
                std::string folder = w.substr(0, w.find('/'));
                auto [pos, fresh] = g.folder_target.emplace(folder, target);
                if (!fresh && pos->second != target) g.conflicts[folder].push_back(target);
            }
            if (kind == "target_link_libraries" && w.rfind("hairshade_", 0) == 0 && w != "hairshade_glad")
                g.links[target].insert(w.substr(std::string("hairshade_").size()));
        }
    }
    return g;
}

// The targets reachable from `t` through its links, itself included.
std::set<std::string> reachable(const TargetGraph& g, const std::string& t) {
    std::set<std::string> seen;
    std::function<void(const std::string&)> visit = [&](const std::string& n) {
        if (!seen.insert(n).second) return;
        auto it = g.links.find(n);
        if (it != g.links.end())
            for (const std::string& m : it->second) visit(m);
    };
    visit(t);
    return seen;
}

// The files directly under engine/ belong to a layer by what they hold.
const std::map<std::string, std::string> kTopLevelHeaders = {
    {"input_error.h", "base"},           // the error type of every layer
    {"constants.h", "base"},             // kPi and its multiples
    {"progress.h", "base"},              // the progress callback and its printer
    {"glsl_mirror.h", "math"},           // glsl/'s math compiled as C++
    {"glsl_mirror_baselines.h", "math"}, // glsl/hs_baselines.glsl compiled as C++ (tests only)
    {"lobes.h", "math"},
};

// The target of an engine file ("render/passes/x.h" -> the target of folder "render").
std::string target_of(const TargetGraph& g, const std::string& relative) {
    size_t slash = relative.find('/');
    if (slash == std::string::npos) {
        auto it = kTopLevelHeaders.find(relative);
        return it == kTopLevelHeaders.end() ? "" : it->second;
    }
    auto it = g.folder_target.find(relative.substr(0, slash));
    return it == g.folder_target.end() ? "" : it->second;
}

std::vector<fs::path> engine_files() {
    std::vector<fs::path> files;
    for (const auto& e : fs::recursive_directory_iterator(kEngine))
        if (e.is_regular_file() && (e.path().extension() == ".h" || e.path().extension() == ".cpp"))
            files.push_back(e.path());
    return files;
}

TEST(Layering, TheTargetsFormNoCycle) {
    TargetGraph g = read_targets();
    ASSERT_GE(g.links.size(), 6u) << "engine/CMakeLists.txt should define the engine's layers as targets";
    for (const auto& [folder, targets] : g.conflicts)
        ADD_FAILURE() << "folder " << folder << "/ has sources in more than one target";
    for (const auto& [target, links] : g.links)
        for (const std::string& down : links)
            EXPECT_FALSE(reachable(g, down).count(target))
                << "cycle: hairshade_" << target << " links hairshade_" << down << ", which reaches it back";
}

// The path tracer is the truth the GL methods are measured against: it shares the assets and the model
// with them, never the renderer (no GL, nothing approximate).
TEST(Layering, ThePathTracerStandsOnTheAssetsNotTheRenderer) {
    TargetGraph g = read_targets();
    ASSERT_TRUE(g.links.count("pathtrace")) << "engine/CMakeLists.txt should define hairshade_pathtrace";
    EXPECT_EQ(g.folder_target["pathtrace"], "pathtrace");
    const std::set<std::string> below = reachable(g, "pathtrace");
    EXPECT_TRUE(below.count("assets") && below.count("math"));
    for (const char* other : {"gpu", "render", "scene", "fit"}) EXPECT_FALSE(below.count(other)) << other;
    EXPECT_TRUE(g.links["engine"].count("pathtrace")) << "hairshade_engine should link the path tracer";
}

TEST(Layering, EverySourceFileIsInTheTargetOfItsFolder) {
    TargetGraph g = read_targets();
    std::string cmake = read_text(kEngine / "CMakeLists.txt");
    for (const fs::path& p : engine_files()) {
        std::string rel = fs::relative(p, kEngine).generic_string();
        EXPECT_FALSE(target_of(g, rel).empty()) << "engine/" << rel << " belongs to no target's folder";
        if (p.extension() == ".cpp") {
            EXPECT_NE(cmake.find(rel), std::string::npos) << "engine/" << rel << " is not built by any target";
        }
    }
}

TEST(Layering, IncludesGoDownTheGraphOnly) {
    TargetGraph g = read_targets();
    std::regex include(R"(#include\s*([<"])([^>"]+)[>"])");
    int checked = 0;
    for (const fs::path& p : engine_files()) {
        std::string rel = fs::relative(p, kEngine).generic_string(), text = read_text(p);
        std::string from = target_of(g, rel);
        std::set<std::string> allowed = reachable(g, from);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), include); it != std::sregex_iterator(); ++it) {
            std::string header = (*it)[2];
            bool quoted = (*it)[1] == "\"";
            EXPECT_FALSE(header.rfind("GLFW/", 0) == 0 || header.find("imgui") != std::string::npos)
                << "engine/" << rel << " includes " << header << ": the engine never includes GLFW or ImGui";
            if (!quoted || header.size() < 2 || header.substr(header.size() - 2) != ".h") continue; // GLSL, system
            if (!fs::exists(kEngine / header)) continue; // a header beside the file, or a generated one
            std::string to = target_of(g, header);
            ++checked;
            EXPECT_TRUE(allowed.count(to)) << "engine/" << rel << " (hairshade_" << from << ") includes " << header
                                           << " (hairshade_" << to << "), which its target does not link";
        }
    }
    EXPECT_GT(checked, 100) << "the include scan found too few includes to mean anything";
}

} // namespace
} // namespace hairshade
