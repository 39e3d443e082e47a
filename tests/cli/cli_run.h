// What the CLI tests share: running the real hairshade binary with captured output, fresh folders, listings.
#pragma once
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace hairshade::cli_test {

namespace fs = std::filesystem;

struct CliRun {
    int code = -1; // the exit status; -1 when the child did not exit normally (a crash)
    std::string out;
    std::string err;
};

inline std::string slurp(const fs::path& file) {
    std::ifstream s(file);
    return std::string((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
}

// A fresh empty folder <test temp dir>/<suite>/<name> for one case.
inline fs::path fresh_dir(const std::string& suite, const std::string& name) {
    fs::path dir = fs::path(::testing::TempDir()) / suite / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// Runs `[prefix] hairshade <args>`; stdout and stderr go to files beside (not in) `dir`.
inline CliRun run_hairshade(const std::string& args, const fs::path& dir, const std::string& prefix = "") {
    const std::string log = (dir.parent_path() / (dir.filename().string() + ".log")).string();
    const std::string cmd =
        prefix + (prefix.empty() ? "" : " ") + HAIRSHADE_BIN + " " + args + " > " + log + ".out 2> " + log + ".err";
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(log + ".out");
    r.err = slurp(log + ".err");
    return r;
}

// The names in a folder, sorted.
inline std::vector<std::string> entries_of(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace hairshade::cli_test
