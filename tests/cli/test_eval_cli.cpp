// `hairshade eval` as a user runs it: answers, and bad input of each kind (message, exit code 2).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

#include <nlohmann/json.hpp>

namespace {

struct EvalRun {
    int code;
    std::string out;
    std::string err;
};

EvalRun run_eval(const std::string& request, const std::string& args = "") {
    // names unique to this process and call: ctest runs the tests of this file in parallel processes
    static int calls = 0;
    std::string dir = ::testing::TempDir() + "/eval_" + std::to_string(getpid()) + "_" + std::to_string(++calls);
    std::string in = dir + "_in.json", out = dir + "_out.txt", err = dir + "_err.txt";
    std::ofstream(in) << request;
    std::string cmd = std::string(HAIRSHADE_BIN) + " eval " + args + " < " + in + " > " + out + " 2> " + err;
    int status = std::system(cmd.c_str());
    auto slurp = [](const std::string& f) {
        std::ifstream s(f);
        return std::string((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
    };
    return {WEXITSTATUS(status), slurp(out), slurp(err)};
}

TEST(EvalCli, AnswersSAndConvolveQueries) {
    EvalRun r = run_eval(R"({"params": {"eta": 1.55}, "queries": [
        {"op": "S", "wi": [0.1, -0.9, 0.2], "wo": [0.05, 0.9, 0.1]},
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "xu"},
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "reference"}]})");
    ASSERT_EQ(r.code, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["results"].size(), 3u);
    for (const auto& res : j["results"])
        for (const char* k : {"R", "TT", "TRT", "total"}) ASSERT_EQ(res[k].size(), 3u) << k;
    double xu = j["results"][1]["total"][1], ref = j["results"][2]["total"][1];
    EXPECT_GT(ref, 0.0);
    EXPECT_NEAR(xu / ref, 1.0, 0.2);
    double sum = double(j["results"][0]["R"][0]) + double(j["results"][0]["TT"][0]) + double(j["results"][0]["TRT"][0]);
    EXPECT_NEAR(double(j["results"][0]["total"][0]), sum, 1e-6 * sum);
}

// Method table: the convolution table's lookup, near the answer of the xu variant it is built from (by
// default the improved one, as the renderer's default builds it; "variant": "seed" the seed's).
TEST(EvalCli, ConvolveByTheTable) {
    EvalRun j = run_eval(R"({"queries": [
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "xu",
         "variant": "improved"},
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "table"},
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "table",
         "variant": "improved"},
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "xu"},
        {"op": "convolve", "wo": [0.1, 0.9, 0.3], "xi": [0.2, -0.5, 0.8], "lambda": 0.5, "method": "table",
         "variant": "seed"}]})");
    ASSERT_EQ(j.code, 0) << j.err;
    nlohmann::json a = nlohmann::json::parse(j.out);
    auto green = [&](int i) { return double(a["results"][size_t(i)]["total"][1]); };
    double xu = green(0), table = green(1), xu_seed = green(3), table_seed = green(4);
    EXPECT_EQ(green(2), table) << "the default table is the improved variant's";
    EXPECT_GT(table, 0.0);
    EXPECT_NE(table, xu);
    EXPECT_NEAR(table / xu, 1.0, 0.1);
    EXPECT_NE(table_seed, xu_seed);
    EXPECT_NEAR(table_seed / xu_seed, 1.0, 0.1);
    EXPECT_NE(table_seed, table) << "two closed forms, two tables";
}

// Directions of any length are normalised without over- or underflow.
TEST(EvalCli, HugeAndTinyVectorsAreDirections) {
    EvalRun a = run_eval(R"({"queries": [{"op": "S", "wi": [0, 1e300, 1e300], "wo": [0, 1, 0]},
                                         {"op": "S", "wi": [0, 1e-200, 1e-200], "wo": [0, 1, 0]},
                                         {"op": "S", "wi": [0, 1, 1], "wo": [0, 1, 0]}]})");
    ASSERT_EQ(a.code, 0) << a.err;
    nlohmann::json j = nlohmann::json::parse(a.out);
    double reference = j["results"][2]["total"][1];
    EXPECT_GT(reference, 0.0);
    EXPECT_EQ(double(j["results"][0]["total"][1]), reference);
    EXPECT_EQ(double(j["results"][1]["total"][1]), reference);
}

TEST(EvalCli, TableFormat) {
    EvalRun r = run_eval(R"({"queries": [{"op": "S", "wi": [0, 1, 0], "wo": [0, -1, 0]}]})", "--format table");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("TRT"), std::string::npos);
    EXPECT_NE(r.out.find("exact"), std::string::npos);
}

struct BadCase {
    const char* request;
    const char* message;
};

TEST(EvalCli, BadInputNamesTheProblemAndExitsTwo) {
    const BadCase cases[] = {
        {R"({"queries": [)", "malformed JSON"},
        {R"({"queries": [{"op": "S", "wi": [1e999, 0, 0], "wo": [0, 1, 0]}]})", "malformed JSON"},
        {R"({"queries": {"op": "S"}})", "request.queries: expected an array"},
        {R"([1, 2])", "expected a JSON object"},
        {R"({"queries": [], "extra": 1})", "unknown key 'extra'"},
        {R"({"params": {"eta": 9}, "queries": []})", "'eta' = 9"},
        {R"({"params": {"shine": 1}, "queries": []})", "unknown parameter 'shine'"},
        {R"({"params": {"sigma_a": [1, -1, 0]}, "queries": []})", "sigma_a[1]"},
        {R"({"params": {"eta": 1.55}})", "missing \"queries\""},
        {R"({"queries": [{"op": "S", "wi": [0, 0, 0], "wo": [0, 1, 0]}]})", "queries[0].wi: zero vector"},
        {R"({"queries": [{"op": "S", "wi": [0, 1], "wo": [0, 1, 0]}]})", "queries[0].wi: expected [x, y, z]"},
        {R"({"queries": [{"op": "S", "wi": [0, 1, 0], "wo": [0, 1, 0], "w": 1}]})", "unknown key 'w'"},
        {R"({"queries": [{"op": "fold"}]})", "unknown op 'fold'"},
        {R"({"queries": [{"wi": [0, 1, 0]}]})", "missing \"op\""},
        {R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0], "lambda": 0}]})", "lambda = 0"},
        {R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0]}]})", "missing 'lambda'"},
        {R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0], "lambda": 0.5, "method": "ren"}]})",
         "unknown method 'ren'"},
        {R"({"params": {"eccentricity": 0.9}, "queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0],
            "lambda": 0.5, "method": "table"}]})",
         "method \"table\" is for circular fibres"},
        {R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0], "lambda": 0.5, "m": 40}]})", "m = 40"},
        {R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0], "lambda": 0.5, "method": "reference",
            "variant": "seed"}]})",
         "variant: only with \"method\": \"xu\" or \"table\""},
        {R"({"queries": [{"op": "convolve", "wo": [0, 1, 0], "xi": [0, 1, 0], "lambda": 0.5, "method": "table",
            "variant": "best"}]})",
         "expected \"seed\" or \"improved\""},
    };
    for (const BadCase& c : cases) {
        EvalRun r = run_eval(c.request);
        EXPECT_EQ(r.code, 2) << c.request;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.request << "\n  got: " << r.err;
        EXPECT_TRUE(r.out.empty()) << c.request;
    }
}

TEST(EvalCli, BadFlagsExitTwo) {
    EvalRun r = run_eval("{}", "--format xml");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("format"), std::string::npos);
    int status = std::system((std::string(HAIRSHADE_BIN) + " frobnicate > /dev/null 2>&1").c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2);
}

} // namespace
