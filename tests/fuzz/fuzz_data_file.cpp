// Fuzz target: USC-HairSalon .data files (engine/hair/hair_file.cpp's read_hair_file).
#include "hair_file_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    hairshade::fuzz::read_and_check_hair_file(data, size, ".data", "fuzz_data_file");
    return 0;
}
