// Self-shadowing state: content keys of the hair and the lights decide what is recomputed.
#include "render/self_shadowing.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "input_error.h"

namespace hairshade {

namespace {

// FNV-1a over raw bytes (the content, not the address, identifies a hair or a light set).
uint64_t fnv1a(const void* data, size_t bytes, uint64_t h = 1469598103934665603ull) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

uint64_t hair_key(const StrandSet& hair) {
    uint64_t h = fnv1a(hair.points.data(), hair.points.size() * sizeof(glm::vec3));
    h = fnv1a(hair.radius.data(), hair.radius.size() * sizeof(float), h);
    return fnv1a(hair.strand_start.data(), hair.strand_start.size() * sizeof(uint32_t), h);
}

uint64_t head_key(const HeadMesh* head, uint64_t h) {
    if (!head || head->empty()) return h;
    h = fnv1a(head->positions.data(), head->positions.size() * sizeof(glm::vec3), h ^ 0x68656164u);
    return fnv1a(head->indices.data(), head->indices.size() * sizeof(uint32_t), h);
}

uint64_t light_key(const std::vector<SrbfLight>& lights) {
    uint64_t h = 1469598103934665603ull;
    for (const SrbfLight& l : lights) {
        float v[4] = {l.xi.x, l.xi.y, l.xi.z, l.lambda};
        h = fnv1a(v, sizeof v, h); // the amplitudes do not change the transmittance
    }
    return fnv1a(&h, 0, h ^ lights.size());
}

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

} // namespace

bool SelfShadowing::update(const StrandSet& hair, const std::vector<SrbfLight>& lights, const ShadowOptions& options,
                           const ProgressFn& progress, const HeadMesh* head) {
    if (!(options.extinction >= 0.0f) || !std::isfinite(options.extinction))
        throw InputError("shadows.extinction must be a number >= 0 (got " + std::to_string(options.extinction) + ")");
    if (options.resolution != 0 && (options.resolution < 8 || options.resolution > 512))
        throw InputError("shadows.resolution must be 0 (auto) or 8 .. 512 (got " + std::to_string(options.resolution) +
                         ")");
    if (options.lobe_samples < 1 || options.lobe_samples > kMaxLobeSamples)
        throw InputError("shadows.lobe_samples must be 1 .. 6 (got " + std::to_string(options.lobe_samples) + ")");
    uint64_t hk = head_key(head, hair_key(hair)), lk = light_key(lights);
    bool new_volume = hk != hair_key_ || options.resolution != resolution_;
    bool new_grid =
        new_volume || lk != light_key_ || options.extinction != extinction_ || options.lobe_samples != lobe_samples_;
    if (!new_grid) return false;
    if (new_volume) {
        auto t = std::chrono::steady_clock::now();
        if (progress) progress("density volume", 0.0);
        DensityOptions d;
        d.resolution = options.resolution;
        d.head = head;
        volume_ = build_density_volume(hair, d);
        density_seconds_ = seconds_since(t);
        if (progress) progress("density volume", 1.0);
    }
    auto t = std::chrono::steady_clock::now();
    TransmittanceOptions o;
    o.extinction = options.extinction;
    o.lobe_samples = options.lobe_samples;
    grid_ = effective_transmittance(volume_, lights, o, progress);
    transmittance_seconds_ = seconds_since(t);
    hair_key_ = hk, light_key_ = lk, resolution_ = options.resolution, extinction_ = options.extinction;
    lobe_samples_ = options.lobe_samples;
    return true;
}

} // namespace hairshade
