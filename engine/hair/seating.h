// Seating a hair file on the head: up axis, rotation, scale, automatic placement on the head, offset, thickness; unit checks.
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "hair/head.h"
#include "hair/strands.h"

namespace hairshade {

enum class UpAxis { Y, Z };
enum class Placement { Auto, None };

// How a file's strands are put into the scene (hair.up_axis, hair.rotation, hair.scale, hair.placement,
// hair.offset, hair.thickness). Applied in this order to every point p of the file:
//   1. up axis: z-up files are turned to y-up, (x, y, z) -> (x, z, -y) (a -90 degree turn about x);
//   2. rotation: XYZ Euler angles in degrees about the origin, x first, then y, then z (R = Rz Ry Rx);
//   3. placement auto: the turned roots' ellipsoid (fit_roots_ellipsoid, no clearance) is moved onto the
//      target head's: p -> head.centre + scale * fit * (p - roots.centre), with fit the geometric mean of
//      head.radii / roots.radii (one uniform factor, so the hair keeps its shape), and hair.scale a factor
//      on top of the fit about the head's centre (1: the roots on the head). When the roots determine no
//      ellipsoid (fewer than 9, or not ellipsoidal) the placement is none's, with a warning;
//      placement none: p -> scale * p (a change of units about the origin);
//   4. offset: added last, world units.
// Radii scale with the points; thickness > 0 then gives every point the diameter `thickness` (world units).
struct HairSeating {
    UpAxis up_axis = UpAxis::Y;
    glm::vec3 rotation_deg{0.0f};
    float scale = 1.0f;
    Placement placement = Placement::Auto;
    glm::vec3 offset{0.0f};
    float thickness = 0.0f; // > 0: every point's diameter, world units (0: the file's, scaled)
};

// What seat_hair did.
struct SeatingResult {
    bool auto_placed = false; // the roots' ellipsoid was moved onto the head
    float factor = 1.0f;      // the uniform factor applied to the turned points (scale, times the fit when placed)
    glm::vec3 roots_centre{0.0f}, head_centre{0.0f};
};

// InputError naming the key for a value out of range: scale not finite or <= 0, a rotation or offset not
// finite, thickness not finite, < 0 or > 2 world units.
void check_seating(const HairSeating& seating);

// Seats `hair` (a file's strands, as read) by `seating` onto `head` (the ellipsoid a file's roots are fitted
// to: the default head's scalp, or one inside head.file's mesh); appends notes (an automatic placement
// that could not be made) to `warnings`. Major axes turn with the strands.
SeatingResult seat_hair(StrandSet& hair, const HairSeating& seating, const Ellipsoid& head,
                        std::vector<std::string>& warnings);

// Warnings for a seated file whose numbers look wrong for the scene's units, each naming the key that fixes
// it: a fibre radius far from the usual fraction of the hair's size (hair.thickness); with placement none
// (or an automatic one that could not be made), a hair far larger or smaller than the head (hair.scale, or
// hair.placement auto); strands that fall along -z while the up axis is y (hair.up_axis z).
// `file_growth` is the mean root-to-tip vector of the file's strands as read (before seating).
std::vector<std::string> seating_warnings(const StrandSet& seated, const HairSeating& seating,
                                          const SeatingResult& result, const Ellipsoid& head,
                                          const glm::vec3& file_growth);

// The mean of the strands' root-to-tip vectors (zero for no strands).
glm::vec3 mean_growth(const StrandSet& hair);

// The fibre radius a seated hair usually has: this fraction of its bounding radius (the bundled hair's).
inline constexpr float kTypicalRadiusPerBoundingRadius = 1e-3f;

} // namespace hairshade
