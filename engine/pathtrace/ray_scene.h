// The path tracer's geometry in Embree 3: every strand segment a round linear curve with the file's
// per-point radius, and the head (when not empty) as triangles; closest hits and occlusion.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "hair/head_mesh.h"
#include "hair/strands.h"

namespace hairshade {

// What a ray hit: a fibre (its strand, segment, the interpolated tangent as the raster's ribbons have it)
// or the head (its shading normal, facing the ray).
struct RayHit {
    enum class Kind { None, Fibre, Head } kind = Kind::None;
    float t = 0.0f;
    glm::vec3 position{0.0f};
    uint32_t strand = 0;
    uint32_t segment = 0; // the Embree primitive: index into the scene's segments
    glm::vec3 tangent{1.0f, 0.0f, 0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f}; // head: unit, on the side the ray came from
};

// A ray leaving a fibre ignores the segments next to it on its strand (its own cylinder and the
// spheres where it meets its neighbours).
struct RayOrigin {
    glm::vec3 position{0.0f};
    int64_t ignore_segment = -1; // the fibre's segment, or -1 (camera, head)
};

class RayScene {
public:
    // `radius_scale` multiplies every point's radius (render.width_scale). The scene keeps copies of what
    // it needs; throws std::runtime_error when Embree fails.
    RayScene(const StrandSet& hair, const HeadMesh& head, float radius_scale = 1.0f);
    ~RayScene();
    RayScene(const RayScene&) = delete;
    RayScene& operator=(const RayScene&) = delete;

    RayHit intersect(const RayOrigin& from, const glm::vec3& dir, float t_far = 1e30f) const;
    bool occluded(const RayOrigin& from, const glm::vec3& dir, float t_far = 1e30f) const;

    // A distance a ray leaving the head starts past its surface (scaled to the scene's size).
    float surface_offset() const { return offset_; }
    size_t segment_count() const { return segment_strand_.size(); }
    uint32_t segment_first_point(uint32_t segment) const { return segment_point_[segment]; }

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
    std::vector<uint32_t> segment_strand_; // per segment
    std::vector<uint32_t> segment_point_;  // per segment: its first point
    std::vector<glm::vec3> tangents_;      // per point
    std::vector<uint32_t> strand_first_segment_;
    HeadMesh head_;
    float offset_ = 1e-4f;
    unsigned hair_geometry_ = ~0u, head_geometry_ = ~0u;
};

} // namespace hairshade
