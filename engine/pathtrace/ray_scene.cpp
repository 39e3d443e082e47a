// Embree 3 scene of round linear curves (the strands) and triangles (the head).
#include "pathtrace/ray_scene.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

namespace hairshade {

struct RayScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
};

namespace {

// The intersect context with the segments a ray ignores, [lo, hi] (none when lo > hi).
struct IgnoringContext {
    RTCIntersectContext context;
    int64_t lo = 1, hi = 0;
};

void skip_own_segments(const RTCFilterFunctionNArguments* args) {
    const IgnoringContext* c = reinterpret_cast<const IgnoringContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] == 0) continue;
        const int64_t prim = RTCHitN_primID(args->hit, args->N, i);
        if (prim >= c->lo && prim <= c->hi) args->valid[i] = 0;
    }
}

void check(RTCDevice device, const char* what) {
    RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE)
        throw std::runtime_error(std::string("Embree: ") + what + " failed (error " + std::to_string(int(e)) + ")");
}

} // namespace

RayScene::RayScene(const StrandSet& hair, const HeadMesh& head, float radius_scale) : impl_(new Impl), head_(head) {
    impl_->device = rtcNewDevice(nullptr);
    if (!impl_->device) throw std::runtime_error("Embree: rtcNewDevice failed");
    impl_->scene = rtcNewScene(impl_->device);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_HIGH);
    tangents_ = hair.points.empty() ? std::vector<glm::vec3>() : strand_tangents(hair);

    glm::vec3 lo(1e30f), hi(-1e30f);
    const size_t strands = hair.strand_count();
    strand_first_segment_.assign(strands + 1, 0);
    for (size_t s = 0; s < strands; ++s) {
        const uint32_t a = hair.strand_start[s], b = hair.strand_start[s + 1];
        strand_first_segment_[s] = uint32_t(segment_strand_.size());
        for (uint32_t i = a; i + 1 < b; ++i) {
            segment_strand_.push_back(uint32_t(s));
            segment_point_.push_back(i);
        }
    }
    strand_first_segment_[strands] = uint32_t(segment_strand_.size());

    if (!segment_point_.empty()) {
        RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
        float* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                               4 * sizeof(float), hair.points.size()));
        for (size_t i = 0; i < hair.points.size(); ++i) {
            const glm::vec3& p = hair.points[i];
            v[4 * i + 0] = p.x, v[4 * i + 1] = p.y, v[4 * i + 2] = p.z;
            v[4 * i + 3] = hair.radius[i] * radius_scale;
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
        unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT,
                                                                       sizeof(unsigned), segment_point_.size()));
        unsigned char* flags = static_cast<unsigned char*>(rtcSetNewGeometryBuffer(
            g, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, sizeof(unsigned char), segment_point_.size()));
        for (size_t k = 0; k < segment_point_.size(); ++k) {
            idx[k] = segment_point_[k];
            const uint32_t s = segment_strand_[k];
            unsigned char f = 0;
            if (segment_point_[k] > hair.strand_start[s]) f |= RTC_CURVE_FLAG_NEIGHBOR_LEFT;
            if (segment_point_[k] + 2 < hair.strand_start[s + 1]) f |= RTC_CURVE_FLAG_NEIGHBOR_RIGHT;
            flags[k] = f;
        }
        rtcSetGeometryIntersectFilterFunction(g, skip_own_segments);
        rtcSetGeometryOccludedFilterFunction(g, skip_own_segments);
        rtcCommitGeometry(g);
        hair_geometry_ = rtcAttachGeometry(impl_->scene, g);
        rtcReleaseGeometry(g);
        check(impl_->device, "the hair's curves");
    }
    if (!head_.empty()) {
        RTCGeometry g = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        float* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                               3 * sizeof(float), head_.positions.size()));
        for (size_t i = 0; i < head_.positions.size(); ++i) {
            const glm::vec3& p = head_.positions[i];
            v[3 * i + 0] = p.x, v[3 * i + 1] = p.y, v[3 * i + 2] = p.z;
            lo = glm::min(lo, p), hi = glm::max(hi, p);
        }
        unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                       3 * sizeof(unsigned), head_.triangle_count()));
        std::copy(head_.indices.begin(), head_.indices.end(), idx);
        rtcCommitGeometry(g);
        head_geometry_ = rtcAttachGeometry(impl_->scene, g);
        rtcReleaseGeometry(g);
        check(impl_->device, "the head's triangles");
    }
    rtcCommitScene(impl_->scene);
    check(impl_->device, "building the scene");
    if (hi.x >= lo.x) offset_ = std::max(1e-6f, 1e-5f * glm::length(hi - lo));
}

RayScene::~RayScene() {
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

namespace {

void init_context(IgnoringContext& c, int64_t seg, const std::vector<uint32_t>& seg_strand,
                  const std::vector<uint32_t>& first_segment) {
    rtcInitIntersectContext(&c.context);
    if (seg < 0) return;
    const uint32_t s = seg_strand[size_t(seg)];
    c.lo = std::max<int64_t>(seg - 1, first_segment[s]);
    c.hi = std::min<int64_t>(seg + 1, int64_t(first_segment[s + 1]) - 1);
}

void fill_ray(RTCRay& r, const glm::vec3& o, const glm::vec3& d, float t_near, float t_far) {
    r.org_x = o.x, r.org_y = o.y, r.org_z = o.z;
    r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
    r.tnear = t_near, r.tfar = t_far;
    r.time = 0.0f, r.mask = ~0u, r.id = 0, r.flags = 0;
}

} // namespace

RayHit RayScene::intersect(const RayOrigin& from, const glm::vec3& dir, float t_far) const {
    IgnoringContext c;
    init_context(c, from.ignore_segment, segment_strand_, strand_first_segment_);
    RTCRayHit rh;
    fill_ray(rh.ray, from.position, dir, 0.0f, t_far);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &c.context, &rh);
    RayHit h;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return h;
    h.t = rh.ray.tfar;
    h.position = from.position + h.t * dir;
    if (rh.hit.geomID == hair_geometry_) {
        h.kind = RayHit::Kind::Fibre;
        h.segment = rh.hit.primID;
        h.strand = segment_strand_[h.segment];
        const uint32_t i = segment_point_[h.segment];
        const float u = std::clamp(rh.hit.u, 0.0f, 1.0f);
        glm::vec3 t = (1.0f - u) * tangents_[i] + u * tangents_[i + 1];
        h.tangent = glm::dot(t, t) > 1e-12f ? glm::normalize(t) : tangents_[i];
        return h;
    }
    h.kind = RayHit::Kind::Head;
    const uint32_t* tri = &head_.indices[size_t(rh.hit.primID) * 3];
    glm::vec3 ng = glm::normalize(glm::vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
    if (glm::dot(ng, dir) > 0.0f) ng = -ng;
    glm::vec3 n = ng;
    if (head_.normals.size() == head_.positions.size()) {
        const float u = rh.hit.u, v = rh.hit.v;
        glm::vec3 ns = (1.0f - u - v) * head_.normals[tri[0]] + u * head_.normals[tri[1]] + v * head_.normals[tri[2]];
        if (glm::dot(ns, ns) > 1e-12f) {
            ns = glm::normalize(ns);
            if (glm::dot(ns, ng) < 0.0f) ns = -ns;
            n = ns;
        }
    }
    h.normal = n;
    h.position += ng * offset_; // off the surface, on the ray's side
    return h;
}

bool RayScene::occluded(const RayOrigin& from, const glm::vec3& dir, float t_far) const {
    IgnoringContext c;
    init_context(c, from.ignore_segment, segment_strand_, strand_first_segment_);
    RTCRay r;
    fill_ray(r, from.position, dir, 0.0f, t_far);
    rtcOccluded1(impl_->scene, &c.context, &r);
    return r.tfar < 0.0f; // Embree sets tfar to -inf on a hit
}

} // namespace hairshade
