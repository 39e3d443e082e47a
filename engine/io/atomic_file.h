// Writing files atomically: an unnamed file beside the target, named and renamed over it when complete.
#pragma once
#include <string>

namespace hairshade {

// "<dir>/.<stem>.tmp-<pid>-<counter><ext>": the same folder (so that the rename is atomic), the same
// extension (so that a writer that goes by it, like OpenImageIO, picks the same format), unique per
// process and call.
std::string temporary_sibling(const std::string& path);

// Writes `bytes` to a temporary sibling and renames it over `path`. On any failure the temporary is
// removed, `path` is left as it was, and InputError says "<what> <path>: <why>". Where the file system allows
// (Linux O_TMPFILE), the bytes go into an unnamed file that the kernel frees if the process is killed, and the
// file gets its temporary name only for the instant before the rename; a killed process leaves no file behind.
// Temporaries that killed writers left (a named fallback, or that instant) are removed by the next write.
void write_file_atomically(const std::string& path, const std::string& bytes, const std::string& what);

// Removes the temporary siblings of `path` whose writing process no longer exists; returns how many.
int remove_stale_temporaries(const std::string& path);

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
