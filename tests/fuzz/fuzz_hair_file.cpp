// Fuzz target: Cem Yuksel .hair files (engine/hair/hair_file.cpp's read_hair_file).
#include "hair_file_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    hairshade::fuzz::read_and_check_hair_file(data, size, ".hair", "fuzz_hair_file");
    return 0;
}
