// The shared math compiles as GLSL 4.30 (glslangValidator), and the shader assembler resolves includes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "gpu/shader_source.h"
#include "input_error.h"

namespace hairshade {
namespace {

std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(Glsl, SharedMathCompilesAsGlsl430) {
    if (std::system("command -v glslangValidator > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "glslangValidator not installed (scripts/install_deps.sh installs glslang-tools)";
    ShaderSource s = assemble_shader(std::string(HAIRSHADE_SOURCE_DIR) + "/tests/glsl/check_shared_math.comp",
                                     "#version 430 core\n");
    std::string dir = ::testing::TempDir();
    std::string shader = dir + "/hs_check.comp", log = dir + "/hs_check.log";
    std::ofstream(shader) << s.text;
    int status = std::system(("glslangValidator " + shader + " > " + log + " 2>&1").c_str());
    std::string text = slurp(log);
    // map "ERROR: N:LINE:" back to files for the failure message
    std::string located;
    std::istringstream lines(text);
    for (std::string l; std::getline(lines, l);) {
        int n = 0, line = 0;
        if (std::sscanf(l.c_str(), "ERROR: %d:%d:", &n, &line) == 2) located += shader_location(s, n, line) + ": ";
        located += l + "\n";
    }
    EXPECT_EQ(status, 0) << located;
    EXPECT_EQ(text.find("ERROR"), std::string::npos) << located;
}

TEST(Glsl, AssemblerIncludesEachFileOnceWithLineDirectives) {
    std::string dir = ::testing::TempDir();
    std::ofstream(dir + "/hs_a.glsl") << "float a() { return 1.0; }\n";
    std::ofstream(dir + "/hs_b.glsl") << "#include \"hs_a.glsl\"\nfloat b() { return a(); }\n";
    std::ofstream(dir + "/hs_main.glsl") << "#include \"hs_a.glsl\"\n#include \"hs_b.glsl\"\nvoid main() {}\n";
    ShaderSource s = assemble_shader(dir + "/hs_main.glsl", "#version 430 core\n");
    ASSERT_EQ(s.files.size(), 3u);
    EXPECT_EQ(s.text.find("float a()"), s.text.rfind("float a()")); // once
    EXPECT_NE(s.text.find("#line 3 0\nvoid main"), std::string::npos);
    EXPECT_EQ(shader_location(s, 2, 2), dir + "/hs_b.glsl:2");
}

TEST(Glsl, AssemblerNamesMissingFilesAndCycles) {
    std::string dir = ::testing::TempDir();
    std::ofstream(dir + "/hs_bad.glsl") << "\n#include \"hs_nowhere.glsl\"\n";
    try {
        assemble_shader(dir + "/hs_bad.glsl", "");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("hs_nowhere.glsl (included from " + dir + "/hs_bad.glsl:2)"),
                  std::string::npos)
            << e.what();
    }
    std::ofstream(dir + "/hs_c1.glsl") << "#include \"hs_c2.glsl\"\n";
    std::ofstream(dir + "/hs_c2.glsl") << "#include \"hs_c1.glsl\"\n";
    EXPECT_THROW(assemble_shader(dir + "/hs_c1.glsl", ""), InputError);
}

} // namespace
} // namespace hairshade
