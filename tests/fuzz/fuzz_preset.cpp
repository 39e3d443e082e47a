// Fuzz target: editor presets (app/editor/presets.cpp's load_preset), and the round trip of what loads.
#include "fuzz_util.h"
#include "presets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    const std::string path = fuzz::input_as_file(data, size, ".json");
    fuzz::expect_input_error_only("fuzz_preset", [&] {
        const Appearance loaded = load_preset(path, Appearance{});
        // what loads saves and loads again to the same preset
        const nlohmann::json saved = preset_to_json(loaded);
        const Appearance again = preset_from_json(saved, Appearance{}, "round trip");
        fuzz::require(preset_to_json(again) == saved, "fuzz_preset", "a loaded preset survives save and load");
    });
    return 0;
}
