// Fuzz target: `hairshade eval` requests (app/eval_command.cpp's run_eval, engine/scene/params_json.cpp).
#include <sstream>

#include <nlohmann/json.hpp>

#include "eval_command.h"
#include "fuzz_util.h"

namespace {

using nlohmann::json;

// Keeps an execution fast: at most 8 queries, and method "xu" where one asks for "reference" (~80 ms a
// query) or "table" (a table build); both are parsed by the same code as "xu".
bool make_fast(json& request) {
    if (!request.is_object() || !request.contains("queries") || !request["queries"].is_array()) return true;
    json& queries = request["queries"];
    if (queries.size() > 8) return false;
    for (json& q : queries)
        if (q.is_object() && q.contains("method") && q["method"].is_string() && q["method"] != "xu") {
            if (q["method"] == "reference" || q["method"] == "table") q["method"] = "xu";
        }
    return true;
}

} // namespace

// Builds xu's tables (once a process, seconds under the sanitizers) before the first input, so that their
// cost is not taken for a slow input.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
    std::istringstream in(R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0], "lambda": 0.5}]})");
    std::ostringstream out, err;
    hairshade::run_eval(in, out, err, hairshade::EvalFormat::Json, 1);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace hairshade;
    std::string text = fuzz::input_as_text(data, size);
    try {
        json request = json::parse(text);
        if (!make_fast(request)) return 0;
        text = request.dump();
    } catch (const json::exception&) {
        // malformed JSON: run_eval's own parse error, as given
    }
    fuzz::expect_input_error_only("fuzz_eval", [&] {
        std::istringstream in(text);
        std::ostringstream out, err;
        run_eval(in, out, err, size % 2 ? EvalFormat::Table : EvalFormat::Json, 1);
    });
    return 0;
}
