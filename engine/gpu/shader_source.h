// Shader source assembly: resolves the #include "file" lines of glsl/ (GLSL has none), each file once,
// with #line directives so that a compiler's "0:LINE" or "N:LINE" maps back to a file and line.
#pragma once
#include <string>
#include <vector>

namespace hairshade {

struct ShaderSource {
    std::string text;               // ready for glShaderSource / glslangValidator
    std::vector<std::string> files; // source-string number N of "#line L N" -> file path
};

// `preamble` (for example "#version 430 core\n") comes first; then `main_file` with its includes
// resolved relative to the including file. Throws InputError naming a missing file (and who included
// it) or an include cycle.
ShaderSource assemble_shader(const std::string& main_file, const std::string& preamble);

// "file:line" for a compiler's source-string number and line.
std::string shader_location(const ShaderSource& s, int string_number, int line);

} // namespace hairshade
