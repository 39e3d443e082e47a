// Fitting N Gaussian SRBF lights (Xu's form, DESIGN §3) to an environment map, and the fit's error measures.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "image/env_map.h"
#include "progress.h"
#include "srbf/srbf_lights.h"

namespace hairshade {

struct SrbfFitOptions {
    int lights = 0;           // N, 1 .. 128
    uint32_t seed = 1;        // k-means++ seeding; the same seed gives bit-identical lights
    int fit_width = 128;      // the map is box-downsampled to this width (height width / 2) for fitting
    int max_iterations = 100; // Levenberg-Marquardt iterations in all (0: the initialisation only)
    // Called with a stage name ("downsample", "initialise", "amplitudes", "optimise", "measure") and the
    // fraction of that stage done, 0 .. 1. Optional.
    ProgressFn progress;
};

// The glossy kernel of the error measures: a normalised Gaussian SRBF of this bandwidth about the normal.
constexpr double kGlossyMeasureLambda = 0.3;

// Relative L2 errors of a light set against a map; each 0 for a perfect fit.
struct SrbfFitErrors {
    double radiance_rel_l2 =
        0.0; // sqrt(sum Omega |fit - map|^2 / sum Omega |map|^2) over texels and RGB, full resolution,
             // the fit taken as its mean over each texel
    // The same over 256 Fibonacci normals of the map's and the fit's convolutions with max(0, n.w) / pi
    // (diffuse) and with the normalised kGlossyMeasureLambda SRBF (glossy), both by the same quadrature
    // over the map's texels at 256 x 128 (the map's own resolution if smaller).
    double diffuse_rel_error = 0.0;
    double glossy_rel_error = 0.0;
};

struct SrbfFitResult {
    std::vector<SrbfLight> lights;
    double radiance_rel_l2 = 0.0;
    double diffuse_rel_error = 0.0;
    double glossy_rel_error = 0.0;
    // radiance_rel_l2 at the fitting resolution (texel means against the downsampled map): what the
    // optimisation lowers. The full-resolution one also counts detail finer than the fitting map's texels
    // (a sun's disc, a softbox's edge), which no fit at that resolution can follow.
    double fit_radiance_rel_l2 = 0.0;
    double seconds = 0.0; // wall time of the fit (downsampling, initialisation, optimisation; not the measures)
    int iterations = 0;   // Levenberg-Marquardt iterations taken
};

// On the map box-downsampled to fit_width: weighted k-means on the sphere (weights luminance x solid angle,
// k-means++ seeding from `seed`), widths from the clusters' spread, amplitudes by non-negative least
// squares; then Ceres Levenberg-Marquardt over all centres, bandwidths and RGB amplitudes (>= 0) on the
// residuals sqrt(Omega) (fit - map) per texel and channel, the fit taken as its mean over each texel.
// It runs single-threaded in rounds over sparse supports (the texels each light can reach), with the
// amplitudes re-solved between rounds and lights that carry no energy moved to where the fit falls
// shortest. Lambda lies in [a sixth of a fitting texel, 4]. Deterministic for a given map and options.
// Throws InputError for N outside 1 .. 128, fit_width odd or < 8, max_iterations < 0, a map that is not
// 2:1 RGB or has NaN / infinite texels.
SrbfFitResult fit_srbf_lights(const EnvironmentMap& map, const SrbfFitOptions& options);

// The error measures of any light set against a map (the fit's own, or e.g. a preset's).
SrbfFitErrors measure_srbf_fit(const EnvironmentMap& map, const std::vector<SrbfLight>& lights);

// The fit's errors in words, those of the lighting hair sees first: "diffuse error 1.2%, glossy 3.4% (the
// lighting hair sees); radiance 101.1% (the relative L2 of the map's radiance, dominated by small bright
// sources such as a sun)", and with `fitting_resolution` the radiance error at the fitting resolution too.
std::string fit_error_summary(const SrbfFitResult& r, bool fitting_resolution = false);

} // namespace hairshade
