// Parameter names, defaults, validation messages and JSON round trips (DESIGN §3).
#include <gtest/gtest.h>

#include <cmath>

#include "input_error_of.h"
#include "input_error.h"
#include "scene/params_json.h"

namespace hairshade {
namespace {

using test::input_error_of;

TEST(Params, DefaultsAreDesignValuesAndValid) {
    FiberParams p;
    EXPECT_EQ(p.eta, 1.55);
    EXPECT_EQ(p.alpha_R_deg, -7.5);
    EXPECT_EQ(p.beta_R_deg, 7.5);
    EXPECT_EQ(p.eccentricity, 1.0);
    EXPECT_EQ(p.w_c_deg, 15.0);
    EXPECT_EQ(p.delta_eta, 0.3);
    EXPECT_EQ(p.k_G, 1.0);
    EXPECT_EQ(p.delta_h_M, 0.5);
    EXPECT_NO_THROW(validate(p));
}

TEST(Params, OutOfRangeAndNaNNameTheParameter) {
    FiberParams p;
    p.eta = 3.2;
    EXPECT_NE(input_error_of([&] { validate(p); }).find("'eta' = 3.2"), std::string::npos);
    p = FiberParams{};
    p.sigma_a[2] = std::nan("");
    EXPECT_NE(input_error_of([&] { validate(p); }).find("sigma_a[2]"), std::string::npos);
    p = FiberParams{};
    EXPECT_NE(input_error_of([&] { set_param(p, "beta_R_deg", {0.1}); }).find("beta_R_deg"), std::string::npos);
    EXPECT_EQ(p.beta_R_deg, 7.5); // a rejected value leaves the parameter as it was
    EXPECT_NE(input_error_of([&] { set_param(p, "roughness", {1.0}); }).find("unknown parameter 'roughness'"),
              std::string::npos);
}

TEST(Params, JsonRoundTripAndErrors) {
    FiberParams p;
    p.eta = 1.6;
    p.sigma_a = {0.1, 0.2, 0.3};
    FiberParams q = params_from_json(params_to_json(p));
    EXPECT_EQ(q.eta, 1.6);
    EXPECT_EQ(q.sigma_a[1], 0.2);
    EXPECT_EQ(params_from_json(nlohmann::json{{"sigma_a", 0.7}}).sigma_a[2], 0.7);
    EXPECT_NE(input_error_of([] {
                  params_from_json(nlohmann::json{{"eta", "high"}});
              }).find("params.eta"),
              std::string::npos);
    // the value given is quoted, so that a typo shows
    EXPECT_NE(input_error_of([] {
                  params_from_json(nlohmann::json{{"eta", "abc"}});
              }).find("params.eta: expected a number (got \"abc\")"),
              std::string::npos);
    EXPECT_NE(input_error_of([] {
                  params_from_json(nlohmann::json{{"sigma_a", {1, "x", 2}}});
              }).find("[1,\"x\",2]"),
              std::string::npos);
    EXPECT_NE(input_error_of([] {
                  params_from_json(nlohmann::json{{"colour", 1}});
              }).find("unknown parameter 'colour'"),
              std::string::npos);
    EXPECT_NE(input_error_of([] {
                  params_from_json(nlohmann::json{{"sigma_a", {1, 2}}});
              }).find("sigma_a"),
              std::string::npos);
}

} // namespace
} // namespace hairshade
