// Writing files atomically: an unnamed file in the target's folder, named and renamed over the target when complete.
#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <unistd.h>

#include "input_error.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;

std::string temporary_prefix(const fs::path& final_path) { return "." + final_path.stem().string() + ".tmp-"; }

// The pid in "<prefix><pid>-<counter><ext>", or 0 where the name is not one of ours.
pid_t pid_of_temporary(const std::string& name, const std::string& prefix) {
    if (name.compare(0, prefix.size(), prefix) != 0) return 0;
    const char* digits = name.c_str() + prefix.size();
    char* end = nullptr;
    long pid = std::strtol(digits, &end, 10);
    if (end == digits || *end != '-' || pid <= 0) return 0;
    return pid_t(pid);
}

// Writes all of `bytes` to `fd` (partial writes and signals continued); false with errno set on failure.
bool write_all(int fd, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += size_t(n);
    }
    return true;
}

[[noreturn]] void fail(const std::string& what, const std::string& path, const std::string& why) {
    throw InputError(what + " " + path + ": " + why);
}

// The bytes in an unnamed file (O_TMPFILE) in `dir`: the kernel frees it if the process dies before it is named.
// -1 where the file system cannot make one (the caller then writes a named temporary).
int unnamed_file_with(const std::string& dir, const std::string& bytes, const std::string& what,
                      const std::string& path) {
#ifdef O_TMPFILE
    int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
    if (fd < 0) {
        if (errno == EOPNOTSUPP || errno == EISDIR || errno == EINVAL || errno == ENOENT) return -1;
        fail(what, path, std::string("cannot create a temporary file in ") + dir + ": " + std::strerror(errno));
    }
    if (!write_all(fd, bytes)) {
        int e = errno;
        ::close(fd);
        fail(what, path, std::string("writing a temporary file in ") + dir + " failed: " + std::strerror(e));
    }
    return fd;
#else
    (void)dir, (void)bytes, (void)what, (void)path;
    return -1;
#endif
}

// Gives the unnamed file `fd` the name `tmp`; false where /proc is not there to do it.
bool link_unnamed(int fd, const std::string& tmp) {
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    return ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) == 0;
}

void write_named_temporary(const TemporaryFile& tmp, const std::string& bytes, const std::string& what,
                           const std::string& path) {
    std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
    if (!out) fail(what, path, "cannot create " + tmp.path() + ": " + std::strerror(errno));
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (out.fail()) fail(what, path, "writing " + tmp.path() + " failed");
}

} // namespace

std::string temporary_sibling(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const fs::path final_path(path);
    const std::string name = temporary_prefix(final_path) + std::to_string(::getpid()) + "-" +
                             std::to_string(counter.fetch_add(1)) + final_path.extension().string();
    return (final_path.parent_path() / name).string();
}

int remove_stale_temporaries(const std::string& path) {
    const fs::path final_path(path);
    const fs::path dir = final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
    const std::string prefix = temporary_prefix(final_path);
    int removed = 0;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        pid_t pid = pid_of_temporary(name, prefix);
        if (pid == 0 || pid == ::getpid()) continue;
        if (::kill(pid, 0) == 0 || errno != ESRCH) continue; // its writer may still be at work
        std::error_code remove_ec;
        if (fs::remove(it->path(), remove_ec)) ++removed;
    }
    return removed;
}

TemporaryFile::~TemporaryFile() {
    if (!committed_) std::remove(path_.c_str());
}

void write_file_atomically(const std::string& path, const std::string& bytes, const std::string& what) {
    remove_stale_temporaries(path);
    const fs::path parent = fs::path(path).parent_path();
    const std::string dir = parent.empty() ? "." : parent.string();
    TemporaryFile tmp(temporary_sibling(path));
    int fd = unnamed_file_with(dir, bytes, what, path);
    bool linked = fd >= 0 && link_unnamed(fd, tmp.path());
    if (!linked) {
        if (fd >= 0) ::close(fd), fd = -1; // not kept open if the named write below throws
        write_named_temporary(tmp, bytes, what, path);
    }
    // the rename right after the link, the descriptor closed after it: the instant with a name is a few system
    // calls' long
    const bool renamed = std::rename(tmp.path().c_str(), path.c_str()) == 0;
    const int rename_errno = errno;
    if (fd >= 0) ::close(fd);
    if (!renamed) fail(what, path, std::string("cannot rename the temporary file: ") + std::strerror(rename_errno));
    tmp.commit();
}

} // namespace hairshade
