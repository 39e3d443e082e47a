// HeadBuffers: the head's interleaved vertices and index buffer in one vertex array.
#include "render/head_buffers.h"

#include <vector>

#include "gpu/gl_buffers.h"
#include "hair/head.h"

namespace hairshade {

void HeadBuffers::upload(const HeadMesh& head) {
    check_head(head, "head");
    triangles_ = head.triangle_count();
    albedo_ = head.albedo;
    if (empty()) return;
    std::vector<glm::vec3> interleaved;
    interleaved.reserve(2 * head.positions.size());
    for (size_t i = 0; i < head.positions.size(); ++i) {
        interleaved.push_back(head.positions[i]);
        interleaved.push_back(head.normals[i]);
    }
    if (!vao_) vao_ = GlVertexArray(gl_create_vertex_array());
    GLint before = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &before);
    glBindVertexArray(vao_.get());
    upload_buffer(vertices_, GL_ARRAY_BUFFER, interleaved.data(), interleaved.size() * sizeof(glm::vec3));
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, GLsizei(2 * sizeof(glm::vec3)), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, GLsizei(2 * sizeof(glm::vec3)),
                          reinterpret_cast<const void*>(sizeof(glm::vec3)));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    if (!indices_) indices_ = GlBuffer(gl_create_buffer());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get()); // recorded in the vertex array
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(head.indices.size() * sizeof(uint32_t)), head.indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(GLuint(before));
}

void HeadBuffers::draw(bool first_only) const {
    if (empty()) return;
    GLint before = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &before);
    glBindVertexArray(vao_.get());
    glDrawElements(GL_TRIANGLES, GLsizei(3 * (first_only ? 1 : triangles_)), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(GLuint(before));
}

} // namespace hairshade
