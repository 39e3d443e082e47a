// Scene JSON: reading, overrides, and building the hair, lights, camera and settings it describes.
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "hair/hair_file.h"
#include "hair/children.h"
#include "hair/head.h"
#include "hair/seating.h"
#include "hair/melanin.h"
#include "hair/point_modifiers.h"
#include "hair/variation.h"
#include "input_error.h"
#include "scene/budget_settings.h"
#include "scene/params_json.h"
#include "scene/settings_json.h"
#include "fit/fit_cache.h"

namespace hairshade {

namespace {

using json = nlohmann::json;

const std::set<std::string> kTopKeys = {"description", "hair",    "lights",  "params", "camera",
                                        "render",      "shading", "shadows", "head",   "xu"};
const std::set<std::string> kHairKeys = {"procedural", "file",     "radius",    "scale",     "up_axis",
                                         "rotation",   "offset",   "placement", "thickness", "children",
                                         "variation",  "gradient", "paint",     "melanin",   "dye"};
const std::set<std::string> kVariationKeys = {"melanin", "beta_R", "seed"};
const std::set<std::string> kGradientKeys = {"melanin", "beta_R", "start"};
const std::set<std::string> kMelaninKeys = {"eumelanin", "pheomelanin"};
const std::set<std::string> kChildrenKeys = {"count", "radius", "jitter", "clump", "length_variation", "seed"};
const std::set<std::string> kProceduralKeys = {"style",  "strands", "segments",     "radius",      "seed",
                                               "layers", "wave",    "wave_periods", "curl_radius", "curl_turns"};
const std::set<std::string> kLightKeys = {"preset",       "count", "file",      "srbf",   "env",
                                          "rotation_deg", "seed",  "fit_width", "repair", "budget"};
const std::set<std::string> kCameraKeys = setting_keys(camera_settings_spec());
const std::set<std::string> kRenderKeys = [] {
    std::set<std::string> keys = setting_keys(render_settings_spec());
    keys.insert("error_budget"); // budget_settings.h: the probe's, not the renderer's
    return keys;
}();
const std::set<std::string> kShadowKeys = setting_keys(shadow_settings_spec());
const std::set<std::string> kHeadKeys = {"enabled", "file", "albedo"};
const std::set<std::string> kShadingKeys = setting_keys(shading_settings_spec());
const std::set<std::string> kXuKeys = setting_keys(xu_settings_spec());

std::string joined(const std::set<std::string>& keys) {
    std::string s;
    for (const std::string& k : keys) s += (s.empty() ? "" : ", ") + k;
    return s;
}

void check_keys(const json& obj, const std::set<std::string>& known, const std::string& where) {
    if (!obj.is_object()) throw InputError(where + " must be an object");
    for (const auto& item : obj.items())
        if (!known.count(item.key()))
            throw InputError("unknown key '" + where + "." + item.key() + "' (known: " + joined(known) + ")");
}

const std::set<std::string>* known_keys_under(const std::string& path) {
    if (path.empty()) return &kTopKeys;
    if (path == "hair") return &kHairKeys;
    if (path == "hair.procedural") return &kProceduralKeys;
    if (path == "hair.children") return &kChildrenKeys;
    if (path == "hair.variation") return &kVariationKeys;
    if (path == "hair.gradient") return &kGradientKeys;
    if (path == "hair.melanin") return &kMelaninKeys;
    if (path == "lights") return &kLightKeys;
    if (path == "camera") return &kCameraKeys;
    if (path == "render") return &kRenderKeys;
    if (path == "shadows") return &kShadowKeys;
    if (path == "head") return &kHeadKeys;
    if (path == "shading") return &kShadingKeys;
    if (path == "xu") return &kXuKeys;
    return nullptr;
}

template <class T>
T number(const json& obj, const char* key, T fallback, const std::string& where) {
    if (!obj.contains(key)) return fallback;
    return T(settings_json_detail::number_of(obj[key], where + "." + key, std::is_integral_v<T>));
}

bool boolean(const json& obj, const char* key, bool fallback, const std::string& where) {
    if (!obj.contains(key)) return fallback;
    return settings_json_detail::boolean_of(obj[key], where + "." + key);
}

std::string text(const json& obj, const char* key, const std::string& fallback, const std::string& where) {
    if (!obj.contains(key)) return fallback;
    return settings_json_detail::string_of(obj[key], where + "." + key);
}

std::string resolve(const std::string& path, const std::string& base_dir) {
    if (path.empty() || path[0] == '/' || base_dir.empty()) return path;
    return base_dir + "/" + path;
}

// The ellipsoid a file's roots are seated on (hair.placement auto): the default head's scalp, or the
// ellipsoid in head.file's mesh's bounding box.
Ellipsoid seating_target(const std::optional<HeadMesh>& head_file) {
    if (head_file) {
        Bounds b = bounds_of(*head_file);
        return Ellipsoid{b.center(), glm::max(0.5f * (b.max - b.min), glm::vec3(1e-6f))};
    }
    return *procedural_scalp(ProceduralHair{});
}

// hair.up_axis, rotation, scale, placement, offset, thickness (a file's seating), checked.
HairSeating seating_of(const json& j) {
    HairSeating s;
    std::string axis = text(j, "up_axis", "y", "hair");
    if (axis == "z") {
        s.up_axis = UpAxis::Z;
    } else if (axis != "y") {
        throw InputError("hair.up_axis must be \"y\" or \"z\" (got '" + axis + "')");
    }
    std::string placement = text(j, "placement", "auto", "hair");
    if (placement == "none") {
        s.placement = Placement::None;
    } else if (placement != "auto") {
        throw InputError("hair.placement must be \"auto\" or \"none\" (got '" + placement + "')");
    }
    if (j.contains("rotation")) s.rotation_deg = settings_json_detail::vec3_of(j["rotation"], "hair.rotation");
    if (j.contains("offset")) s.offset = settings_json_detail::vec3_of(j["offset"], "hair.offset");
    s.scale = number(j, "scale", s.scale, "hair");
    s.thickness = number(j, "thickness", s.thickness, "hair");
    if (j.contains("thickness") && !(s.thickness > 0.0f))
        throw InputError("hair.thickness must be a fibre diameter in (0, 2] world units");
    check_seating(s);
    return s;
}

// hair.children.*: none unless count > 0.
ChildStrands children_of(const json& j) {
    check_keys(j, kChildrenKeys, "hair.children");
    ChildStrands c;
    c.count = number(j, "count", c.count, "hair.children");
    c.radius = number(j, "radius", c.radius, "hair.children");
    c.jitter = number(j, "jitter", c.jitter, "hair.children");
    c.clump = number(j, "clump", c.clump, "hair.children");
    c.length_variation = number(j, "length_variation", c.length_variation, "hair.children");
    c.seed = number<uint32_t>(j, "seed", c.seed, "hair.children");
    check_children(c);
    return c;
}

// hair.variation.*: none unless an amount > 0.
StrandVariation variation_of(const json& j) {
    check_keys(j, kVariationKeys, "hair.variation");
    StrandVariation v;
    v.melanin = number(j, "melanin", v.melanin, "hair.variation");
    v.beta_R = number(j, "beta_R", v.beta_R, "hair.variation");
    v.seed = number<uint32_t>(j, "seed", v.seed, "hair.variation");
    check_variation(v);
    return v;
}

// hair.gradient.*: the identity unless a factor differs from 1.
StrandGradient gradient_of(const json& j) {
    check_keys(j, kGradientKeys, "hair.gradient");
    StrandGradient g;
    g.melanin = number(j, "melanin", g.melanin, "hair.gradient");
    g.beta_R = number(j, "beta_R", g.beta_R, "hair.gradient");
    g.start = number(j, "start", g.start, "hair.gradient");
    check_gradient(g);
    return g;
}

// hair.melanin.* (sigma_a from eumelanin and pheomelanin, replacing params.sigma_a) and hair.dye (an extra
// absorption added to sigma_a, per unit fibre radius as sigma_a is): after the params.
void apply_hair_colour(Scene& s, const json& hair, const json& params) {
    if (hair.contains("melanin")) {
        const json& m = hair["melanin"];
        check_keys(m, kMelaninKeys, "hair.melanin");
        Melanin mel;
        mel.eumelanin = number(m, "eumelanin", mel.eumelanin, "hair.melanin");
        mel.pheomelanin = number(m, "pheomelanin", mel.pheomelanin, "hair.melanin");
        if (!(mel.eumelanin >= 0.0 && mel.eumelanin <= 50.0 && mel.pheomelanin >= 0.0 && mel.pheomelanin <= 50.0))
            throw InputError("hair.melanin.eumelanin and pheomelanin must be in [0, 50]");
        if (params.is_object() && params.contains("sigma_a"))
            s.warnings.push_back("params.sigma_a is replaced by hair.melanin's");
        s.params.sigma_a = sigma_a_from_melanin(mel);
    }
    if (hair.contains("dye")) {
        glm::vec3 dye = settings_json_detail::vec3_of(hair["dye"], "hair.dye");
        for (int c = 0; c < 3; ++c) {
            if (!(dye[c] >= 0.0f && dye[c] <= 20.0f))
                throw InputError("hair.dye must be three absorptions in [0, 20] (got " + hair["dye"].dump() + ")");
            s.params.sigma_a[c] += double(dye[c]);
        }
    }
    validate(s.params);
}

// hair.file (seated by hair.up_axis .. hair.thickness, or hair.radius) or hair.procedural, then
// hair.children, hair.variation, hair.gradient and hair.paint; returns the procedural styles' scalp
std::optional<Ellipsoid> build_hair(Scene& s, const json& j, const std::string& base_dir,
                                    const std::optional<HeadMesh>& head_file, const StrandSet* arrays) {
    check_keys(j, kHairKeys, "hair");
    ChildStrands children = children_of(j.value("children", json::object()));
    StrandVariation variation = variation_of(j.value("variation", json::object()));
    StrandGradient gradient = gradient_of(j.value("gradient", json::object()));
    std::optional<Ellipsoid> scalp;
    if (arrays && (j.contains("file") || j.contains("procedural")))
        throw InputError("hair: give hair arrays or hair.file or hair.procedural, not two of them");
    if (j.contains("file") || arrays) {
        if (j.contains("procedural")) throw InputError("hair: give hair.file or hair.procedural, not both");
        std::string path = arrays ? std::string() : resolve(text(j, "file", "", "hair"), base_dir);
        const std::string source = arrays ? std::string("hair arrays") : "hair file " + path;
        float radius = number(j, "radius", 0.0f, "hair");
        if (j.contains("radius") && !(radius > 0.0f && radius <= 1.0f))
            throw InputError("hair.radius must be in (0, 1] world units");
        if (j.contains("radius") && j.contains("thickness"))
            throw InputError("hair: give hair.radius or hair.thickness (a diameter), not both");
        HairSeating seating = seating_of(j);
        if (radius > 0.0f) seating.thickness = 2.0f * radius;
        HairFileOptions options;
        options.radius = 0.5f * seating.thickness; // a file's zero thickness is then no error
        options.warnings = &s.warnings;
        if (arrays) { // as read_hair_file gives a file's strands: the radius option, then the checks
            s.hair = *arrays;
            if (options.radius > 0.0f) s.hair.radius.assign(s.hair.points.size(), options.radius);
            finalize_strands(s.hair, source.c_str());
        } else {
            s.hair = read_hair_file(path, options);
        }
        glm::vec3 growth = mean_growth(s.hair);
        Ellipsoid target = seating_target(head_file);
        SeatingResult seated = seat_hair(s.hair, seating, target, s.warnings);
        for (std::string& w : seating_warnings(s.hair, seating, seated, target, growth))
            s.warnings.push_back(source + ": " + w.substr(w.find(": ") + 2));
        s.hair_description = source;
    } else {
        for (const char* key : {"radius", "scale", "up_axis", "rotation", "offset", "placement", "thickness"})
            if (j.contains(key))
                throw InputError(std::string("hair.") + key +
                                 " applies to hair.file (procedural hair has hair.procedural.radius and grows on "
                                 "the head)");
        json p = j.value("procedural", json::object());
        check_keys(p, kProceduralKeys, "hair.procedural");
        ProceduralHair spec;
        spec.style = text(p, "style", spec.style, "hair.procedural");
        spec.strands = number(p, "strands", spec.strands, "hair.procedural");
        spec.segments = number(p, "segments", spec.segments, "hair.procedural");
        spec.radius = number(p, "radius", spec.radius, "hair.procedural");
        spec.seed = number<uint32_t>(p, "seed", spec.seed, "hair.procedural");
        spec.layers = number(p, "layers", spec.layers, "hair.procedural");
        if (p.contains("wave")) spec.wave = number(p, "wave", 0.0f, "hair.procedural");
        spec.wave_periods = number(p, "wave_periods", spec.wave_periods, "hair.procedural");
        spec.curl_radius = number(p, "curl_radius", spec.curl_radius, "hair.procedural");
        spec.curl_turns = number(p, "curl_turns", spec.curl_turns, "hair.procedural");
        s.hair = generate_hair(spec);
        s.hair_description = "procedural " + spec.style;
        scalp = procedural_scalp(spec);
    }
    if (children.count > 0) {
        size_t guides = s.hair.strand_count();
        s.hair = with_children(s.hair, children);
        s.hair_description +=
            " with " + std::to_string(children.count) + " children a guide (" + std::to_string(guides) + " guides)";
    }
    apply_variation(s.hair, variation); // after the children: each strand its own factors
    s.hair_gradient = gradient_modifiers(s.hair, gradient);
    if (j.contains("paint")) s.paint = load_paint_file(resolve(text(j, "paint", "", "hair"), base_dir), s.hair);
    s.hair.point_modifiers = combine_point_modifiers(s.hair_gradient, s.paint);
    return scalp;
}

float mean_root_radius(const StrandSet& hair) {
    double sum = 0.0;
    for (size_t k = 0; k < hair.strand_count(); ++k) sum += double(hair.radius[hair.strand_start[k]]);
    return hair.strand_count() ? float(sum / double(hair.strand_count())) : 0.0f;
}

// head.*: on by default. head.file an OBJ mesh; else the ellipsoid under the procedural scalp (its radii one
// fibre radius inside the roots), or for a hair file one fitted to its roots (fit_roots_ellipsoid, one mean
// root radius under the innermost root; no head, with a warning, when none fits); the sheet has none.
// head.file's mesh, read before the hair (a file's hair is seated on it); none without one or when disabled.
std::optional<HeadMesh> read_head_part(Scene& s, const json& j, const std::string& base_dir) {
    check_keys(j, kHeadKeys, "head");
    std::string file = j.contains("file") ? resolve(text(j, "file", "", "head"), base_dir) : std::string();
    if (j.contains("file") && file.empty()) throw InputError("head.file must name an OBJ file");
    if (file.empty() || !boolean(j, "enabled", true, "head")) return std::nullopt;
    return read_head_obj(file, &s.warnings);
}

void build_head(Scene& s, const json& j, const std::string& base_dir, const std::optional<Ellipsoid>& scalp,
                bool hair_from_file, std::optional<HeadMesh> head_file) {
    check_keys(j, kHeadKeys, "head");
    bool enabled = boolean(j, "enabled", true, "head");
    glm::vec3 albedo = HeadMesh{}.albedo;
    if (j.contains("albedo")) {
        albedo = settings_json_detail::vec3_of(j["albedo"], "head.albedo");
        for (int c = 0; c < 3; ++c)
            if (!(albedo[c] >= 0.0f && albedo[c] <= 1.0f))
                throw InputError("head.albedo must be three numbers in [0, 1] (got " + j["albedo"].dump() + ")");
    }
    std::string file = j.contains("file") ? resolve(text(j, "file", "", "head"), base_dir) : std::string();
    if (j.contains("file") && file.empty()) throw InputError("head.file must name an OBJ file");
    if (!enabled) {
        s.head_description = "no head (head.enabled false)";
        return;
    }
    float clearance = mean_root_radius(s.hair);
    if (!file.empty()) {
        s.head = std::move(*head_file);
        s.head_description = "head file " + file + " (" + std::to_string(s.head.triangle_count()) + " triangles)";
    } else if (scalp) {
        Ellipsoid e = *scalp;
        e.radii -= glm::vec3(clearance);
        s.head = ellipsoid_mesh(e);
        s.head_description = "ellipsoid under the procedural scalp";
    } else if (hair_from_file) {
        std::optional<Ellipsoid> e = fit_roots_ellipsoid(s.hair, clearance);
        if (e) {
            s.head = ellipsoid_mesh(*e);
            s.head_description = "ellipsoid fitted to the hair's roots";
        } else {
            s.head_description = "no head (no ellipsoid fits the hair's roots)";
            s.warnings.push_back("head: no ellipsoid fits the hair's roots; rendering without a head (give head.file, "
                                 "or head.enabled false to say so)");
        }
    } else {
        s.head_description = "no head (the sheet has no scalp)";
    }
    s.head.albedo = albedo;
}

// lights.env: the map, rotated, fitted with N SRBFs (through the cache)   seed §2
void fit_environment(Scene& s, const json& j, const std::string& base_dir, const ProgressFn& progress,
                     const LightCountStep& choose_light_count) {
    std::string path = resolve(text(j, "env", "", "lights"), base_dir);
    bool repair = boolean(j, "repair", false, "lights");
    auto map = std::make_shared<EnvironmentMap>(
        load_environment_map(path, repair ? RepairPolicy::Repair : RepairPolicy::Reject));
    map->rotation_deg = number(j, "rotation_deg", 0.0f, "lights");
    if (std::abs(map->rotation_deg) > 360.0f) throw InputError("lights.rotation_deg must be within -360 .. 360");
    SrbfFitOptions o;
    o.seed = number<uint32_t>(j, "seed", o.seed, "lights");
    o.fit_width = number(j, "fit_width", o.fit_width, "lights");
    if (o.fit_width < 8 || o.fit_width > 1024 || o.fit_width % 2)
        throw InputError("lights.fit_width must be even, 8 .. 1024");
    std::string chosen;
    if (j.contains("count") && j["count"].is_string()) {
        if (j["count"].get<std::string>() != "auto") throw InputError("lights.count must be 1 .. 128 or \"auto\"");
        double budget = number(j, "budget", kDefaultLightBudget, "lights");
        if (!(budget > 0.0 && budget < 1.0)) throw InputError("lights.budget must be in (0, 1)");
        if (!choose_light_count)
            throw InputError("lights.count \"auto\" chooses N by rendering, which this program does not do here; "
                             "give a number of lights (1 .. 128)");
        LightCountChoice c = choose_light_count(*map, s.params, budget, o, [&](const LightCountTrial& t) {
            char line[160];
            std::snprintf(line, sizeof line,
                          "%sN = %d gives a hair error of %.1f%% against the reference (budget %.0f%%)", kProgressLine,
                          t.lights, 100.0 * t.image_error, 100.0 * budget);
            if (progress) progress(line, 1.0);
        });
        o.lights = c.lights;
        char why[128];
        std::snprintf(why, sizeof why, "; N chosen for a %.0f%% budget: hair error %.1f%%", 100.0 * budget,
                      100.0 * c.image_error);
        chosen = why;
    } else {
        o.lights = number(j, "count", 40, "lights");
    }
    if (o.lights < 1 || o.lights > 128)
        throw InputError("lights.count must be 1 .. 128 or \"auto\" (got " + std::to_string(o.lights) + ")");
    o.progress = progress;
    bool cached = false;
    SrbfFitResult fit = fit_srbf_lights_cached(*map, o, default_fit_cache_dir(), &cached);
    s.lights = fit.lights;
    s.lights_description = path + " fitted with " + std::to_string(o.lights) + " SRBFs (" +
                           (cached ? "cached" : "new fit") + "; " + fit_error_summary(fit) + ")" + chosen;
    s.warnings.insert(s.warnings.end(), map->warnings.begin(), map->warnings.end());
    s.environment = map;
}

void build_lights(Scene& s, const json& j, const std::string& base_dir, const ProgressFn& progress,
                  const LightCountStep& choose_light_count) {
    check_keys(j, kLightKeys, "lights");
    int sources =
        int(j.contains("srbf")) + int(j.contains("file")) + int(j.contains("env")) + int(j.contains("preset"));
    if (sources > 1) throw InputError("lights: give one of env, file, srbf or preset");
    if (j.contains("env")) {
        fit_environment(s, j, base_dir, progress, choose_light_count);
    } else if (j.contains("srbf")) {
        s.lights = lights_from_json(j, "lights");
        s.lights_description = "scene SRBF list";
    } else if (j.contains("file")) {
        std::string path = resolve(text(j, "file", "", "lights"), base_dir);
        s.lights = lights_from_json(read_json_file(path, "lights file"), path);
        s.lights_description = path;
    } else {
        std::string preset = text(j, "preset", "studio", "lights");
        if (preset != "studio") throw InputError("unknown light preset '" + preset + "' (known: studio)");
        s.lights = studio_lights(number(j, "count", 5, "lights"));
        s.lights_description = "studio preset";
    }
}

// The camera frames the hair's bounds unless a scene places it (distance, eye or ortho_height).
void build_camera(Scene& s, const json& j) {
    check_keys(j, kCameraKeys, "camera");
    settings_from_json(j, camera_settings_spec(), "camera", s.camera);
    validate(s.camera);
    s.frame_camera = !j.contains("distance") && !j.contains("eye") && !j.contains("ortho_height");
}

void build_render(Scene& s, const json& j) {
    check_keys(j, kRenderKeys, "render");
    settings_from_json(j, render_settings_spec(), "render", s.render);
    error_budget_of(json{{"render", j}}); // checked here; render and the editor read it again
}

// Zinke et al. 2008's dual scattering (shading.multiple_scattering), kept in the render settings.
void build_shading(Scene& s, const json& j) {
    check_keys(j, kShadingKeys, "shading");
    settings_from_json(j, shading_settings_spec(), "shading", s.render);
}

// Xu's variant (xu.variant), kept in the render settings.
void build_xu(Scene& s, const json& j) {
    check_keys(j, kXuKeys, "xu");
    settings_from_json(j, xu_settings_spec(), "xu", s.render);
}

// seed §2 / Ren et al. 2010 §4: self-shadowing by the effective transmittance of each light. Validates the
// render settings too, once render.shadows follows shadows.enabled.
void build_shadows(Scene& s, const json& j) {
    check_keys(j, kShadowKeys, "shadows");
    settings_from_json(j, shadow_settings_spec(), "shadows", s.shadows);
    validate(s.shadows);
    s.render.shadows = s.shadows.enabled;
    validate(s.render);
}

json parse_value(const std::string& v) {
    try {
        return json::parse(v);
    } catch (const json::exception&) {} // not JSON, or a number beyond a double: read as below
    // JSON text must be UTF-8 (messages show values as JSON; the fuzzer found one that was not, issue 18)
    try {
        (void)json(v).dump();
    } catch (const json::type_error&) {
        throw InputError("'" + v + "' is not valid UTF-8 text");
    }
    if (std::count(v.begin(), v.end(), ',') == 2) {
        json arr = json::array();
        std::stringstream ss(v);
        for (std::string part; std::getline(ss, part, ',');) {
            try {
                arr.push_back(std::stod(part));
            } catch (const std::exception&) {
                throw InputError("'" + v + "' is not three numbers");
            }
        }
        return arr;
    }
    return v;
}

} // namespace

json read_json_file(const std::string& path, const char* what) {
    std::ifstream in(path);
    if (!in) throw InputError("cannot open " + std::string(what) + " " + path);
    try {
        return json::parse(in);
    } catch (const json::exception& e) { // parse errors, and numbers beyond a double (found by fuzzing, issue 18)
        throw InputError(std::string(what) + " " + path + " is not valid JSON: " + e.what());
    }
}

json read_scene_file(const std::string& path) {
    json j = read_json_file(path, "scene file");
    if (!j.is_object()) throw InputError("scene file " + path + " must hold a JSON object");
    return j;
}

std::string default_scene_path() {
    const char* env = std::getenv("HAIRSHADE_DATA_DIR");
    return (env && *env ? std::string(env) : std::string(HAIRSHADE_DATA_DIR)) + "/scenes/default.json";
}

void apply_override(json& scene, const std::string& assignment) {
    size_t eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
        throw InputError("--set expects key=value (got '" + assignment + "')");
    std::string key = assignment.substr(0, eq);
    json value = parse_value(assignment.substr(eq + 1));
    if (key.find('.') == std::string::npos) {
        if (!find_param(key))
            throw InputError("--set " + key + ": " + unknown_param_message(key) +
                             "; scene keys take a dotted path such as render.exposure");
        scene["params"][key] = value;
        return;
    }
    json* node = &scene;
    std::string path;
    std::stringstream ss(key);
    std::vector<std::string> parts;
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
    for (size_t i = 0; i < parts.size(); ++i) {
        const std::set<std::string>* known = known_keys_under(path);
        bool params_leaf = path == "params" && i + 1 == parts.size();
        if (params_leaf) {
            if (!find_param(parts[i])) throw InputError("--set " + key + ": " + unknown_param_message(parts[i]));
        } else if (!known || !known->count(parts[i])) {
            throw InputError("--set " + key + ": unknown key '" + parts[i] + "'" +
                             (known ? " (known under " + (path.empty() ? std::string("the scene") : path) + ": " +
                                          joined(*known) + ")"
                                    : ""));
        }
        if (i + 1 < parts.size()) {
            json& child = (*node)[parts[i]];
            if (child.is_null()) child = json::object();
            if (!child.is_object())
                throw InputError("--set " + key + ": " + parts[i] + " is not an object in the scene");
            node = &child;
            path += (path.empty() ? "" : ".") + parts[i];
        } else {
            (*node)[parts[i]] = value;
        }
    }
}

Scene build_scene(const json& j, const std::string& base_dir, const ProgressFn& fit_progress,
                  const LightCountStep& choose_light_count, const StrandSet* hair_arrays) {
    check_keys(j, kTopKeys, "scene");
    Scene s;
    json hair = j.value("hair", json::object());
    json head = j.value("head", json::object());
    std::optional<HeadMesh> head_file = read_head_part(s, head, base_dir);
    std::optional<Ellipsoid> scalp = build_hair(s, hair, base_dir, head_file, hair_arrays);
    build_head(s, head, base_dir, scalp, hair_arrays || (hair.is_object() && hair.contains("file")),
               std::move(head_file));
    s.params = params_from_json(j.value("params", json::object())); // before the lights: choosing N renders with them
    apply_hair_colour(s, hair, j.value("params", json::object()));
    build_lights(s, j.value("lights", json::object()), base_dir, fit_progress, choose_light_count);
    build_camera(s, j.value("camera", json::object()));
    build_render(s, j.value("render", json::object()));
    build_shading(s, j.value("shading", json::object()));
    build_xu(s, j.value("xu", json::object()));
    build_shadows(s, j.value("shadows", json::object()));
    if (s.frame_camera) frame_bounds(s.camera, bounds_of(s.hair), float(s.render.width) / float(s.render.height));
    return s;
}

} // namespace hairshade
