// Shader programs from files: a compile error names the included file and line it is in.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "gpu/gl_context.h"
#include "gpu/gl_program.h"

namespace hairshade {
namespace {

TEST(GlProgram, CompileErrorsNameTheFileAndLine) {
    std::unique_ptr<GlContext> ctx = create_headless_context(Backend::Auto);
    std::string dir = ::testing::TempDir() + "/hs_program_test";
    std::system(("mkdir -p " + dir).c_str());
    std::ofstream(dir + "/ok.vert") << "void main() { gl_Position = vec4(0.0); }\n";
    std::ofstream(dir + "/hs_broken.glsl") << "// a helper\nfloat helper() {\n    return undefined_name;\n}\n";
    std::ofstream(dir + "/bad.frag")
        << "#include \"hs_broken.glsl\"\nout vec4 o;\nvoid main() { o = vec4(helper()); }\n";
    std::ofstream(dir + "/good.frag") << "out vec4 o;\nvoid main() { o = vec4(1.0); }\n";
    setenv("HAIRSHADE_GLSL_DIR", dir.c_str(), 1);
    std::string message;
    try {
        GlProgram p("ok.vert", "bad.frag");
    } catch (const std::runtime_error& e) {
        message = e.what();
    }
    EXPECT_NO_THROW(GlProgram("ok.vert", "good.frag"));
    unsetenv("HAIRSHADE_GLSL_DIR");
    EXPECT_NE(message.find("hs_broken.glsl:3"), std::string::npos) << message;
    EXPECT_NE(message.find("undefined_name"), std::string::npos) << message;
}

} // namespace
} // namespace hairshade
