// Hair files to strand sets: Cem Yuksel's .hair (read and written) and USC-HairSalon's .data (read).
#pragma once
#include <string>
#include <vector>

#include "hair/strands.h"

namespace hairshade {

struct HairFileOptions {
    float scale = 1.0f;  // multiplies the file's coordinates and thicknesses (a change of units); > 0
    float radius = 0.0f; // > 0: the radius of every point, world units, instead of what the file gives
    // Where notes on what was skipped go (a .data file's one-point strands); null: stderr, one line each.
    std::vector<std::string>* warnings = nullptr;
};

// The radius of every point when a file gives no thickness (a .data file, or a .hair file without a
// thickness array whose d_thickness is <= 0): this fraction of the hair's bounding radius (half the
// diagonal of its points' box), so 0.02 for a head of hair 40 units across, the bundled scene's radius.
inline constexpr float kDefaultRadiusPerBoundingRadius = 1e-3f;

// Reads a hair file by its extension (case-insensitive):
// - .hair (Cem Yuksel; DESIGN §5): thickness is a diameter, so radius = thickness / 2; without a thickness
//   array d_thickness / 2, and when that is <= 0 the default radius above. Transparency and colour arrays
//   fill StrandSet::transparency / color; without them those stay empty (d_transparency and d_color are
//   not used). Array bits of 32 and above are ignored; a hair of 0 segments (one point) is an error.
// - .data (USC-HairSalon: int32 strands, then per strand int32 n and float xyz[n], little-endian): no
//   thickness, so the default radius; strands of one point (on the bald parts of USC's scalps) are
//   skipped and counted in a warning; n <= 0 is an error.
// The result has passed finalize_strands (per-strand major axes and modifiers at their defaults).
// Throws InputError naming the file and the problem for anything malformed; counts are checked against
// the file's size before anything is allocated for them.
StrandSet read_hair_file(const std::string& path, const HairFileOptions& options = {});

// Writes `hair` as a Cem Yuksel .hair file: points, thickness = 2 * radius (the header's d_thickness when
// every radius is the same, else the array), segments (d_segments when every strand has the same count,
// else the array), and transparency and colour when the set has them. Written under a temporary name in
// the same folder and renamed when complete; on failure no file is left and InputError names the path.
void write_hair_file(const std::string& path, const StrandSet& hair);

} // namespace hairshade
