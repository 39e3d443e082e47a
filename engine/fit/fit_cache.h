// A disk cache of SRBF fits keyed by the map's content, its rotation, N and the fit options, so that a
// scene refits only when one of them changes.
#pragma once
#include <string>

#include "fit/fit.h"

namespace hairshade {

// $HAIRSHADE_CACHE_DIR, else $XDG_CACHE_HOME/hairshade/fits, else $HOME/.cache/hairshade/fits.
std::string default_fit_cache_dir();

// The cache key: 16 hex digits of a 64-bit FNV-1a hash over the texels, size, rotation and options.
std::string fit_cache_key(const EnvironmentMap& map, const SrbfFitOptions& options);
// The same hash of a text (16 hex digits): a key for other caches in the same folder.
std::string text_cache_key(const std::string& text);

// The cached fit when there is a readable one, else a new fit written to the cache (atomically; a cache
// that cannot be written is not an error). `from_cache` says which.
SrbfFitResult fit_srbf_lights_cached(const EnvironmentMap& map, const SrbfFitOptions& options,
                                     const std::string& cache_dir, bool* from_cache = nullptr);

} // namespace hairshade
