// Writing files atomically through a temporary sibling and a rename.
#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "input_error.h"

namespace hairshade {

std::string temporary_sibling(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path final_path(path);
    const std::string name = "." + final_path.stem().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1)) + final_path.extension().string();
    return (final_path.parent_path() / name).string();
}

TemporaryFile::~TemporaryFile() {
    if (!committed_) std::remove(path_.c_str());
}

void write_file_atomically(const std::string& path, const std::string& bytes, const std::string& what) {
    TemporaryFile tmp(temporary_sibling(path));
    {
        std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(what + " " + path + ": cannot create " + tmp.path() + ": " + std::strerror(errno));
        out.write(bytes.data(), std::streamsize(bytes.size()));
        out.close();
        if (out.fail()) throw InputError(what + " " + path + ": writing " + tmp.path() + " failed");
    }
    if (std::rename(tmp.path().c_str(), path.c_str()) != 0)
        throw InputError(what + " " + path + ": cannot rename the temporary file: " + std::strerror(errno));
    tmp.commit();
}

} // namespace hairshade
