// The head (issue 13): the SRBF clamped-cosine integral against quadrature, the ellipsoid mesh, the default
// head under the procedural roots, the roots' fit, OBJ files good and bad, the head.* scene keys, and the
// head in the density volume (opaque, its mass apart from the hair's).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/glm.hpp>

#include "glsl_mirror.h"
#include "hair/density_volume.h"
#include "hair/head.h"
#include "hair/procedural.h"
#include "hair/shadow_mirror.h"
#include "input_error_of.h"
#include "scene/scene.h"

namespace hairshade {
namespace {

namespace fs = std::filesystem;
using test::input_error_of;

// Integral over the sphere of exp(k (w.xi - 1)) max(0, n.w), by brute force in the light's frame:
// rings of directions at t = w.xi (the midpoint rule in u = e^{k (t - 1)}), each ring's mean of the clamped
// cosine by the midpoint rule over phi; nothing of the shader's split or closed forms.
double brute_srbf_cosine(double mu, double lambda) {
    const double pi = 3.14159265358979323846, k = 2.0 / (lambda * lambda);
    glm::dvec3 n(0.0, 0.0, 1.0), xi(std::sqrt(std::max(0.0, 1.0 - mu * mu)), 0.0, mu);
    glm::dvec3 e1 = glm::normalize(glm::cross(xi, std::abs(xi.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    glm::dvec3 e2 = glm::cross(xi, e1);
    const int rings = 1500, around = 600;
    double u0 = std::exp(-2.0 * k), sum = 0.0;
    for (int i = 0; i < rings; ++i) {
        double u = u0 + (1.0 - u0) * (i + 0.5) / rings;
        double t = std::max(-1.0, 1.0 + std::log(u) / k), st = std::sqrt(std::max(0.0, 1.0 - t * t));
        double ring = 0.0;
        for (int j = 0; j < around; ++j) {
            double p = 2.0 * pi * (j + 0.5) / around;
            ring += std::max(0.0, glm::dot(n, t * xi + st * (std::cos(p) * e1 + std::sin(p) * e2)));
        }
        sum += ring / around * (1.0 - u0) / rings / k;
    }
    return 2.0 * pi * sum;
}

TEST(SrbfCosine, MatchesQuadratureOverTheSphere) {
    for (double lambda : {8.0, 2.0, 0.7, 0.2, 0.03}) {
        double integral = double(sl::hs_srbf_integral(float(lambda)));
        for (double mu : {-1.0, -0.5, -0.1, 0.0, 0.1, 0.4, 0.8, 1.0}) {
            double exact = brute_srbf_cosine(mu, lambda), fast = double(sl::hs_srbf_cosine(float(mu), float(lambda)));
            // relative to the light's integral: the irradiance it gives a surface facing it is about that
            EXPECT_NEAR(fast / integral, exact / integral, 1e-3) << "lambda " << lambda << " mu " << mu;
        }
    }
}

TEST(SrbfCosine, HasTheLimitsOfNarrowAndWideLights) {
    // a narrow light: its integral times the clamped cosine of its direction
    double integral = double(sl::hs_srbf_integral(0.03f));
    for (float mu : {-0.5f, 0.2f, 0.9f})
        EXPECT_NEAR(double(sl::hs_srbf_cosine(mu, 0.03f)) / integral, std::max(0.0, double(mu)), 2e-3) << mu;
    // the widest light (lambda 8, G between e^{-1/16} and 1): between those times pi, the clamped cosine's
    // integral, facing it or not
    for (float mu : {-1.0f, 0.0f, 1.0f}) {
        double e = double(sl::hs_srbf_cosine(mu, 8.0f));
        EXPECT_GT(e, std::exp(-1.0 / 16.0) * 3.14159265) << mu;
        EXPECT_LT(e, 3.14159265) << mu;
    }
}

double signed_volume(const HeadMesh& m) {
    double v = 0.0;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        v += glm::dot(glm::dvec3(m.positions[m.indices[t]]),
                      glm::cross(glm::dvec3(m.positions[m.indices[t + 1]]), glm::dvec3(m.positions[m.indices[t + 2]])));
    return v / 6.0;
}

TEST(HeadMesh, EllipsoidIsClosedOutwardAndOfItsVolume) {
    Ellipsoid e{glm::vec3(1.0f, -2.0f, 0.5f), glm::vec3(3.0f, 4.0f, 2.0f)};
    HeadMesh m = ellipsoid_mesh(e, 64, 32);
    EXPECT_NO_THROW(check_head(m, "ellipsoid"));
    EXPECT_EQ(open_edges(m), 0u);
    EXPECT_EQ(m.triangle_count(), size_t(2 * 64 * 31));
    double exact = 4.0 / 3.0 * 3.14159265 * 3.0 * 4.0 * 2.0;
    EXPECT_NEAR(signed_volume(m) / exact, 1.0, 0.01); // inscribed: a little less, positive (counter-clockwise)
    EXPECT_LT(signed_volume(m), exact);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        glm::vec3 q = (m.positions[i] - e.centre) / e.radii;
        EXPECT_NEAR(glm::length(q), 1.0f, 1e-5f);
        EXPECT_GT(glm::dot(m.normals[i], m.positions[i] - e.centre), 0.0f);
        EXPECT_NEAR(glm::length(m.normals[i]), 1.0f, 1e-5f);
    }
}

nlohmann::json procedural_scene(const char* style, int strands) {
    return nlohmann::json{{"hair", {{"procedural", {{"style", style}, {"strands", strands}, {"radius", 0.02}}}}},
                          {"lights", {{"preset", "studio"}, {"count", 1}}}};
}

TEST(DefaultHead, SitsJustUnderTheProceduralRoots) {
    for (const char* style : {"head", "curly"}) {
        SCOPED_TRACE(style);
        Scene s = build_scene(procedural_scene(style, 3000), "");
        ASSERT_FALSE(s.head.empty());
        EXPECT_EQ(open_edges(s.head), 0u);
        // the mesh's vertices lie on a sphere about the origin; its flat triangles a little inside it
        float surface = glm::length(s.head.positions[0]);
        double nearest = 1e9, farthest = 0.0;
        for (size_t k = 0; k < s.hair.strand_count(); ++k) {
            double above = double(glm::length(s.hair.points[s.hair.strand_start[k]])) - double(surface);
            nearest = std::min(nearest, above), farthest = std::max(farthest, above);
        }
        EXPECT_GE(nearest, 0.0);    // no root inside the head
        EXPECT_LE(farthest, 0.021); // every root on it: one fibre radius (0.02) above
        EXPECT_NEAR(nearest, 0.02, 1e-3);
    }
    EXPECT_TRUE(build_scene(procedural_scene("sheet", 50), "").head.empty()); // no scalp, no head
}

TEST(DefaultHead, RootsFitFindsTheScalpOfAHairFile) {
    ProceduralHair spec;
    spec.strands = 2000;
    StrandSet hair = generate_hair(spec);
    std::optional<Ellipsoid> e = fit_roots_ellipsoid(hair, 0.01f);
    ASSERT_TRUE(e.has_value());
    EXPECT_LT(glm::length(e->centre), 0.1f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e->radii[c], 9.0f, 0.1f) << c;
    for (size_t k = 0; k < hair.strand_count(); ++k) // none inside
        EXPECT_GE(glm::length((hair.points[hair.strand_start[k]] - e->centre) / e->radii), 1.0f);
    spec.style = "sheet"; // roots on a line: no ellipsoid
    EXPECT_FALSE(fit_roots_ellipsoid(generate_hair(spec), 0.01f).has_value());
}

std::string obj_path() { return std::string(HAIRSHADE_SOURCE_DIR) + "/tests/data/head_lowpoly.obj"; }

TEST(HeadObj, ReadsTheCommittedLowPolyHead) {
    std::vector<std::string> warnings;
    HeadMesh m = read_head_obj(obj_path(), &warnings);
    EXPECT_TRUE(warnings.empty());
    EXPECT_EQ(m.positions.size(), 10u);
    EXPECT_EQ(m.triangle_count(), 16u);
    EXPECT_EQ(open_edges(m), 0u);
    // two pyramids over the regular octagon of circumradius 1 (area 2 sqrt 2), heights 0.9 and 1.5
    EXPECT_NEAR(signed_volume(m), 2.0 * std::sqrt(2.0) * (0.9 + 1.5) / 3.0, 1e-4);
    EXPECT_NEAR(m.normals[0].y, 1.0f, 1e-5f); // the crown's normal: up
    EXPECT_NEAR(m.normals[9].y, -1.0f, 1e-5f);
}

TEST(HeadObj, TurnsClockwiseFacesRound) {
    fs::path dir = fs::path(::testing::TempDir()) / "head_obj_clockwise";
    fs::create_directories(dir);
    std::ofstream(dir / "cw.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
    HeadMesh m = read_head_obj((dir / "cw.obj").string());
    EXPECT_NEAR(signed_volume(m), 1.0 / 6.0, 1e-6);
}

TEST(HeadObj, RejectsMissingTruncatedAndLyingFiles) {
    fs::path dir = fs::path(::testing::TempDir()) / "head_obj_bad";
    fs::create_directories(dir);
    // the committed head cut off after its fifth vertex: faces refer to vertices it no longer has
    std::ifstream whole(obj_path());
    std::ofstream cut(dir / "truncated.obj");
    int vertices = 0;
    for (std::string line; std::getline(whole, line);) {
        if (line.rfind("v ", 0) == 0 && ++vertices > 5) continue;
        cut << line << "\n";
    }
    cut.close();
    std::ofstream(dir / "nan.obj") << "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "short_vertex.obj") << "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n";
    std::ofstream(dir / "no_faces.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    std::ofstream(dir / "bad_face.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 x\n";
    struct Case {
        const char* file;
        const char* message;
    };
    for (Case c : {Case{"missing.obj", "cannot open head file"}, Case{"truncated.obj", "refers to vertex 6"},
                   Case{"nan.obj", "not finite"}, Case{"short_vertex.obj", "needs three coordinates"},
                   Case{"no_faces.obj", "has no triangles"}, Case{"bad_face.obj", "not a readable OBJ"}}) {
        std::string message = input_error_of([&] { read_head_obj((dir / c.file).string()); });
        EXPECT_NE(message.find(c.message), std::string::npos) << c.file << ": " << message;
    }
    // and through a scene: the same message, naming the key's file
    nlohmann::json j = procedural_scene("head", 50);
    j["head"] = {{"file", (dir / "no_faces.obj").string()}};
    EXPECT_NE(input_error_of([&] { build_scene(j, ""); }).find("has no triangles"), std::string::npos);
}

TEST(HeadKeys, AreCheckedAndSwitchTheHead) {
    nlohmann::json j = procedural_scene("head", 50);
    Scene on = build_scene(j, "");
    EXPECT_FALSE(on.head.empty());
    apply_override(j, "head.enabled=false");
    EXPECT_TRUE(build_scene(j, "").head.empty());
    j = procedural_scene("head", 50);
    apply_override(j, "head.file=" + obj_path());
    apply_override(j, "head.albedo=0.1,0.2,0.3");
    Scene obj = build_scene(j, "");
    EXPECT_EQ(obj.head.triangle_count(), 16u);
    EXPECT_FLOAT_EQ(obj.head.albedo.z, 0.3f);
    struct Case {
        const char* key;
        nlohmann::json value;
        const char* message;
    };
    for (const Case& c :
         {Case{"enabled", 1, "head.enabled must be true or false"},
          Case{"albedo", {0.5, 2.0, 0.5}, "head.albedo must be three numbers in [0, 1]"},
          Case{"albedo", "red", "head.albedo must be [x, y, z]"}, Case{"file", 3, "head.file must be a string"},
          Case{"colour", 1, "unknown key 'head.colour'"}}) {
        nlohmann::json k = procedural_scene("head", 50);
        k["head"][c.key] = c.value;
        std::string message = input_error_of([&] { build_scene(k, ""); });
        EXPECT_NE(message.find(c.message), std::string::npos) << c.key << ": " << message;
    }
    nlohmann::json k = procedural_scene("head", 50);
    EXPECT_NE(input_error_of([&] { apply_override(k, "head.colour=1"); }).find("unknown key 'colour'"),
              std::string::npos);
}

double hair_mass(const StrandSet& s) {
    double m = 0.0;
    for (size_t k = 0; k < s.strand_count(); ++k)
        for (uint32_t i = s.strand_start[k]; i + 1 < s.strand_start[k + 1]; ++i)
            m += double(glm::length(s.points[i + 1] - s.points[i])) * (double(s.radius[i]) + double(s.radius[i + 1]));
    return m;
}

double level0_mass(const DensityVolume& v) {
    double sum = 0.0;
    for (float d : v.levels[0]) sum += d;
    return sum * double(v.voxel) * double(v.voxel) * double(v.voxel);
}

TEST(HeadDensity, IsOpaqueInsideAndKeepsTheHairsMassApart) {
    Scene s = build_scene(procedural_scene("head", 1000), "");
    DensityOptions with;
    with.head = &s.head;
    DensityVolume hair_only = build_density_volume(s.hair), v = build_density_volume(s.hair, with);
    EXPECT_FALSE(hair_only.has_head);
    EXPECT_DOUBLE_EQ(hair_only.head_mass, 0.0);
    ASSERT_TRUE(v.has_head);
    // the hair's mass as before; the head's is its volume times kHeadCrossingsPerVoxel / voxel
    EXPECT_NEAR((level0_mass(v) - v.head_mass) / hair_mass(s.hair), 1.0, 1e-3);
    double head_volume = signed_volume(s.head);
    EXPECT_NEAR(v.head_mass / (head_volume * double(kHeadCrossingsPerVoxel) / double(v.voxel)), 1.0, 0.01);
    // the voxel at the centre: wholly inside
    glm::ivec3 c = glm::ivec3((-v.origin) / v.voxel);
    size_t centre = size_t(c.x) + size_t(v.dims.x) * (size_t(c.y) + size_t(v.dims.y) * size_t(c.z));
    EXPECT_FLOAT_EQ(v.levels[0][centre], kHeadCrossingsPerVoxel / v.voxel);
    // a thin ray through the head passes nothing (the march stops once T < 1e-4), one through the hair alone
    // (without the head) far more
    DensityBinding bind(v);
    sl::HsDensityGrid g{v.origin, glm::vec3(v.dims), v.voxel, float(v.level_count() - 1)};
    EXPECT_LT(sl::hs_transmittance(g, glm::vec3(0.0f, 0.0f, -12.0f), glm::vec3(0, 0, 1), 0.0f, 0.6f, 64), 1e-4f);
    {
        DensityBinding bind_hair(hair_only);
        sl::HsDensityGrid h{hair_only.origin, glm::vec3(hair_only.dims), hair_only.voxel,
                            float(hair_only.level_count() - 1)};
        EXPECT_GT(sl::hs_transmittance(h, glm::vec3(0.0f, 0.0f, -12.0f), glm::vec3(0, 0, 1), 0.0f, 0.6f, 64), 0.01f);
    }
    // an empty head: the volume of the hair alone, value for value
    HeadMesh none;
    DensityOptions empty;
    empty.head = &none;
    DensityVolume same = build_density_volume(s.hair, empty);
    EXPECT_EQ(same.dims, hair_only.dims);
    EXPECT_TRUE(same.levels == hair_only.levels);
}

TEST(HeadDensity, InsideFractionOfTheObjHeadIsItsVolume) {
    HeadMesh m = read_head_obj(obj_path());
    const float voxel = 0.05f;
    glm::ivec3 dims(48, 56, 48);
    glm::vec3 origin(-1.2f, -1.4f, -1.2f);
    std::vector<float> inside = head_inside_fraction(m, dims, origin, voxel);
    double sum = 0.0;
    for (float f : inside) {
        EXPECT_GE(f, 0.0f);
        EXPECT_LE(f, 1.0f);
        sum += f;
    }
    EXPECT_NEAR(sum * double(voxel) * voxel * voxel / signed_volume(m), 1.0, 0.01);
}

} // namespace
} // namespace hairshade
