// SRBF fit cache: content hash, JSON files (lights plus the fit's measures), atomic writes.
#include "fit/fit_cache.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "input_error.h"
#include "io/atomic_file.h"

namespace hairshade {

namespace {

constexpr int kCacheFormat =
    2; // bump when the fit or the file changes meaning (2: the final fitter of issue 4's first stop)

struct Fnv1a {
    uint64_t h = 1469598103934665603ull;
    void add(const void* data, size_t bytes) {
        const unsigned char* p = static_cast<const unsigned char*>(data);
        for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    }
    template <class T>
    void add(const T& v) {
        add(&v, sizeof v);
    }
};

nlohmann::json result_to_json(const SrbfFitResult& r, const SrbfFitOptions& o) {
    nlohmann::json j = lights_to_json(r.lights);
    j["fit"] = {{"lights", o.lights},
                {"seed", o.seed},
                {"fit_width", o.fit_width},
                {"iterations", r.iterations},
                {"seconds", r.seconds},
                {"radiance_rel_l2", r.radiance_rel_l2},
                {"fit_radiance_rel_l2", r.fit_radiance_rel_l2},
                {"diffuse_rel_error", r.diffuse_rel_error},
                {"glossy_rel_error", r.glossy_rel_error}};
    return j;
}

bool read_cached(const std::string& path, size_t lights, SrbfFitResult& out) {
    std::ifstream in(path);
    if (!in) return false;
    try {
        nlohmann::json j = nlohmann::json::parse(in);
        out.lights = lights_from_json(j, path);
        const nlohmann::json& f = j.at("fit");
        out.iterations = f.at("iterations").get<int>();
        out.seconds = f.at("seconds").get<double>();
        out.radiance_rel_l2 = f.at("radiance_rel_l2").get<double>();
        out.fit_radiance_rel_l2 = f.at("fit_radiance_rel_l2").get<double>();
        out.diffuse_rel_error = f.at("diffuse_rel_error").get<double>();
        out.glossy_rel_error = f.at("glossy_rel_error").get<double>();
        return out.lights.size() == lights;
    } catch (const std::exception&) {
        return false; // a damaged cache entry is refitted
    }
}

// A cache that cannot be written is not an error: the fit is simply redone next time.
void write_cached(const std::string& dir, const std::string& path, const nlohmann::json& j) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    try {
        write_file_atomically(path, j.dump(1) + "\n", "fit cache");
    } catch (const InputError&) {}
}

} // namespace

std::string default_fit_cache_dir() {
    if (const char* d = std::getenv("HAIRSHADE_CACHE_DIR"); d && *d) return d;
    if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/hairshade/fits";
    if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/hairshade/fits";
    return "/tmp/hairshade-fits";
}

std::string text_cache_key(const std::string& text) {
    Fnv1a f;
    f.add(text.data(), text.size());
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
    return hex;
}

std::string fit_cache_key(const EnvironmentMap& map, const SrbfFitOptions& o) {
    Fnv1a f;
    f.add(kCacheFormat);
    f.add(map.radiance.width);
    f.add(map.radiance.height);
    f.add(map.radiance.channels);
    f.add(map.radiance.pixels.data(), map.radiance.pixels.size() * sizeof(float));
    f.add(map.rotation_deg);
    f.add(o.lights);
    f.add(o.seed);
    f.add(o.fit_width);
    f.add(o.max_iterations);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
    return hex;
}

SrbfFitResult fit_srbf_lights_cached(const EnvironmentMap& map, const SrbfFitOptions& options,
                                     const std::string& cache_dir, bool* from_cache) {
    std::string path = cache_dir + "/" + fit_cache_key(map, options) + ".json";
    SrbfFitResult r;
    if (read_cached(path, size_t(options.lights), r)) {
        if (from_cache) *from_cache = true;
        return r;
    }
    r = fit_srbf_lights(map, options);
    write_cached(cache_dir, path, result_to_json(r, options));
    if (from_cache) *from_cache = false;
    return r;
}

} // namespace hairshade
