// The hair on the GPU: the point and strand storage buffers, the ribbon index buffer in level-of-detail
// order, and the choice of how many strands a frame draws.
#pragma once
#include <cstddef>
#include <vector>

#include <glm/vec4.hpp>

#include "gpu/gl_objects.h"
#include "hair/strands.h"
#include "render/camera.h"
#include "render/hair_renderer.h"
#include "render/render_settings.h"

namespace hairshade {

// What a frame draws: the first `segments` segments of the index buffer, ribbons widened by `width_scale`.
struct LevelOfDetail {
    size_t segments = 0;
    size_t indices = 0; // of the index buffer
    bool strip = false; // RibbonTopology::Strips (primitive restart between strands)
    float width_scale = 1.0f;
};

// ends a strand's strip (GL_PRIMITIVE_RESTART_FIXED_INDEX)
inline constexpr uint32_t kRestartIndex = 0xFFFFFFFFu;

class HairBuffers {
public:
    HairBuffers(); // empty buffers, every binding valid before the first upload

    void upload(const StrandSet& hair, RibbonTopology topology = RibbonTopology::Triangles);
    // The per-strand modifiers in place (HairRenderer::set_strand_modifiers).
    void set_modifiers(const std::vector<glm::vec4>& modifiers);
    // The per-point modifiers in place (HairRenderer::set_point_modifiers): one a point, or empty for all 1.
    void set_point_modifiers(const std::vector<glm::vec4>& modifiers);
    size_t strand_count() const { return segments_before_.empty() ? 0 : segments_before_.size() - 1; }
    // Whether some strand's or point's modifiers differ from 1 (painted, varied, a gradient), which the
    // convolution table does not hold.
    bool painted() const { return painted_ || points_painted_; }
    // The range of the sigma_a scales a shade can see (strand's times points'), for the fit tables.
    void sigma_scale_range(glm::vec3& lo, glm::vec3& hi) const;

    // All strands, or with settings.lod_min_width_px a subset widened by its inverse fraction when the
    // median fibre is thinner than that on screen (at the hair's centre); fills the stats' LOD fields.
    LevelOfDetail level_of_detail(const Camera& cam, const RenderSettings& s, FrameStats& stats) const;

    GLuint vertex_array() const { return vao_.get(); } // holds the index buffer
    GLuint points() const { return points_.get(); }
    GLuint strands() const { return strands_.get(); }
    GLuint point_modifiers() const { return point_modifiers_.get(); }

private:
    bool painted_ = false, points_painted_ = false;
    glm::vec3 strand_lo_{1.0f}, strand_hi_{1.0f}, point_lo_{1.0f}, point_hi_{1.0f};
    size_t point_count_ = 0;
    GlBuffer point_modifiers_; // one vec4 a point (glsl/hair_buffers.glsl's hs_point_modifiers)
    GlVertexArray vao_{gl_create_vertex_array()};
    GlBuffer points_, segments_, strands_; // segments: the index buffer
    // the index buffer holds the strands in a fixed random order, so that its first segments_before_[k]
    // segments are k strands spread over the whole hair
    std::vector<size_t> segments_before_, indices_before_;
    bool strip_ = false;
    float median_radius_ = 0.0f;
    Bounds bounds_;
};

} // namespace hairshade
