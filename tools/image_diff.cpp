// hairshade_image_diff A B: the relative L1 and RMS difference of image A from image B (the report scripts' comparisons).
#include <cstdio>
#include <exception>

#include "image/image.h"
#include "input_error.h"

int main(int argc, char** argv) {
    using namespace hairshade;
    if (argc != 3) {
        std::fprintf(stderr, "usage: hairshade_image_diff A B   (prints sum|A-B|/sum|B| and the relative RMS)\n");
        return 2;
    }
    try {
        Image a = read_image(argv[1]), b = read_image(argv[2]);
        if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
            std::fprintf(stderr, "hairshade_image_diff: %s is %dx%dx%d but %s is %dx%dx%d\n", argv[1], a.width,
                         a.height, a.channels, argv[2], b.width, b.height, b.channels);
            return 2;
        }
        RelativeDifference d = relative_difference(a, b);
        std::printf("relative_l1 %.6g relative_rms %.6g\n", d.l1, d.rms);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hairshade_image_diff: %s\n", e.what());
        return 2;
    }
    return 0;
}
