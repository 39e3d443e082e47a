// The head: an opaque triangle mesh that hides and shadows the hair (issue 13), shared by the rasteriser, the density volume and the path tracer.
#pragma once
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace hairshade {

// A closed triangle mesh in the hair's world frame. Empty = no head. The surface is Lambertian with a
// linear RGB albedo; normals are per vertex (outward, unit), one per position.
struct HeadMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<uint32_t> indices; // three per triangle, counter-clockwise seen from outside
    glm::vec3 albedo{0.45f, 0.32f, 0.26f};

    bool empty() const { return indices.empty(); }
    size_t triangle_count() const { return indices.size() / 3; }
};

} // namespace hairshade
