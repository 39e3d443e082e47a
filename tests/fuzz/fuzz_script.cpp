// Fuzz target: editor scripts (app/editor/script.cpp's load_script: every action's options checked).
#include "fuzz_util.h"
#include "script.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    const std::string path = fuzz::input_as_file(data, size, ".json");
    fuzz::expect_input_error_only("fuzz_script", [&] {
        const Script script = load_script(path);
        for (const ScriptAction& a : script.actions) (void)a.describe();
    });
    return 0;
}
