// Shared by the fuzz targets: the input as a temporary file, and what counts as a finding.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include <unistd.h>

#include "input_error.h"

namespace hairshade::fuzz {

// Writes the input to one file per process and extension (in /dev/shm when it exists), reused every run.
inline std::string input_as_file(const uint8_t* data, size_t size, const std::string& extension) {
    static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    const std::string path = dir + "/hairshade_fuzz_" + std::to_string(getpid()) + extension;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

// The input as text (JSON readers).
inline std::string input_as_text(const uint8_t* data, size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs one reader: an InputError is the expected answer to bad input (the CLI's exit 2); any other
// exception would reach the CLI as an "internal error" (exit 1), so it is a finding and aborts.
template <class Reader>
void expect_input_error_only(const char* target, Reader&& reader) {
    try {
        reader();
    } catch (const InputError&) {
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: not an InputError: %s\n", target, e.what());
        std::abort();
    }
}

// A property every accepted input must have; aborts (a finding) when it does not.
inline void require(bool ok, const char* target, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "%s: accepted input broke a promise: %s\n", target, what);
    std::abort();
}

} // namespace hairshade::fuzz
