// Self-shadowing state: the density volume and the lights' effective transmittance, recomputed only when
// the hair, the lights or the shadow options change (never on a scattering-parameter edit).
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hair/density_volume.h"
#include "hair/head_mesh.h"
#include "hair/strands.h"
#include "hair/transmittance.h"
#include "progress.h"
#include "render/setting_spec.h"
#include "srbf/srbf_lights.h"

namespace hairshade {

// The scene's "shadows" object.
struct ShadowOptions {
    bool enabled = false;
    float extinction = kDefaultShadowExtinction; // sigma of T = exp(-sigma tau) (ranges: shadow_settings_spec)
    int resolution = 0;                          // density voxels along the hair's longest side; 0: auto
    int lobe_samples = kLobeSamples;             // cones a wide light's lobe is averaged over: 1 .. 6
};

// The scene's shadows keys (shadows.*), one for each member.
const std::vector<SettingSpec<ShadowOptions>>& shadow_settings_spec();

// Throws InputError naming the first shadows key out of its range ("shadows.resolution must be 0 (auto) or
// 8 .. 512 (got 4)").
void validate(const ShadowOptions& o);

class SelfShadowing {
public:
    // Brings the volume and the transmittance up to date for this hair, these lights and options: a
    // no-op (returns false) when none of them changed since the last call, else recomputes what depends
    // on the change (the density only when the hair or resolution changed) and returns true. `progress`
    // gets a stage name and its fraction done. A head (non-empty) is written into the volume as opaque
    // (DensityOptions::head), so that it shadows the hair; its content is part of the hair's key.
    bool update(const StrandSet& hair, const std::vector<SrbfLight>& lights, const ShadowOptions& options,
                const ProgressFn& progress = {}, const HeadMesh* head = nullptr);

    const DensityVolume& volume() const { return volume_; }
    const TransmittanceGrid& grid() const { return grid_; }
    double density_seconds() const { return density_seconds_; } // of the last recomputation
    double transmittance_seconds() const { return transmittance_seconds_; }

private:
    uint64_t hair_key_ = 0, light_key_ = 0;
    int resolution_ = -1;
    float extinction_ = -1.0f;
    int lobe_samples_ = -1;
    DensityVolume volume_;
    TransmittanceGrid grid_;
    double density_seconds_ = 0.0, transmittance_seconds_ = 0.0;
};

} // namespace hairshade
