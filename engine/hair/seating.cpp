// Seating a hair file: the up-axis turn, the Euler rotation, the fit of its roots onto the head, offset, thickness; unit warnings.
#include "hair/seating.h"

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "input_error.h"

namespace hairshade {

namespace {

constexpr float kDegrees = 3.14159265f / 180.0f;

bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// z-up to y-up, then R = Rz Ry Rx (glm matrices are column-major: m[column][row]).
glm::mat3 turn_of(const HairSeating& s) {
    glm::mat3 up(1.0f);
    if (s.up_axis == UpAxis::Z) up = glm::mat3(glm::vec3(1, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
    glm::vec3 a = s.rotation_deg * kDegrees;
    float cx = std::cos(a.x), sx = std::sin(a.x), cy = std::cos(a.y), sy = std::sin(a.y), cz = std::cos(a.z),
          sz = std::sin(a.z);
    glm::mat3 rx(glm::vec3(1, 0, 0), glm::vec3(0, cx, sx), glm::vec3(0, -sx, cx));
    glm::mat3 ry(glm::vec3(cy, 0, -sy), glm::vec3(0, 1, 0), glm::vec3(sy, 0, cy));
    glm::mat3 rz(glm::vec3(cz, sz, 0), glm::vec3(-sz, cz, 0), glm::vec3(0, 0, 1));
    return rz * ry * rx * up;
}

std::string number(float v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", double(v));
    return b;
}

float mean_radius(const StrandSet& hair) {
    double sum = 0.0;
    for (float r : hair.radius) sum += double(r);
    return hair.radius.empty() ? 0.0f : float(sum / double(hair.radius.size()));
}

} // namespace

void check_seating(const HairSeating& s) {
    if (!(std::isfinite(s.scale) && s.scale > 0.0f))
        throw InputError("hair.scale must be a positive number (got " + number(s.scale) + ")");
    if (!finite3(s.rotation_deg)) throw InputError("hair.rotation must be three finite angles in degrees");
    if (!finite3(s.offset)) throw InputError("hair.offset must be three finite numbers (world units)");
    if (!(std::isfinite(s.thickness) && s.thickness >= 0.0f && s.thickness <= 2.0f))
        throw InputError("hair.thickness must be a fibre diameter in (0, 2] world units (got " + number(s.thickness) +
                         ")");
}

glm::vec3 mean_growth(const StrandSet& hair) {
    glm::dvec3 sum(0.0);
    size_t n = hair.strand_count();
    for (size_t k = 0; k < n; ++k)
        sum += glm::dvec3(hair.points[hair.strand_start[k + 1] - 1]) - glm::dvec3(hair.points[hair.strand_start[k]]);
    return n ? glm::vec3(sum / double(n)) : glm::vec3(0.0f);
}

SeatingResult seat_hair(StrandSet& hair, const HairSeating& s, const Ellipsoid& head,
                        std::vector<std::string>& warnings) {
    check_seating(s);
    SeatingResult r;
    glm::mat3 turn = turn_of(s);
    for (glm::vec3& p : hair.points) p = turn * p;
    for (glm::vec3& a : hair.major_axis) a = glm::normalize(turn * a);
    r.factor = s.scale;
    if (s.placement == Placement::Auto) {
        std::optional<Ellipsoid> roots = fit_roots_ellipsoid(hair, 0.0f);
        if (roots) {
            glm::vec3 ratio = head.radii / roots->radii;
            r.auto_placed = true;
            r.factor = s.scale * std::cbrt(ratio.x * ratio.y * ratio.z);
            r.roots_centre = roots->centre;
            r.head_centre = head.centre;
        } else {
            warnings.push_back("hair.placement auto: the roots (" + std::to_string(hair.strand_count()) +
                               " strands) determine no head-shaped ellipsoid, so the hair is placed as the file "
                               "gives it (hair.placement none says so; hair.scale and hair.offset place it)");
        }
    }
    for (glm::vec3& p : hair.points) p = r.head_centre + r.factor * (p - r.roots_centre) + s.offset;
    if (s.thickness > 0.0f) {
        for (float& radius : hair.radius) radius = 0.5f * s.thickness;
    } else {
        for (float& radius : hair.radius) radius *= r.factor;
    }
    return r;
}

std::vector<std::string> seating_warnings(const StrandSet& seated, const HairSeating& s, const SeatingResult& result,
                                          const Ellipsoid& head, const glm::vec3& file_growth) {
    std::vector<std::string> w;
    float bound = bounds_of(seated).radius();
    float radius = mean_radius(seated);
    if (bound > 0.0f && s.thickness == 0.0f) {
        float typical = kTypicalRadiusPerBoundingRadius * bound;
        if (radius > 10.0f * typical || radius < 0.02f * typical)
            w.push_back("hair: the fibres' mean radius " + number(radius) + " is " + number(100.0f * radius / bound) +
                        "% of the hair's bounding radius " + number(bound) + " (a head of hair is about " +
                        number(100.0f * kTypicalRadiusPerBoundingRadius) + "%): the file's thickness looks " +
                        (radius > typical ? "too thick" : "too thin") +
                        " for these units; set hair.thickness (a fibre diameter in world units, e.g. " +
                        number(2.0f * typical) + ")");
    }
    float head_size = std::cbrt(head.radii.x * head.radii.y * head.radii.z);
    if (!result.auto_placed && bound > 0.0f && head_size > 0.0f) {
        float ratio = bound / head_size;
        if (ratio > 10.0f || ratio < 0.2f)
            w.push_back("hair: the hair's bounding radius " + number(bound) + " is " + number(ratio) +
                        " times the head's radius " + number(head_size) +
                        ": its extent looks wrong for the scene's units; set hair.scale (e.g. " +
                        number(2.0f * head_size / bound * s.scale) + ") or hair.placement auto");
    }
    float g = glm::length(file_growth);
    if (s.up_axis == UpAxis::Y && g > 0.0f && file_growth.z < -0.6f * g && std::abs(file_growth.y) < 0.5f * g)
        w.push_back("hair: the strands fall along -z, as a z-up file's do; set hair.up_axis z");
    return w;
}

} // namespace hairshade
