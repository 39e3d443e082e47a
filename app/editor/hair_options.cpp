// Hair panel options to and from the hair JSON.
#include "hair_options.h"

namespace hairshade {

namespace {

template <class T>
T value_of(const nlohmann::json& j, const char* key, T fallback) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return fallback;
    return j[key].get<T>();
}

void three_of(const nlohmann::json& j, const char* key, float out[3]) {
    if (!j.is_object() || !j.contains(key) || !j[key].is_array() || j[key].size() != 3) return;
    for (size_t k = 0; k < 3; ++k)
        if (j[key][k].is_number()) out[k] = j[key][k].get<float>();
}

} // namespace

HairOptions hair_options_of(const nlohmann::json& hair) {
    HairOptions o;
    if (!hair.is_object()) return o;
    o.up_axis = hair.value("up_axis", nlohmann::json("y")) == "z" ? 1 : 0;
    o.placement = hair.value("placement", nlohmann::json("auto")) == "none" ? 1 : 0;
    three_of(hair, "rotation", o.rotation_deg);
    three_of(hair, "offset", o.offset);
    o.scale = value_of(hair, "scale", o.scale);
    o.thickness = value_of(hair, "thickness", o.thickness);
    const nlohmann::json c = hair.value("children", nlohmann::json::object());
    o.children = value_of(c, "count", o.children);
    o.child_radius = value_of(c, "radius", o.child_radius);
    o.jitter = value_of(c, "jitter", o.jitter);
    o.clump = value_of(c, "clump", o.clump);
    o.length_variation = value_of(c, "length_variation", o.length_variation);
    o.child_seed = value_of(c, "seed", o.child_seed);
    const nlohmann::json v = hair.value("variation", nlohmann::json::object());
    o.variation_melanin = value_of(v, "melanin", o.variation_melanin);
    o.variation_beta_R = value_of(v, "beta_R", o.variation_beta_R);
    o.variation_seed = value_of(v, "seed", o.variation_seed);
    const nlohmann::json g = hair.value("gradient", nlohmann::json::object());
    o.gradient_melanin = value_of(g, "melanin", o.gradient_melanin);
    o.gradient_beta_R = value_of(g, "beta_R", o.gradient_beta_R);
    o.gradient_start = value_of(g, "start", o.gradient_start);
    return o;
}

nlohmann::json with_hair_options(nlohmann::json hair, const HairOptions& o) {
    if (!hair.is_object()) hair = nlohmann::json::object();
    if (hair.contains("file")) {
        auto set_or_drop = [&](const char* key, bool is_default, const nlohmann::json& v) {
            if (is_default) {
                hair.erase(key);
            } else {
                hair[key] = v;
            }
        };
        set_or_drop("up_axis", o.up_axis == 0, "z");
        set_or_drop("placement", o.placement == 0, "none");
        auto zero = [](const float v[3]) { return v[0] == 0.0f && v[1] == 0.0f && v[2] == 0.0f; };
        set_or_drop("rotation", zero(o.rotation_deg), {o.rotation_deg[0], o.rotation_deg[1], o.rotation_deg[2]});
        set_or_drop("offset", zero(o.offset), {o.offset[0], o.offset[1], o.offset[2]});
        set_or_drop("scale", o.scale == 1.0f, o.scale);
        if (o.thickness > 0.0f) hair.erase("radius"); // the panel's thickness replaces a scene's hair.radius
        set_or_drop("thickness", o.thickness <= 0.0f, o.thickness);
    }
    if (o.children > 0) {
        hair["children"] = {{"count", o.children},
                            {"radius", o.child_radius},
                            {"jitter", o.jitter},
                            {"clump", o.clump},
                            {"length_variation", o.length_variation},
                            {"seed", o.child_seed}};
    } else {
        hair.erase("children");
    }
    if (o.variation_melanin > 0.0f || o.variation_beta_R > 0.0f) {
        hair["variation"] = {
            {"melanin", o.variation_melanin}, {"beta_R", o.variation_beta_R}, {"seed", o.variation_seed}};
    } else {
        hair.erase("variation");
    }
    if (o.gradient_melanin != 1.0f || o.gradient_beta_R != 1.0f) {
        hair["gradient"] = {
            {"melanin", o.gradient_melanin}, {"beta_R", o.gradient_beta_R}, {"start", o.gradient_start}};
    } else {
        hair.erase("gradient");
    }
    return hair;
}

} // namespace hairshade
