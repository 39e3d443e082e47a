// hairshade_image_error: relative L1 and RMS of one linear image against another (image/image.h's
// relative_difference), for comparing renders with the background off (the hair alone).
#include <cstdio>

#include "image/image.h"
#include "input_error.h"

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: hairshade_image_error IMAGE.exr REFERENCE.exr\n");
        return 2;
    }
    try {
        hairshade::RelativeDifference d =
            hairshade::relative_difference(hairshade::read_image(argv[1]), hairshade::read_image(argv[2]));
        std::printf("relative L1 %.4f, relative RMS %.4f\n", d.l1, d.rms);
    } catch (const hairshade::InputError& e) {
        std::fprintf(stderr, "hairshade_image_error: %s\n", e.what());
        return 2;
    }
    return 0;
}
