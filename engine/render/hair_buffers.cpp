// HairBuffers: the upload in level-of-detail order, the modifiers in place, the strands a frame draws.
#include "render/hair_buffers.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "gpu/gl_buffers.h"
#include "render/gpu_layout.h"

namespace hairshade {

HairBuffers::HairBuffers() {
    upload_ssbo(points_, std::vector<gpu::Point>{});
    upload_ssbo(strands_, std::vector<gpu::Strand>{});
    upload_ssbo(point_modifiers_, std::vector<glm::vec4>{glm::vec4(1.0f)});
}

namespace {

void range_of(const std::vector<glm::vec4>& m, glm::vec3& lo, glm::vec3& hi) {
    lo = hi = glm::vec3(1.0f);
    if (!m.empty()) lo = hi = glm::vec3(m[0]);
    for (const glm::vec4& v : m) lo = glm::min(lo, glm::vec3(v)), hi = glm::max(hi, glm::vec3(v));
}

bool any_not_one(const std::vector<glm::vec4>& m) {
    for (const glm::vec4& v : m)
        if (v != glm::vec4(1.0f)) return true;
    return false;
}

} // namespace

void HairBuffers::sigma_scale_range(glm::vec3& lo, glm::vec3& hi) const {
    // every product of a strand's scale and a point's lies between the products of the bounds (all positive)
    lo = strand_lo_ * point_lo_;
    hi = strand_hi_ * point_hi_;
}

void HairBuffers::set_point_modifiers(const std::vector<glm::vec4>& modifiers) {
    if (!modifiers.empty() && modifiers.size() != point_count_)
        throw std::invalid_argument("set_point_modifiers: " + std::to_string(modifiers.size()) + " modifiers for " +
                                    std::to_string(point_count_) + " points");
    if (modifiers.empty()) {
        upload_ssbo(point_modifiers_, std::vector<glm::vec4>(std::max<size_t>(point_count_, 1), glm::vec4(1.0f)));
    } else { // one buffer update in place (a stroke), the buffer made at the hair's upload
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, point_modifiers_.get());
        glBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(modifiers.size() * sizeof(glm::vec4)),
                        modifiers.data());
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    }
    points_painted_ = any_not_one(modifiers);
    range_of(modifiers, point_lo_, point_hi_);
}

void HairBuffers::upload(const StrandSet& hair, RibbonTopology topology) {
    std::vector<glm::vec3> tangents = strand_tangents(hair);
    std::vector<gpu::Point> points(hair.points.size());
    for (size_t k = 0; k < hair.strand_count(); ++k)
        for (uint32_t i = hair.strand_start[k]; i < hair.strand_start[k + 1]; ++i) {
            points[i].position_radius = glm::vec4(hair.points[i], hair.radius[i]);
            points[i].tangent_strand = glm::vec4(tangents[i], float(k));
        }
    point_count_ = hair.points.size();
    // the strands in a fixed random order (Fisher-Yates over a seeded mt19937) for level of detail
    std::vector<uint32_t> order(hair.strand_count());
    for (size_t k = 0; k < order.size(); ++k) order[k] = uint32_t(k);
    std::mt19937 rng(0x1a2b3c4du);
    for (size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng() % k]);
    std::vector<uint32_t> indices;
    segments_before_.assign(1, 0);
    indices_before_.assign(1, 0);
    bool strip = topology == RibbonTopology::Strips;
    strip_ = strip;
    for (uint32_t k : order) {
        if (strip) { // one strip a strand, vertices 2p + 1, 2p: the same diagonals as the triangles
            for (uint32_t i = hair.strand_start[k]; i < hair.strand_start[k + 1]; ++i)
                for (uint32_t v : {2 * i + 1, 2 * i}) indices.push_back(v);
            indices.push_back(kRestartIndex);
        } else { // two triangles a segment over vertices 2p + side
            for (uint32_t i = hair.strand_start[k]; i + 1 < hair.strand_start[k + 1]; ++i)
                for (uint32_t v : {2 * i, 2 * i + 2, 2 * i + 3, 2 * i, 2 * i + 3, 2 * i + 1}) indices.push_back(v);
        }
        uint32_t points = hair.strand_start[k + 1] - hair.strand_start[k];
        segments_before_.push_back(segments_before_.back() + (points > 0 ? points - 1 : 0));
        indices_before_.push_back(indices.size());
    }
    std::vector<gpu::Strand> strands(hair.strand_count());
    painted_ = false;
    for (size_t k = 0; k < strands.size(); ++k) {
        strands[k].modifiers = hair.modifiers[k];
        painted_ = painted_ || hair.modifiers[k] != glm::vec4(1.0f);
        // w: the strand's first point (exact as float below 2^24), for the point modifiers along it
        strands[k].major_axis = glm::vec4(hair.major_axis[k], float(hair.strand_start[k]));
    }
    range_of(hair.modifiers, strand_lo_, strand_hi_);
    upload_ssbo(points_, points);
    glBindVertexArray(vao_.get());
    if (!segments_) segments_ = GlBuffer(gl_create_buffer());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, segments_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    upload_ssbo(strands_, strands);
    upload_ssbo(point_modifiers_, std::vector<glm::vec4>(std::max<size_t>(point_count_, 1), glm::vec4(1.0f)));
    if (!hair.point_modifiers.empty())
        set_point_modifiers(hair.point_modifiers);
    else
        points_painted_ = false, point_lo_ = point_hi_ = glm::vec3(1.0f);
    std::vector<float> radii = hair.radius;
    if (!radii.empty()) {
        std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
        median_radius_ = radii[radii.size() / 2];
    }
    bounds_ = bounds_of(hair);
}

void HairBuffers::set_modifiers(const std::vector<glm::vec4>& modifiers) {
    size_t strands = strand_count();
    if (modifiers.size() != strands)
        throw std::invalid_argument("set_strand_modifiers: " + std::to_string(modifiers.size()) + " modifiers for " +
                                    std::to_string(strands) + " strands");
    if (strands == 0) return;
    // read-modify-write of the modifiers in the strand records, so that the major axes stay as uploaded
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, strands_.get());
    void* mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(strands * sizeof(gpu::Strand)),
                                    GL_MAP_READ_BIT | GL_MAP_WRITE_BIT);
    if (!mapped) {
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
        throw std::runtime_error("set_strand_modifiers: the strand buffer cannot be mapped");
    }
    gpu::Strand* records = static_cast<gpu::Strand*>(mapped);
    painted_ = false;
    for (size_t k = 0; k < strands; ++k) {
        records[k].modifiers = modifiers[k];
        painted_ = painted_ || modifiers[k] != glm::vec4(1.0f);
    }
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    range_of(modifiers, strand_lo_, strand_hi_);
}

LevelOfDetail HairBuffers::level_of_detail(const Camera& cam, const RenderSettings& s, FrameStats& stats) const {
    size_t strands = strand_count();
    float view_height = view_height_at(cam, glm::length(bounds_.center() - cam.eye_position()));
    stats.fibre_width_px = 2.0f * median_radius_ * s.width_scale * float(s.height) / std::max(view_height, 1e-12f);
    float fraction = 1.0f;
    if (s.lod_min_width_px > 0.0f && strands > 0)
        fraction =
            std::clamp(stats.fibre_width_px / s.lod_min_width_px, std::clamp(s.lod_min_fraction, 1e-4f, 1.0f), 1.0f);
    size_t drawn = std::clamp<size_t>(size_t(std::lround(double(fraction) * double(strands))),
                                      std::min<size_t>(strands, 1), strands);
    stats.strands_drawn = drawn;
    stats.lod_fraction = strands ? float(double(drawn) / double(strands)) : 1.0f;
    LevelOfDetail lod;
    lod.segments = strands ? segments_before_[drawn] : 0;
    lod.indices = strands ? indices_before_[drawn] : 0;
    lod.strip = strip_;
    lod.width_scale = s.width_scale / stats.lod_fraction;
    return lod;
}

} // namespace hairshade
