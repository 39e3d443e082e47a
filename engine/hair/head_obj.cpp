// Reading a head from a Wavefront OBJ file with tinyobjloader: triangles, per-vertex normals, checks.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "hair/head.h"
#include "input_error.h"

namespace hairshade {

namespace {

// Six times the signed volume enclosed by the triangles (positive: counter-clockwise seen from outside).
double signed_volume6(const HeadMesh& m) {
    double v = 0.0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
        v += glm::dot(a, glm::cross(b, c));
    }
    return v;
}

// Area-weighted vertex normals; a vertex of no (non-degenerate) triangle gets +y.
std::vector<glm::vec3> vertex_normals(const HeadMesh& m) {
    std::vector<glm::dvec3> sum(m.positions.size(), glm::dvec3(0.0));
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
        glm::dvec3 n = glm::cross(b - a, c - a); // twice the area along the normal
        for (int k = 0; k < 3; ++k) sum[m.indices[t + size_t(k)]] += n;
    }
    std::vector<glm::vec3> out(sum.size());
    for (size_t i = 0; i < sum.size(); ++i) {
        double len = glm::length(sum[i]);
        out[i] = len > 0.0 ? glm::vec3(sum[i] / len) : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    return out;
}

// tinyobjloader reads "nan" as 0 and a missing coordinate as 0: every vertex line is checked first (three
// finite numbers, an optional fourth, the weight).
void check_vertex_lines(const std::string& path, const std::string& what) {
    std::ifstream in(path);
    std::string line;
    for (size_t number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string tag;
        if (!(words >> tag) || tag != "v") continue;
        int coordinates = 0;
        for (std::string word; words >> word; ++coordinates) {
            char* end = nullptr;
            double value = std::strtod(word.c_str(), &end);
            if (end != word.c_str() + word.size())
                throw InputError(what + ", line " + std::to_string(number) + ": '" + word + "' is not a number");
            if (!std::isfinite(value))
                throw InputError(what + ", line " + std::to_string(number) + ": a vertex coordinate is not finite ('" +
                                 word + "')");
        }
        if (coordinates < 3)
            throw InputError(what + ", line " + std::to_string(number) + ": a vertex needs three coordinates (got " +
                             std::to_string(coordinates) + ")");
    }
}

} // namespace

HeadMesh read_head_obj(const std::string& path, std::vector<std::string>* warnings) {
    const std::string what = "head file " + path;
    {
        std::ifstream probe(path);
        if (!probe) throw InputError("cannot open " + what);
    }
    check_vertex_lines(path, what);
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromFile(path, config))
        throw InputError(what + " is not a readable OBJ file: " +
                         (reader.Error().empty() ? std::string("no detail") : reader.Error()));
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    HeadMesh m;
    if (attrib.vertices.size() % 3 != 0) throw InputError(what + ": a vertex has fewer than three coordinates");
    size_t vertices = attrib.vertices.size() / 3;
    m.positions.reserve(vertices);
    for (size_t i = 0; i < vertices; ++i) {
        glm::vec3 p(attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]);
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw InputError(what + ": vertex " + std::to_string(i + 1) + " has a coordinate that is not finite");
        m.positions.push_back(p);
    }
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
            size_t corners = shape.mesh.num_face_vertices[f];
            if (corners != 3)
                throw InputError(what + ": face " + std::to_string(f + 1) + " of '" + shape.name + "' has " +
                                 std::to_string(corners) + " corners after triangulation");
            for (size_t k = 0; k < 3; ++k) {
                int v = shape.mesh.indices[offset + k].vertex_index;
                if (v < 0 || size_t(v) >= vertices)
                    throw InputError(what + ": face " + std::to_string(f + 1) + " refers to vertex " +
                                     std::to_string(v + 1) + ", and the file has " + std::to_string(vertices));
                m.indices.push_back(uint32_t(v));
            }
            offset += corners;
        }
    }
    if (m.indices.empty()) throw InputError(what + " has no triangles (no 'f' lines that make one)");
    if (signed_volume6(m) < 0.0)
        for (size_t t = 0; t + 2 < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    m.normals = vertex_normals(m);
    check_head(m, what);
    size_t open = open_edges(m);
    if (open > 0 && warnings)
        warnings->push_back(what + " is not closed (" + std::to_string(open) +
                            " edges not shared by two triangles): its inside, which shadows the hair, is approximate");
    for (const std::string& w : {reader.Warning()})
        if (!w.empty() && warnings) warnings->push_back(what + ": " + w);
    return m;
}

} // namespace hairshade
