// GLSL programs built from glsl/ files (with #include), whose compile and link errors name file and line.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gl_objects.h"

namespace hairshade {

// The folder the shaders load from: $HAIRSHADE_GLSL_DIR when set, else the source tree's glsl/.
std::string glsl_directory();

class GlProgram {
public:
    // Compiles and links `vertex_file` and `fragment_file` (names inside glsl_directory()). Throws
    // std::runtime_error with the compiler's log, each "N:LINE" rewritten as "file:line".
    // `defines` ("HS_REFERENCE", ...) become #define lines after #version in both stages.
    GlProgram(const std::string& vertex_file, const std::string& fragment_file,
              const std::vector<std::string>& defines = {});

    void use() const { glUseProgram(program_.get()); }
    GLuint id() const { return program_.get(); }
    const std::string& name() const { return name_; }

    // Uniform setters by name; a name the linker removed (unused) is ignored.
    void set(const char* name, int v);
    void set(const char* name, float v);
    void set(const char* name, const glm::vec3& v);
    void set(const char* name, const glm::vec2& v);
    void set(const char* name, const glm::mat4& m);

private:
    GLint location(const char* name);
    GlProgramHandle program_;
    std::string name_;
    std::unordered_map<std::string, GLint> locations_;
};

} // namespace hairshade
