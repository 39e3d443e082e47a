// A process that rewrites one file for ever (bytes or an image, alternating two contents), to be killed mid-write.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "image/image.h"
#include "io/atomic_file.h"

using namespace hairshade;

// Usage: hairshade_write_loop bytes|image PATH SIZE. Writes content 0, 1, 0, ... to PATH through the writer that
// preset saves and the fit cache use (bytes: SIZE bytes of the letter 'a' or 'b') or the one that screenshots and
// `render --out` use (image: a SIZE x SIZE EXR of 0.25 or 0.75), and prints each completed write's number.
int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s bytes|image PATH SIZE\n", argv[0]);
        return 2;
    }
    const std::string kind = argv[1], path = argv[2];
    const int size = std::atoi(argv[3]);
    try {
        for (long n = 0;; ++n) {
            if (kind == "bytes") {
                write_file_atomically(path, std::string(size_t(size), n % 2 ? 'b' : 'a'), "loop");
            } else {
                Image image(size, size, 3);
                for (float& v : image.pixels) v = n % 2 ? 0.75f : 0.25f;
                write_image(path, image);
            }
            std::printf("%ld\n", n);
            std::fflush(stdout);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
