// Hair colour from melanin: eumelanin and pheomelanin concentrations to the absorption sigma_a and back.
#pragma once
#include <array>

namespace hairshade {

// Concentrations of the two melanins (d'Eon et al. 2011's units: about 0 for white hair, 1.3 brown, 8 black).
struct Melanin {
    double eumelanin = 1.3;
    double pheomelanin = 0.0;
};

// sigma_a (per unit fibre radius, DESIGN §3) = eumelanin sigma_eu + pheomelanin sigma_pheo, with the
// absorption spectra (RGB) of d'Eon, Francois, Hill, Letteri and Aubry, "An Energy-Conserving Hair
// Reflectance Model", EGSR 2011 — the mapping pbrt-v3 uses for its hair material. 1.3 eumelanin gives
// the bundled scene's brown (0.54, 0.91, 1.78).
std::array<double, 3> sigma_a_from_melanin(const Melanin& m);

// The concentrations (both >= 0) whose sigma_a is nearest to `sigma_a` in least squares: what the
// melanin control shows for a sigma_a set by other means.
Melanin melanin_from_sigma_a(const std::array<double, 3>& sigma_a);

} // namespace hairshade
