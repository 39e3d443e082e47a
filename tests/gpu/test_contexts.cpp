// The headless OpenGL contexts: EGL and OSMesa give 4.3 core and render, backends parse, contexts switch.
#include <gtest/gtest.h>

#include <glad/gl.h>

#include <array>
#include <iostream>

#include "gpu/gl_context.h"
#include "input_error.h"

namespace hairshade {
namespace {

using Rgba8 = std::array<unsigned char, 4>;

// Clears a fresh 4x4 RGBA8 framebuffer object of the current context to colour and reads one pixel back.
Rgba8 clear_fbo_and_read(const Rgba8& colour) {
    GLuint texture = 0, framebuffer = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 4, 4);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    EXPECT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    glViewport(0, 0, 4, 4);
    glClearColor(colour[0] / 255.0f, colour[1] / 255.0f, colour[2] / 255.0f, colour[3] / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    Rgba8 pixel{};
    glReadPixels(2, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteTextures(1, &texture);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    return pixel;
}

// A texture of the given width in the current context: its width later tells which context is current.
GLuint texture_of_width(int width) {
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA8, width, 2);
    return texture;
}

int width_of(GLuint texture) {
    GLint width = 0;
    glBindTexture(GL_TEXTURE_2D, texture);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    return width;
}

void expect_43_core(const GlContext& context) {
    const GlInfo& info = context.info();
    std::cout << "[ context  ] " << context.kind() << ": " << info.version << " | " << info.renderer
              << " | timer queries " << (info.timer_queries ? "yes" : "no") << " | max samples " << info.max_samples
              << " | max 3D texture " << info.max_3d_texture_size << " | max SSBO block " << info.max_ssbo_block_size
              << "\n";
    EXPECT_TRUE(info.core_profile);
    EXPECT_TRUE(info.major > 4 || (info.major == 4 && info.minor >= 3)) << info.version;
    EXPECT_FALSE(info.renderer.empty());
    EXPECT_GT(info.max_samples, 0);
    EXPECT_GT(info.max_3d_texture_size, 0);
    EXPECT_GT(info.max_ssbo_block_size, 0);
}

TEST(GlContext, EglGives43CoreAndRendersIntoAnFbo) {
    std::unique_ptr<GlContext> context = create_headless_context(Backend::Egl);
    EXPECT_TRUE(context->kind() == "egl-device" || context->kind() == "egl-surfaceless") << context->kind();
    expect_43_core(*context);
    EXPECT_EQ(clear_fbo_and_read({255, 128, 0, 255}), (Rgba8{255, 128, 0, 255}));
}

TEST(GlContext, OSMesaGives43CoreAndRendersIntoAnFbo) {
    std::unique_ptr<GlContext> context = create_headless_context(Backend::OSMesa);
    EXPECT_EQ(context->kind(), "osmesa");
    expect_43_core(*context);
    EXPECT_EQ(clear_fbo_and_read({0, 64, 255, 255}), (Rgba8{0, 64, 255, 255}));
}

TEST(GlContext, AutoPicksEgl) {
    std::unique_ptr<GlContext> context = create_headless_context(Backend::Auto);
    EXPECT_EQ(context->kind().rfind("egl-", 0), 0u) << context->kind();
}

TEST(GlContext, SwitchingBetweenEglAndOSMesaKeepsEachContextsObjects) {
    std::unique_ptr<GlContext> egl = create_headless_context(Backend::Egl);
    const GLuint egl_texture = texture_of_width(7);
    std::unique_ptr<GlContext> osmesa = create_headless_context(Backend::OSMesa);
    const GLuint osmesa_texture = texture_of_width(3);

    egl->make_current();
    EXPECT_EQ(width_of(egl_texture), 7);
    EXPECT_EQ(clear_fbo_and_read({10, 200, 30, 255}), (Rgba8{10, 200, 30, 255}));

    osmesa->make_current();
    EXPECT_EQ(width_of(osmesa_texture), 3);
    EXPECT_EQ(clear_fbo_and_read({90, 0, 160, 255}), (Rgba8{90, 0, 160, 255}));

    egl->make_current();
    EXPECT_EQ(width_of(egl_texture), 7);
    EXPECT_EQ(clear_fbo_and_read({1, 2, 3, 4}), (Rgba8{1, 2, 3, 4}));
}

TEST(GlContext, DestroyingAContextThatIsNotCurrentLeavesTheCurrentOneWorking) {
    std::unique_ptr<GlContext> egl = create_headless_context(Backend::Egl);
    std::unique_ptr<GlContext> osmesa = create_headless_context(Backend::OSMesa);
    const GLuint osmesa_texture = texture_of_width(5);
    egl.reset();
    EXPECT_EQ(width_of(osmesa_texture), 5);
    EXPECT_EQ(clear_fbo_and_read({7, 8, 9, 255}), (Rgba8{7, 8, 9, 255}));

    egl = create_headless_context(Backend::Egl);
    const GLuint egl_texture = texture_of_width(6);
    osmesa.reset();
    EXPECT_EQ(width_of(egl_texture), 6);
    EXPECT_EQ(clear_fbo_and_read({9, 8, 7, 255}), (Rgba8{9, 8, 7, 255}));
}

// A stand-in for a GL library whose context is 3.3 compatibility: just what glad and the check read.
namespace old_gl {
const GLubyte* GLAD_API_PTR get_string(GLenum name) {
    const char* text = "stand-in";
    if (name == GL_VERSION) text = "3.3 (Compatibility Profile) Mesa 22.3.6";
    if (name == GL_RENDERER) text = "llvmpipe (stand-in)";
    return reinterpret_cast<const GLubyte*>(text);
}
const GLubyte* GLAD_API_PTR get_string_i(GLenum, GLuint) { return reinterpret_cast<const GLubyte*>("GL_ARB_stand_in"); }
void GLAD_API_PTR get_integer(GLenum name, GLint* value) {
    *value = name == GL_NUM_EXTENSIONS ? 1 : name == GL_CONTEXT_PROFILE_MASK ? GL_CONTEXT_COMPATIBILITY_PROFILE_BIT : 0;
}
void* get_proc(const char* name) {
    const std::string function = name;
    if (function == "glGetString") return reinterpret_cast<void*>(get_string);
    if (function == "glGetStringi") return reinterpret_cast<void*>(get_string_i);
    if (function == "glGetIntegerv") return reinterpret_cast<void*>(get_integer);
    return nullptr;
}
} // namespace old_gl

TEST(GlContext, LoadRejectsAContextBelow43CoreAndSaysWhatItGives) {
    try {
        load_gl_and_check(old_gl::get_proc, "stand-in");
        FAIL() << "a 3.3 compatibility context passed the check";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "OpenGL 4.3 core profile is required; the stand-in context gives 3.3 (Compatibility "
                               "Profile) Mesa 22.3.6 (llvmpipe (stand-in))");
    }
    std::unique_ptr<GlContext> context = create_headless_context(Backend::Auto);
    EXPECT_EQ(clear_fbo_and_read({4, 3, 2, 1}), (Rgba8{4, 3, 2, 1}));
}

TEST(GlContext, GlfwIsNotAHeadlessBackend) {
    try {
        create_headless_context(Backend::Glfw);
        FAIL() << "glfw accepted as a headless backend";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("window"), std::string::npos) << e.what();
    }
}

TEST(Backend, NamesRoundTrip) {
    for (Backend b : {Backend::Auto, Backend::Egl, Backend::OSMesa, Backend::Glfw})
        EXPECT_EQ(parse_backend(backend_name(b)), b);
}

TEST(Backend, ParseRejectsAnUnknownNameAndListsTheValidOnes) {
    try {
        parse_backend("vulkan");
        FAIL() << "vulkan accepted";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("vulkan"), std::string::npos) << message;
        for (const char* valid : {"auto", "egl", "osmesa", "glfw"})
            EXPECT_NE(message.find(valid), std::string::npos) << message;
    }
}

} // namespace
} // namespace hairshade
