// Resolves the project's shader #include lines into one GLSL source with #line bookkeeping.
#include "gpu/shader_source.h"

#include <fstream>
#include <regex>
#include <set>

#include "input_error.h"

namespace hairshade {

namespace {

std::string directory_of(const std::string& path) {
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

struct Assembler {
    ShaderSource out;
    std::set<std::string> done;
    std::vector<std::string> stack;

    void add(const std::string& path, const std::string& included_from) {
        if (done.count(path)) return;
        for (const std::string& s : stack)
            if (s == path) throw InputError("shader include cycle through " + path);
        std::ifstream in(path);
        if (!in)
            throw InputError("cannot open shader file " + path +
                             (included_from.empty() ? "" : " (included from " + included_from + ")"));
        stack.push_back(path);
        int number = int(out.files.size());
        out.files.push_back(path);
        out.text += "#line 1 " + std::to_string(number) + "\n";
        static const std::regex include(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
        std::string line;
        int line_no = 0;
        std::smatch m;
        while (std::getline(in, line)) {
            ++line_no;
            if (std::regex_match(line, m, include)) {
                add(directory_of(path) + m[1].str(), path + ":" + std::to_string(line_no));
                out.text += "#line " + std::to_string(line_no + 1) + " " + std::to_string(number) + "\n";
            } else {
                out.text += line + "\n";
            }
        }
        stack.pop_back();
        done.insert(path);
    }
};

} // namespace

ShaderSource assemble_shader(const std::string& main_file, const std::string& preamble) {
    Assembler a;
    a.out.text = preamble;
    a.add(main_file, "");
    return a.out;
}

std::string shader_location(const ShaderSource& s, int string_number, int line) {
    std::string file =
        string_number >= 0 && size_t(string_number) < s.files.size() ? s.files[size_t(string_number)] : "<preamble>";
    return file + ":" + std::to_string(line);
}

} // namespace hairshade
