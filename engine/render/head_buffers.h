// The head on the GPU: its vertex array (positions, normals, triangles) and albedo, drawn by the visibility pass.
#pragma once
#include <cstddef>

#include <glm/vec3.hpp>

#include "gpu/gl_objects.h"
#include "hair/head_mesh.h"

namespace hairshade {

class HeadBuffers {
public:
    // Replaces the mesh (an empty one: no head); InputError (check_head) for a malformed mesh.
    void upload(const HeadMesh& head);
    bool empty() const { return triangles_ == 0; }
    const glm::vec3& albedo() const { return albedo_; }
    // Draws the triangles (attribute 0 the position, 1 the normal) with whatever program is in use;
    // `first_only` (the warm-up frame) draws one. Leaves the vertex array that was bound before.
    void draw(bool first_only = false) const;

private:
    GlVertexArray vao_;
    GlBuffer vertices_, indices_;
    size_t triangles_ = 0;
    glm::vec3 albedo_{0.0f};
};

} // namespace hairshade
