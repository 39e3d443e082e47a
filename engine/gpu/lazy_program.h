// A GlProgram named by its shader files where a pass is declared, compiled on its first use.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "gpu/gl_program.h"

namespace hairshade {

class LazyProgram {
public:
    LazyProgram(std::string vertex_file, std::string fragment_file, std::vector<std::string> defines = {})
        : vertex_(std::move(vertex_file)), fragment_(std::move(fragment_file)), defines_(std::move(defines)) {}

    // Compiles and links on the first call (GlProgram's errors), then returns the same program.
    GlProgram& get() {
        if (!program_) program_ = std::make_unique<GlProgram>(vertex_, fragment_, defines_);
        return *program_;
    }

private:
    std::string vertex_, fragment_;
    std::vector<std::string> defines_;
    std::unique_ptr<GlProgram> program_;
};

} // namespace hairshade
