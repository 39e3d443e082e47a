// Shader compilation and linking with file:line error messages, and uniform setters.
#include "gpu/gl_program.h"

#include <cstdlib>
#include <regex>
#include <stdexcept>
#include <vector>

#include <glm/gtc/type_ptr.hpp>

#include "gpu/shader_source.h"

namespace hairshade {

std::string glsl_directory() {
    const char* env = std::getenv("HAIRSHADE_GLSL_DIR");
    return env && *env ? std::string(env) : std::string(HAIRSHADE_GLSL_DIR);
}

namespace {

// Mesa writes "0:12(5): error: ..."; others "ERROR: 0:12: ...". Rewrites each N:LINE as file:line.
std::string located_log(const ShaderSource& src, const std::string& log) {
    static const std::regex pattern(R"((\d+):(\d+)(\(\d+\))?:)");
    std::string out;
    auto begin = std::sregex_iterator(log.begin(), log.end(), pattern);
    size_t last = 0;
    for (auto it = begin; it != std::sregex_iterator(); ++it) {
        const std::smatch& m = *it;
        int string_number = std::stoi(m[1].str());
        if (string_number < 0 || size_t(string_number) >= src.files.size()) continue;
        out += log.substr(last, size_t(m.position(0)) - last);
        out += shader_location(src, string_number, std::stoi(m[2].str())) + ":";
        last = size_t(m.position(0) + m.length(0));
    }
    return out + log.substr(last);
}

GLuint compile(GLenum stage, const std::string& file, const std::string& preamble) {
    ShaderSource src = assemble_shader(glsl_directory() + "/" + file, preamble);
    GLuint shader = glCreateShader(stage);
    const char* text = src.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0, length = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(size_t(std::max(length, 1)));
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error("compiling " + file + ":\n" + located_log(src, log.data()));
    }
    return shader;
}

} // namespace

GlProgram::GlProgram(const std::string& vertex_file, const std::string& fragment_file,
                     const std::vector<std::string>& defines)
    : name_(vertex_file + " + " + fragment_file) {
    std::string preamble = "#version 430 core\n";
    for (const std::string& d : defines) {
        preamble += "#define " + d + (d.find(' ') == std::string::npos ? " 1\n" : "\n"); // "NAME" or "NAME VALUE"
        name_ += " (" + d + ")";
    }
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_file, preamble);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment_file, preamble);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    program_ = GlProgramHandle(glCreateProgram());
    glAttachShader(program_.get(), vs);
    glAttachShader(program_.get(), fs);
    glLinkProgram(program_.get());
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0, length = 0;
    glGetProgramiv(program_.get(), GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(program_.get(), GL_INFO_LOG_LENGTH, &length);
        std::vector<char> log(size_t(std::max(length, 1)));
        glGetProgramInfoLog(program_.get(), length, nullptr, log.data());
        throw std::runtime_error("linking " + name_ + ":\n" + std::string(log.data()));
    }
}

GLint GlProgram::location(const char* name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    GLint loc = glGetUniformLocation(program_.get(), name);
    locations_.emplace(name, loc);
    return loc;
}

void GlProgram::set(const char* name, int v) { glProgramUniform1i(id(), location(name), v); }
void GlProgram::set(const char* name, float v) { glProgramUniform1f(id(), location(name), v); }
void GlProgram::set(const char* name, const glm::vec3& v) {
    glProgramUniform3fv(id(), location(name), 1, glm::value_ptr(v));
}
void GlProgram::set(const char* name, const glm::vec2& v) {
    glProgramUniform2fv(id(), location(name), 1, glm::value_ptr(v));
}
void GlProgram::set(const char* name, const glm::mat4& m) {
    glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(m));
}

} // namespace hairshade
