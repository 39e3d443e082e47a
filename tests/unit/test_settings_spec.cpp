// The render, camera and shadows key tables: every key round-trips through JSON and --set, every value out of
// its range is refused naming its key, and the cross-field checks of validate().
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "input_error_of.h"
#include "glsl_mirror.h"
#include "input_error.h"
#include "render/camera.h"
#include "render/render_settings.h"
#include "render/self_shadowing.h"
#include "scene/scene.h"
#include "scene/settings_json.h"

namespace hairshade {
namespace {

using test::input_error_of;

using json = nlohmann::json;

// The smallest scene there is: one strand of one segment under one studio light.
json tiny_scene() {
    return {{"hair", {{"procedural", {{"style", "sheet"}, {"strands", 1}, {"segments", 1}}}}},
            {"lights", {{"preset", "studio"}, {"count", 1}}}};
}

float as_float(const json& j) { return j.get<float>(); }

// The section of a scene a table's struct is parsed into.
const RenderSettings& section_of(const Scene& s, const RenderSettings*) { return s.render; }
const Camera& section_of(const Scene& s, const Camera*) { return s.camera; }
const ShadowOptions& section_of(const Scene& s, const ShadowOptions*) { return s.shadows; }

// Every key's value as text, for comparing two structs key by key.
template <class S>
std::vector<std::string> values_of(const S& v, const std::vector<SettingSpec<S>>& specs) {
    std::vector<std::string> out;
    for (const SettingSpec<S>& s : specs) out.push_back(std::string(s.key) + "=" + setting_value_text(s, v));
    return out;
}

// The value of a number setting (an int or a float member) in `v`.
template <class S>
double number_in(const SettingSpec<S>& s, const S& v) {
    if (auto m = std::get_if<int S::*>(&s.field)) return v.*(*m);
    return v.*std::get<float S::*>(s.field);
}

// A valid value of `s` other than its default `d`'s, as JSON.
template <class S>
json other_value(const SettingSpec<S>& s, const S& d) {
    if (auto m = std::get_if<bool S::*>(&s.field)) return !(d.*(*m));
    if (auto c = std::get_if<ChoiceField<S>>(&s.field)) return c->name((c->get(d) + 1) % c->count);
    if (std::holds_alternative<OptionalVec3Field<S>>(s.field)) return {1.0, 2.0, 3.0};
    if (auto m = std::get_if<glm::vec3 S::*>(&s.field)) {
        const glm::vec3 x = d.*(*m) + glm::vec3(0.5f, 1.0f, 1.5f);
        return {x.x, x.y, x.z};
    }
    const bool whole = std::holds_alternative<int S::*>(s.field);
    const double now = number_in(s, d), mid = 0.5 * (s.range.min + s.range.max);
    for (double v : {s.slider_max, s.range.max, whole ? std::floor(mid) : mid, now + 1.0, s.range.min})
        if (std::isfinite(v) && v != now && s.range.contains(v) && (!whole || v == std::floor(v))) return v;
    ADD_FAILURE() << s.key << ": no other valid value found";
    return now;
}

// Values just outside the range of a number setting (none for a side without a bound).
template <class S>
std::vector<json> outside_values(const SettingSpec<S>& s) {
    std::vector<json> out;
    const SettingRange& r = s.range;
    if (std::isfinite(r.min)) {
        double v = r.min_open ? r.min : r.min - 1.0;
        if (!(r.zero_means && v == 0.0)) out.push_back(v);
    }
    if (std::isfinite(r.max)) out.push_back(r.max_open ? r.max : r.max + 1.0);
    return out;
}

// A scene whose `section` object is `obj`; the render section's shadows on when its view needs them.
json scene_with(const std::string& section, const json& obj) {
    json j = tiny_scene();
    j[section] = obj;
    if (section == "render" && obj.value("view", "") == "transmittance") j["shadows"] = {{"enabled", true}};
    return j;
}

template <class S>
void expect_round_trips(const std::string& section, const std::vector<SettingSpec<S>>& specs) {
    const S defaults{};
    // the defaults, written out and read back, are the defaults
    json obj;
    settings_to_json(defaults, specs, obj);
    for (const SettingSpec<S>& s : specs) {
        if (!std::holds_alternative<OptionalVec3Field<S>>(s.field)) {
            EXPECT_TRUE(obj.contains(s.key)) << section << "." << s.key << " is not written";
        }
    }
    Scene read = build_scene(scene_with(section, obj), ".");
    EXPECT_EQ(values_of(section_of(read, &defaults), specs), values_of(defaults, specs)) << section;
    // and so is each as --set writes it, as text (onto the defaults written out: a camera given a distance is
    // not framed on the hair, which would move its target)
    for (const SettingSpec<S>& s : specs) {
        const std::string text = setting_value_text(s, defaults);
        if (text == "none") continue; // an unset camera.eye has no text
        json j = scene_with(section, obj);
        apply_override(j, section + "." + s.key + "=" + text);
        Scene t = build_scene(j, ".");
        EXPECT_EQ(setting_value_text(s, section_of(t, &defaults)), text) << section << "." << s.key;
    }
    // a value other than the default reaches its member and is written back as it was given
    for (const SettingSpec<S>& s : specs) {
        SCOPED_TRACE(section + "." + s.key);
        json given = obj;
        given[s.key] = other_value(s, defaults);
        Scene t = build_scene(scene_with(section, given), ".");
        json back;
        settings_to_json(section_of(t, &defaults), specs, back);
        if (given[s.key].is_number())
            EXPECT_FLOAT_EQ(as_float(back[s.key]), as_float(given[s.key]));
        else if (given[s.key].is_array())
            for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(as_float(back[s.key][c]), as_float(given[s.key][c]));
        else
            EXPECT_EQ(back[s.key], given[s.key]);
        EXPECT_NE(setting_value_text(s, section_of(t, &defaults)), setting_value_text(s, defaults));
    }
}

TEST(SettingsSpec, EveryKeyRoundTripsThroughJsonAndSet) {
    expect_round_trips("render", render_settings_spec());
    expect_round_trips("camera", camera_settings_spec());
    expect_round_trips("shadows", shadow_settings_spec());
    expect_round_trips("shading", shading_settings_spec());
}

template <class S>
void expect_out_of_range_refused(const std::string& section, const std::vector<SettingSpec<S>>& specs) {
    for (const SettingSpec<S>& s : specs) {
        const std::string key = section + "." + s.key;
        SCOPED_TRACE(key);
        std::vector<json> bad;
        if (std::holds_alternative<int S::*>(s.field) || std::holds_alternative<float S::*>(s.field))
            bad = outside_values(s);
        if (std::holds_alternative<glm::vec3 S::*>(s.field) || std::holds_alternative<OptionalVec3Field<S>>(s.field))
            for (const json& v : outside_values(s)) bad.push_back({v, 0.5, 0.5});
        for (const json& v : bad) {
            const std::string m = input_error_of([&] { build_scene(scene_with(section, {{s.key, v}}), "."); });
            EXPECT_NE(m.find(key + " must"), std::string::npos) << v << ": " << m;
        }
        // every range refuses NaN, which JSON cannot hold: validate() is the check
        S v{};
        if (auto m = std::get_if<float S::*>(&s.field)) {
            v.*(*m) = std::numeric_limits<float>::quiet_NaN();
            EXPECT_NE(input_error_of([&] { validate(v); }).find(key + " must"), std::string::npos);
        }
        // a value of another type names the key and quotes the value
        const std::string m = input_error_of([&] { build_scene(scene_with(section, {{s.key, "abc"}}), "."); });
        EXPECT_NE(m.find(key), std::string::npos) << m;
        EXPECT_NE(m.find("abc"), std::string::npos) << m;
    }
}

TEST(SettingsSpec, ValuesOutOfRangeAreRefusedNamingTheirKey) {
    expect_out_of_range_refused("render", render_settings_spec());
    expect_out_of_range_refused("camera", camera_settings_spec());
    expect_out_of_range_refused("shadows", shadow_settings_spec());
    expect_out_of_range_refused("shading", shading_settings_spec());
}

// The ranges as they were before the tables (scene files depend on them): both ends of each accepted.
TEST(SettingsSpec, RangesAreThoseScenesHaveAlwaysHad) {
    auto accepted = [](const std::string& section, const json& obj) {
        return input_error_of([&] { build_scene(scene_with(section, obj), "."); }).empty();
    };
    for (const char* key : {"width", "height"}) {
        EXPECT_TRUE(accepted("render", {{key, 1}}));
        EXPECT_TRUE(accepted("render", {{key, 16384}}));
        EXPECT_FALSE(accepted("render", {{key, 16385}}));
    }
    EXPECT_TRUE(accepted("render", {{"samples", 32}}));
    EXPECT_FALSE(accepted("render", {{"samples", 33}}));
    EXPECT_TRUE(accepted("render", {{"quadrature_intervals", 2}}));
    EXPECT_TRUE(accepted("render", {{"quadrature_intervals", 8}}));
    EXPECT_FALSE(accepted("render", {{"quadrature_intervals", 9}}));
    EXPECT_TRUE(accepted("render", {{"reference_directions", 6}}));
    EXPECT_TRUE(accepted("render", {{"reference_directions", 1572864}}));
    EXPECT_FALSE(accepted("render", {{"reference_directions", 5}}));
    EXPECT_TRUE(accepted("render", {{"reference_chunk", 1}}));
    EXPECT_TRUE(accepted("render", {{"reference_chunk", 1000000}}));
    EXPECT_TRUE(accepted("render", {{"exposure", -30}}));
    EXPECT_FALSE(accepted("render", {{"exposure", 30.5}}));
    EXPECT_TRUE(accepted("render", {{"lobe_gains", {0, 0, 1000}}}));
    EXPECT_FALSE(accepted("render", {{"width_scale", 0}}));
    EXPECT_TRUE(accepted("render", {{"width_scale", 100}}));
    EXPECT_TRUE(accepted("render", {{"max_shades", 32}}));
    EXPECT_TRUE(accepted("render", {{"lod_min_width_px", 0}}));
    EXPECT_TRUE(accepted("render", {{"lod_min_width_px", 16}}));
    EXPECT_FALSE(accepted("render", {{"lod_min_fraction", 0}}));
    EXPECT_TRUE(accepted("render", {{"lod_min_fraction", 1}}));
    EXPECT_TRUE(accepted("camera", {{"pitch_deg", -89}}));
    EXPECT_FALSE(accepted("camera", {{"pitch_deg", 89.5}}));
    EXPECT_TRUE(accepted("camera", {{"yaw_deg", -720}}));
    EXPECT_FALSE(accepted("camera", {{"fov_deg", 1}}));
    EXPECT_TRUE(accepted("camera", {{"fov_deg", 169.9}}));
    EXPECT_FALSE(accepted("camera", {{"ortho_height", 0}}));
    EXPECT_TRUE(accepted("shadows", {{"extinction", 0}}));
    EXPECT_TRUE(accepted("shadows", {{"extinction", 100}}));
    EXPECT_TRUE(accepted("shadows", {{"resolution", 0}}));
    EXPECT_TRUE(accepted("shadows", {{"resolution", 8}}));
    EXPECT_TRUE(accepted("shadows", {{"resolution", 512}}));
    EXPECT_FALSE(accepted("shadows", {{"resolution", 7}}));
    EXPECT_FALSE(accepted("render", {{"samples", 2.5}}));
    EXPECT_FALSE(accepted("render", {{"width", 1e12}}));
}

TEST(SettingsSpec, MessagesSayTheRangeAndTheValue) {
    auto message = [](const std::string& section, const json& obj) {
        return input_error_of([&] { build_scene(scene_with(section, obj), "."); });
    };
    EXPECT_EQ(message("render", {{"samples", 0}}), "render.samples must be 1 .. 32 (got 0)");
    EXPECT_EQ(message("render", {{"width_scale", 0}}), "render.width_scale must be in (0, 100] (got 0)");
    EXPECT_EQ(message("render", {{"lobe_gains", {1, -1, 0}}}),
              "render.lobe_gains must not be negative (got [1, -1, 0])");
    EXPECT_EQ(message("render", {{"reference_chunk", 0}}), "render.reference_chunk must be at least 1 (got 0)");
    EXPECT_EQ(message("render", {{"exposure", 31}}), "render.exposure must be -30 .. 30 stops (got 31)");
    EXPECT_EQ(message("render", {{"lod_min_width_px", 17}}),
              "render.lod_min_width_px must be 0 (off) .. 16 px (got 17)");
    EXPECT_EQ(message("render", {{"method", "magic"}}),
              "render.method must be one of xu, reference, table, directional, kajiya-kay (got 'magic')");
    EXPECT_EQ(message("render", {{"tone_curve", 2}}), "render.tone_curve must be a string (got 2)");
    EXPECT_EQ(message("camera", {{"distance", 0}}), "camera.distance must be positive (got 0)");
    EXPECT_EQ(message("camera", {{"target", {1, 2}}}), "camera.target must be [x, y, z] (got [1,2])");
    EXPECT_EQ(message("shadows", {{"resolution", 4}}),
              "shadows.resolution must be 0 (auto) or 8 .. 512 voxels (got 4)");
    EXPECT_EQ(message("shadows", {{"enabled", 1}}), "shadows.enabled must be true or false (got 1)");
}

TEST(SettingsSpec, ValidateChecksWhatTheRendererCannotDraw) {
    RenderSettings s;
    EXPECT_NO_THROW(validate(s));
    s.view = RenderView::Transmittance;
    EXPECT_NE(input_error_of([&] { validate(s); }).find("needs shadows.enabled"), std::string::npos);
    s.shadows = true;
    EXPECT_NO_THROW(validate(s));
    s = RenderSettings{};
    s.method = ShadingMethod::Reference, s.path = ShadingPath::Forward, s.depth_prepass = false;
    EXPECT_NE(input_error_of([&] { validate(s); }).find("needs the depth pre-pass"), std::string::npos);
    s.path = ShadingPath::Deferred; // the deferred path's visibility pass is its pre-pass
    EXPECT_NO_THROW(validate(s));
    s = RenderSettings{};
    s.quadrature_intervals = 9; // checked once, here, for the scene, the editor and (later) the renderer
    EXPECT_EQ(input_error_of([&] { validate(s); }), "render.quadrature_intervals must be 2 .. 8 (got 9)");
    // the scene parser runs the same checks
    json j = tiny_scene();
    j["render"] = {{"view", "transmittance"}};
    EXPECT_NE(input_error_of([&] { build_scene(j, "."); }).find("render.view \"transmittance\" needs shadows.enabled"),
              std::string::npos);
}

TEST(SettingsSpec, ToneCurvesAreTheShadersAndNamed) {
    EXPECT_EQ(int(ToneCurve::Clamp), sl::HS_TONEMAP_CLAMP);
    EXPECT_EQ(int(ToneCurve::Reinhard), sl::HS_TONEMAP_REINHARD);
    EXPECT_EQ(int(ToneCurve::Aces), sl::HS_TONEMAP_ACES);
    for (ToneCurve c : {ToneCurve::Clamp, ToneCurve::Reinhard, ToneCurve::Aces}) {
        EXPECT_EQ(parse_tone_curve(tone_curve_name(c)), c);
    }
    EXPECT_NE(input_error_of([] { parse_tone_curve("filmic"); }).find("filmic"), std::string::npos);
    EXPECT_EQ(RenderSettings{}.tone_curve, ToneCurve::Aces);
}

// The editor's sliders stay inside the valid ranges they come from.
TEST(SettingsSpec, SliderRangesLieInsideTheValidRanges) {
    auto check = [](const auto& specs) {
        for (const auto& s : specs) {
            if (s.slider_min == 0.0 && s.slider_max == 0.0) continue;
            EXPECT_LT(s.slider_min, s.slider_max) << s.key;
            EXPECT_TRUE(s.range.contains(s.slider_min) && s.range.contains(s.slider_max)) << s.key;
        }
    };
    check(render_settings_spec());
    check(camera_settings_spec());
    check(shadow_settings_spec());
}

// Every table key is a key the scene takes, and nothing else is.
TEST(SettingsSpec, KnownKeysAreTheTables) {
    json j = tiny_scene();
    for (const char* section : {"render", "camera", "shadows", "shading"}) {
        const std::string m = input_error_of([&] { apply_override(j, std::string(section) + ".nosuch=1"); });
        EXPECT_NE(m.find("known under " + std::string(section)), std::string::npos) << m;
    }
    const std::string m = input_error_of([&] { apply_override(j, "render.nosuch=1"); });
    for (const SettingSpec<RenderSettings>& s : render_settings_spec())
        EXPECT_NE(m.find(s.key), std::string::npos) << s.key << " is not listed in: " << m;
    EXPECT_EQ(setting_keys(render_settings_spec()).size(), render_settings_spec().size()) << "a key twice";
}

} // namespace
} // namespace hairshade
