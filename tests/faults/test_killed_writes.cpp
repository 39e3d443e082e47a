// Killing a writer (SIGKILL) at any moment leaves the previous file whole and no temporary behind (issue 18).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "image/image.h"
#include "io/atomic_file.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
    fs::path dir = fs::path(::testing::TempDir()) / "KilledWrites" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

int completed_writes(const fs::path& log) {
    std::ifstream in(log);
    int lines = 0;
    for (std::string s; std::getline(in, s);) ++lines;
    return lines;
}

// Starts `args` with stdout to `log`, waits until it has completed its first write (it then writes without a
// pause), waits `delay_ms` more, kills it with SIGKILL and reaps it; true if it was still running when killed.
bool run_and_kill(const std::vector<std::string>& args, const fs::path& log, int delay_ms) {
    fs::remove(log);
    pid_t pid = ::fork();
    if (pid == 0) {
        std::FILE* out = std::freopen(log.c_str(), "w", stdout);
        if (!out) ::_exit(127);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        ::execv(argv[0], argv.data());
        ::_exit(127);
    }
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (completed_writes(log) == 0 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

std::vector<std::string> temporaries_in(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) found.push_back(e.path().string());
    return found;
}

std::string read_all(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The writer of presets and the fit cache, 8 MB a write (about 20 ms), killed 16 times at random moments after its first write: the file is always
// one whole content (the one before, or a completed write), never a mixture or a short file, and no temporary is
// left but, at most, a complete one from the instant between naming and renaming, which the next write removes.
TEST(KilledWrites, BytesWriterLeavesAWholeFileAndNoTemporary) {
    const fs::path dir = fresh("bytes"), target = dir / "preset.json", log = dir.parent_path() / "bytes.log";
    const size_t size = 8u << 20;
    { std::ofstream(target, std::ios::binary) << std::string(size, 'o'); }
    std::mt19937 rng(18);
    int killed_mid_run = 0, total_writes = 0, complete_leftovers = 0;
    for (int round = 0; round < 16; ++round) {
        int delay = std::uniform_int_distribution<int>(0, 80)(rng);
        killed_mid_run +=
            run_and_kill({HAIRSHADE_WRITE_LOOP, "bytes", target.string(), std::to_string(size)}, log, delay);
        total_writes += completed_writes(log);
        const std::string now = read_all(target);
        ASSERT_EQ(now.size(), size) << "round " << round;
        const char c = now.front();
        EXPECT_TRUE(c == 'o' || c == 'a' || c == 'b') << "round " << round;
        EXPECT_EQ(std::count(now.begin(), now.end(), c), std::ptrdiff_t(size)) << "round " << round;
        // the one instant a kill can leave a temporary: named and complete, not yet renamed (never a partial one)
        for (const std::string& t : temporaries_in(dir)) {
            const std::string left = read_all(t);
            EXPECT_TRUE(left.size() == size &&
                        std::count(left.begin(), left.end(), left.front()) == std::ptrdiff_t(size))
                << "round " << round << ": a partial temporary " << t;
            ++complete_leftovers;
        }
    }
    write_file_atomically(target.string(), "done", "test"); // the next write removes what a killed one left
    EXPECT_TRUE(temporaries_in(dir).empty());
    std::printf("[ killed writes ] bytes: %d of 16 killed mid-run, %d writes completed in all, %d complete temporaries "
                "left between naming and renaming\n",
                killed_mid_run, total_writes, complete_leftovers);
    EXPECT_EQ(killed_mid_run, 16);
    EXPECT_GT(total_writes, 16); // rounds got past more writes than the first, so the kills fell at many points
}

// The writer of screenshots and `render --out` (an EXR encoded in memory), killed 12 times at random moments after its first write: the image is always
// one whole image of a single value, and no temporary is left.
TEST(KilledWrites, ImageWriterLeavesAWholeImageAndNoTemporary) {
    const fs::path dir = fresh("image"), target = dir / "shot.exr", log = dir.parent_path() / "image.log";
    const int size = 512;
    {
        Image first(size, size, 3);
        std::fill(first.pixels.begin(), first.pixels.end(), 0.5f);
        write_image(target.string(), first);
    }
    std::mt19937 rng(81);
    int total_writes = 0, complete_leftovers = 0;
    for (int round = 0; round < 12; ++round) {
        int delay = std::uniform_int_distribution<int>(0, 150)(rng);
        EXPECT_TRUE(run_and_kill({HAIRSHADE_WRITE_LOOP, "image", target.string(), std::to_string(size)}, log, delay));
        total_writes += completed_writes(log);
        Image now = read_image(target.string());
        ASSERT_EQ(now.width, size);
        const float v = now.pixels.front();
        EXPECT_TRUE(v == 0.5f || v == 0.25f || v == 0.75f) << "round " << round << ": " << v;
        EXPECT_EQ(std::count(now.pixels.begin(), now.pixels.end(), v), std::ptrdiff_t(now.pixels.size()));
        for (const std::string& t : temporaries_in(dir)) { // only ever complete (see the bytes test)
            const Image left = read_image(t);
            EXPECT_EQ(left.width, size) << "round " << round << ": " << t;
            ++complete_leftovers;
        }
    }
    {
        Image last(size, size, 3);
        write_image(target.string(), last);
    }
    EXPECT_TRUE(temporaries_in(dir).empty());
    std::printf("[ killed writes ] image: %d writes completed in all, %d complete temporaries left\n", total_writes,
                complete_leftovers);
    EXPECT_GT(total_writes, 12);
}

// A temporary left by a writer that no longer exists (a named fallback, or the instant between naming and
// renaming) is removed by the next write to the same file; one whose writer is alive, and other files, are kept.
TEST(KilledWrites, AStaleTemporaryIsRemovedByTheNextWrite) {
    const fs::path dir = fresh("stale"), target = dir / "lights.json";
    pid_t dead = ::fork();
    if (dead == 0) ::_exit(0);
    ::waitpid(dead, nullptr, 0);
    const fs::path stale = dir / (".lights.tmp-" + std::to_string(dead) + "-0.json");
    const fs::path alive = dir / (".lights.tmp-" + std::to_string(::getppid()) + "-3.json");
    const fs::path other = dir / ".other.tmp-1-0.json";
    for (const fs::path& p : {stale, alive, other}) std::ofstream(p) << "partial";
    write_file_atomically(target.string(), "{}\n", "lights");
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(alive));
    EXPECT_TRUE(fs::exists(other));
    EXPECT_EQ(read_all(target), "{}\n");
}

// `hairshade render --out` killed at random moments of its run, 6 times, over an earlier render of the same scene:
// the file is always that whole image, and no partial temporary is left (a complete one, from the instant between
// naming and renaming, goes with the next write).
TEST(KilledWrites, RenderOutLeavesAWholeImageAndNoTemporary) {
    const fs::path dir = fresh("render"), target = dir / "frame.png", log = dir.parent_path() / "render.log";
    const std::string args =
        " render --scene " HAIRSHADE_SOURCE_DIR "/data/scenes/default.json --width 64 --height 48"
        " --set lights.count=4 --set hair.procedural.strands=300 --set hair.procedural.segments=8 --out ";
    ASSERT_EQ(std::system((std::string(HAIRSHADE_BIN) + args + target.string() + " > /dev/null 2>&1").c_str()), 0);
    const Image first = read_image(target.string());
    std::mt19937 rng(7);
    for (int round = 0; round < 6; ++round) {
        int delay = std::uniform_int_distribution<int>(100, 2500)(rng);
        pid_t pid = ::fork();
        if (pid == 0) {
            ::execl("/bin/sh", "sh", "-c",
                    ("exec " + std::string(HAIRSHADE_BIN) + args + target.string() + " > " + log.string() + " 2>&1")
                        .c_str(),
                    (char*)nullptr);
            ::_exit(127);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(delay));
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        const Image now = read_image(target.string());
        EXPECT_EQ(now.pixels, first.pixels) << "round " << round;
        for (const std::string& t : temporaries_in(dir)) { // only ever complete (see the bytes test)
            EXPECT_EQ(read_image(t).pixels, first.pixels) << "round " << round << ": " << t;
        }
    }
    ASSERT_EQ(std::system((std::string(HAIRSHADE_BIN) + args + target.string() + " > /dev/null 2>&1").c_str()), 0);
    EXPECT_TRUE(temporaries_in(dir).empty()); // the next write removes what a killed one left
}

} // namespace
} // namespace hairshade
