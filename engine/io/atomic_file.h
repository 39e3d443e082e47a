// Writing files atomically: a hidden temporary name beside the target, renamed over it when complete.
#pragma once
#include <string>

namespace hairshade {

// "<dir>/.<stem>.tmp-<pid>-<counter><ext>": the same folder (so that the rename is atomic), the same
// extension (so that a writer that goes by it, like OpenImageIO, picks the same format), unique per
// process and call.
std::string temporary_sibling(const std::string& path);

// Writes `bytes` to a temporary sibling and renames it over `path`. On any failure the temporary is
// removed, `path` is left as it was, and InputError says "<what> <path>: <why>".
void write_file_atomically(const std::string& path, const std::string& bytes, const std::string& what);

// Removes a temporary file on every way out of a scope unless commit() was called (for writers that
// write the temporary themselves).
class TemporaryFile {
public:
    explicit TemporaryFile(std::string path) : path_(std::move(path)) {}
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    ~TemporaryFile();
    const std::string& path() const { return path_; }
    void commit() { committed_ = true; }

private:
    std::string path_;
    bool committed_ = false;
};

} // namespace hairshade
