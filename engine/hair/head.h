// Making heads: an ellipsoid mesh, the default head under a procedural scalp or fitted to a hair file's roots, OBJ files, checks.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "hair/head_mesh.h"
#include "hair/strands.h"

namespace hairshade {

// An axis-aligned ellipsoid: the points p with sum(((p - centre) / radii)^2) = 1.
struct Ellipsoid {
    glm::vec3 centre{0.0f};
    glm::vec3 radii{1.0f};
};

// The ellipsoid as a closed UV-sphere mesh: `slices` around y, `stacks` from pole to pole; vertices on the
// surface, normals the surface's (normalised gradient), triangles counter-clockwise seen from outside.
HeadMesh ellipsoid_mesh(const Ellipsoid& e, int slices = 64, int stacks = 32);

// A hair file's head: an axis-aligned ellipsoid fitted to the strands' roots by algebraic least squares
// (a x^2 + b y^2 + c z^2 + d x + e y + f z = 1), then scaled about its centre until no root lies inside
// it (the root nearest the centre, in the ellipsoid's own metric, on the surface), then shrunk by
// `clearance` world units. Nothing when the roots do not determine one: fewer than 9 roots, a fit that is
// no ellipsoid, or radii outside 0.05 .. 2 times the hair's bounding radius.
std::optional<Ellipsoid> fit_roots_ellipsoid(const StrandSet& hair, float clearance);

// Reads a Wavefront OBJ file (tinyobjloader; polygons triangulated, every object and group of the file
// one mesh). Positions as they are (the hair's frame and units); normals are recomputed per vertex from the
// triangles (area-weighted), the file's normals and texture coordinates are ignored; a mesh whose signed
// volume is negative (clockwise faces) has its triangles turned round. InputError naming the file: it cannot
// be read, is not an OBJ, has no triangles, a face refers to a vertex it does not have, or a coordinate is
// not finite. A mesh that is not closed (an edge not shared by exactly two triangles) is read with a
// warning: its inside (for the shadows) is then approximate.
HeadMesh read_head_obj(const std::string& path, std::vector<std::string>* warnings = nullptr);

// Checks a mesh's structure: a normal a position, indices in range and three a triangle, finite
// positions and normals; InputError "<what>: ..." naming the first problem.
void check_head(const HeadMesh& head, const std::string& what);

// The mesh's bounds (of its positions; zero for an empty mesh).
Bounds bounds_of(const HeadMesh& head);

// Edges not shared by exactly two triangles (0 for a closed mesh).
size_t open_edges(const HeadMesh& head);

} // namespace hairshade
