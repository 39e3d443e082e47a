// The GPU's linear readback against the CPU mirror, pixel by pixel, where each pixel's tangent and view
// direction are known: straight strands tilted in depth under an orthographic camera.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "gpu/gl_context.h"
#include "render/cpu_shading.h"
#include "render/hair_renderer.h"

namespace hairshade {
namespace {

constexpr int kSize = 64;
constexpr int kStrands = 8;
constexpr float kPixel = 0.25f;          // world units a pixel: the view is 16 units high
constexpr float kRadius = 2.6f * kPixel; // ribbons 5.2 pixels wide: the central rows are fully covered

// Strand k runs across the image at pixel row 4 + 8k, its tangent tilted by a_k out of the image plane
// (and its major axis, modifiers varied per strand).
struct Sheet {
    StrandSet hair;
    std::vector<glm::vec3> tangents;
};

Sheet tilted_strands() {
    Sheet s;
    s.hair.strand_start.push_back(0);
    for (int k = 0; k < kStrands; ++k) {
        float a = glm::radians(-70.0f + 20.0f * float(k)); // -70 .. 70 degrees towards / away from the eye
        glm::vec3 t(std::cos(a), 0.0f, std::sin(a));
        float y = 8.0f - (4.0f + 8.0f * float(k)) * kPixel; // pixel row centre (row 0 at the top)
        y -= 0.5f * kPixel;
        glm::vec3 c(0.0f, y, 0.0f);
        s.hair.points.push_back(c - 30.0f * t);
        s.hair.points.push_back(c + 30.0f * t);
        s.hair.radius.push_back(kRadius);
        s.hair.radius.push_back(kRadius);
        s.hair.strand_start.push_back(uint32_t(s.hair.points.size()));
        s.hair.major_axis.push_back(
            glm::normalize(glm::vec3(0.0f, std::cos(0.4f * float(k)), std::sin(0.4f * float(k)))));
        s.hair.modifiers.push_back(
            glm::vec4(0.5f + 0.2f * float(k), 1.0f, 1.5f - 0.1f * float(k), 0.8f + 0.06f * float(k)));
        s.tangents.push_back(t);
    }
    finalize_strands(s.hair, "test strands");
    return s;
}

Camera front_orthographic() {
    Camera c;
    c.orthographic = true;
    c.target = glm::vec3(0.0f);
    c.eye = glm::vec3(0.0f, 0.0f, 30.0f);
    c.ortho_height = kSize * kPixel;
    c.near_plane = 1.0f;
    c.far_plane = 60.0f;
    return c;
}

struct Comparison {
    int compared = 0;
    double worst = 0.0;
};

// Pixels of the strands' central rows (1 row either side of the centre), columns 8 .. 55.
template <class Expected>
Comparison compare_rows(const Image& gpu, Expected expected, float floor) {
    Comparison c;
    for (int k = 0; k < kStrands; ++k) {
        glm::vec3 want = expected(k);
        for (int row = 3 + 8 * k; row <= 5 + 8 * k; ++row)
            for (int x = 8; x < kSize - 8; ++x)
                for (int ch = 0; ch < 3; ++ch) {
                    if (want[ch] < floor) continue;
                    double rel = std::abs(gpu.at(x, row, ch) - want[ch]) / want[ch];
                    c.worst = std::max(c.worst, rel);
                    ++c.compared;
                }
    }
    std::printf("[ mirror   ] worst relative difference %.2e over %d channel values\n", c.worst, c.compared);
    return c;
}

class GpuMirror : public ::testing::Test {
protected:
    void SetUp() override {
        context_ = create_headless_context(Backend::Egl);
        renderer_ = std::make_unique<HairRenderer>();
        sheet_ = tilted_strands();
        renderer_->set_hair(sheet_.hair);
        settings_.width = settings_.height = kSize;
        settings_.background = false;
        settings_.xu_variant = XuVariant::Seed; // the seed variant's m-interval path; the improved one has its test
    }
    SampleGeometry geometry(int k) const {
        SampleGeometry g;
        g.modifiers = sheet_.hair.modifiers[size_t(k)];
        g.major_axis = sheet_.hair.major_axis[size_t(k)];
        g.tangent = sheet_.tangents[size_t(k)];
        g.wo = glm::vec3(0.0f, 0.0f, 1.0f); // orthographic: towards the eye everywhere
        return g;
    }
    std::unique_ptr<GlContext> context_;
    std::unique_ptr<HairRenderer> renderer_;
    Sheet sheet_;
    RenderSettings settings_;
};

TEST_F(GpuMirror, XuMatchesCpuPerPixel) {
    FiberParams p;
    p.eccentricity = 0.9; // exercises the per-strand major axis
    std::vector<SrbfLight> lights = studio_lights(8);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    renderer_->render(front_orthographic(), settings_);
    Image gpu = renderer_->read_linear();
    float peak = 0.0f;
    std::vector<glm::vec3> want;
    for (int k = 0; k < kStrands; ++k) {
        want.push_back(shade_xu_cpu(p, geometry(k), lights, settings_.lobe_gains, settings_.quadrature_intervals));
        peak = std::max({peak, want.back().x, want.back().y, want.back().z});
    }
    ASSERT_GT(peak, 0.01f);
    Comparison c = compare_rows(
        gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
    EXPECT_GT(c.compared, kStrands * 3 * 48 * 2); // most channels are above the floor
    EXPECT_LT(c.worst, 1e-3) << "worst relative difference over " << c.compared << " channel values";
    // and the pixels between strands are empty: the rows really are each strand's own
    EXPECT_EQ(gpu.at(32, 0, 0), 0.0f);
}

// xu's improved variant (xu.variant "improved": HS_XU_IMPROVED, its three tables) against its mirror, on
// painted strands (the fit tables' sigma_a range) and eccentric fibres.
TEST_F(GpuMirror, XuImprovedMatchesCpuPerPixel) {
    FiberParams p;
    p.eccentricity = 0.9;
    std::vector<SrbfLight> lights = studio_lights(8);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    settings_.xu_variant = XuVariant::Improved;
    renderer_->render(front_orthographic(), settings_);
    Image gpu = renderer_->read_linear();
    float peak = 0.0f;
    std::vector<glm::vec3> want;
    for (int k = 0; k < kStrands; ++k) {
        want.push_back(shade_xu_cpu(p, geometry(k), lights, settings_.lobe_gains, 0, XuVariant::Improved));
        peak = std::max({peak, want.back().x, want.back().y, want.back().z});
        // and it is not the seed variant's image
        glm::vec3 seed = shade_xu_cpu(p, geometry(k), lights, settings_.lobe_gains, settings_.quadrature_intervals);
        EXPECT_GT(glm::length(want.back() - seed), 1e-3f * glm::length(seed)) << "strand " << k;
    }
    ASSERT_GT(peak, 0.01f);
    Comparison c = compare_rows(
        gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
    EXPECT_GT(c.compared, kStrands * 3 * 48 * 2);
    EXPECT_LT(c.worst, 1e-3) << "worst relative difference over " << c.compared << " channel values";
}

TEST_F(GpuMirror, EachLobeAloneMatchesCpu) {
    FiberParams p;
    std::vector<SrbfLight> lights = studio_lights(5);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    for (glm::vec3 gains : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
        settings_.lobe_gains = gains;
        renderer_->render(front_orthographic(), settings_);
        Image gpu = renderer_->read_linear();
        std::vector<glm::vec3> want;
        float peak = 0.0f;
        for (int k = 0; k < kStrands; ++k) {
            want.push_back(shade_xu_cpu(p, geometry(k), lights, gains, settings_.quadrature_intervals));
            peak = std::max({peak, want.back().x, want.back().y, want.back().z});
        }
        ASSERT_GT(peak, 0.0f);
        Comparison c = compare_rows(
            gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
        EXPECT_GT(c.compared, 0);
        EXPECT_LT(c.worst, 1e-3) << "lobe gains " << gains.x << " " << gains.y << " " << gains.z;
    }
}

TEST_F(GpuMirror, ReferenceMatchesCpuPerPixel) {
    FiberParams p;
    std::vector<SrbfLight> lights = studio_lights(5);
    auto radiance = [&](const glm::vec3& w) { return srbf_radiance(lights, w); };
    std::vector<EnvDirection> dirs = cube_directions(radiance, 384); // 8 x 8 a face: a test, not an accuracy judgement
    renderer_->set_params(p);
    renderer_->set_reference_directions(dirs);
    settings_.method = ShadingMethod::Reference;
    settings_.reference_chunk = 100; // several additive passes
    std::vector<double> fractions;
    renderer_->render(front_orthographic(), settings_, [&](const std::string&, double f) { fractions.push_back(f); });
    ASSERT_EQ(fractions.size(), 4u);
    EXPECT_DOUBLE_EQ(fractions[0], 100.0 / 384.0);
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    Image gpu = renderer_->read_linear();
    std::vector<glm::vec3> want;
    float peak = 0.0f;
    for (int k = 0; k < kStrands; ++k) {
        want.push_back(shade_reference_cpu(p, geometry(k), dirs, settings_.lobe_gains));
        peak = std::max({peak, want.back().x, want.back().y, want.back().z});
    }
    ASSERT_GT(peak, 0.01f);
    Comparison c = compare_rows(
        gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
    EXPECT_GT(c.compared, kStrands * 3 * 48 * 2);
    EXPECT_LT(c.worst, 1e-3);
}

// A parameter or paint edit rebuilds the fit tables (glsl/hs_xu_fits.glsl): the frame after the edits equals
// a fresh renderer's frame of the same state, bit for bit.
TEST_F(GpuMirror, FitTablesFollowParameterAndPaintEdits) {
    std::vector<SrbfLight> lights = studio_lights(6);
    renderer_->set_lights(lights);
    renderer_->render(front_orthographic(), settings_);
    Image before = renderer_->read_linear();
    FiberParams p;
    p.sigma_a = {0.2, 1.4, 3.0};
    p.eccentricity = 0.9;
    p.w_c_deg = 15.0;
    std::vector<glm::vec4> painted = sheet_.hair.modifiers;
    painted[2] = glm::vec4(3.0f, 0.1f, 2.5f, 1.0f); // widens the sigma_a range
    renderer_->set_params(p);
    renderer_->set_strand_modifiers(painted);
    renderer_->render(front_orthographic(), settings_);
    Image edited = renderer_->read_linear();

    HairRenderer fresh;
    StrandSet hair = sheet_.hair;
    hair.modifiers = painted;
    fresh.set_hair(hair);
    fresh.set_lights(lights);
    fresh.set_params(p);
    fresh.render(front_orthographic(), settings_);
    Image want = fresh.read_linear();
    ASSERT_EQ(edited.pixels.size(), want.pixels.size());
    size_t differing = 0, changed = 0;
    for (size_t i = 0; i < want.pixels.size(); ++i) {
        differing += edited.pixels[i] != want.pixels[i];
        changed += edited.pixels[i] != before.pixels[i];
    }
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(changed, want.pixels.size() / 10); // the edit did change the image
    // and the edited strand matches the mirror with its painted scales
    SampleGeometry g = geometry(2);
    g.modifiers = painted[2];
    glm::vec3 cpu = shade_xu_cpu(p, g, lights, settings_.lobe_gains, settings_.quadrature_intervals);
    for (int ch = 0; ch < 3; ++ch) {
        if (cpu[ch] > 1e-4f) {
            EXPECT_NEAR(edited.at(32, 4 + 8 * 2, ch), cpu[ch], 1e-3 * cpu[ch]) << "channel " << ch;
        }
    }
}

// Method table: the table's strands by the convolution table, painted strands (2 and 5 here) by xu in
// the same pass, against the CPU mirror of both (shade_table_cpu); for each xu variant, which the table is
// built from (the GPU build, glsl/conv_table_build.frag, against the CPU builder).
TEST_F(GpuMirror, TableMatchesCpuPerPixelWithPaintedStrandsByXu) {
    FiberParams p;
    std::vector<SrbfLight> lights = studio_lights(8);
    for (int k = 0; k < kStrands; ++k)
        if (k != 2 && k != 5) sheet_.hair.modifiers[size_t(k)] = glm::vec4(1.0f);
    renderer_->set_hair(sheet_.hair);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    settings_.method = ShadingMethod::Table;
    std::vector<glm::vec3> by_variant[2];
    for (XuVariant v : {XuVariant::Seed, XuVariant::Improved}) {
        SCOPED_TRACE(xu_variant_name(v));
        settings_.xu_variant = v;
        const int m = v == XuVariant::Seed ? settings_.quadrature_intervals : 0;
        renderer_->render(front_orthographic(), settings_);
        Image gpu = renderer_->read_linear();
        ConvolutionTable table = build_convolution_table(p, table_source_of(v));
        float peak = 0.0f;
        std::vector<glm::vec3>& want = by_variant[v == XuVariant::Improved ? 1 : 0];
        for (int k = 0; k < kStrands; ++k) {
            want.push_back(shade_table_cpu(table, p, geometry(k), lights, settings_.lobe_gains, m, v));
            peak = std::max({peak, want.back().x, want.back().y, want.back().z});
        }
        ASSERT_GT(peak, 0.01f);
        // the painted strands really are xu's, the others differ from xu (by the table's interpolation)
        for (int k : {2, 5}) {
            EXPECT_EQ(want[size_t(k)], shade_xu_cpu(p, geometry(k), lights, settings_.lobe_gains, m, v));
        }
        EXPECT_NE(want[0], shade_xu_cpu(p, geometry(0), lights, settings_.lobe_gains, m, v));
        Comparison c = compare_rows(
            gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
        EXPECT_GT(c.compared, kStrands * 3 * 48 * 2);
        EXPECT_LT(c.worst, 1e-3) << "worst relative difference over " << c.compared << " channel values";
    }
    // the two tables are two closed forms' (strand 0 is the table's)
    EXPECT_GT(glm::length(by_variant[1][0] - by_variant[0][0]), 1e-3f * glm::length(by_variant[0][0]));
}

// Eccentric fibres are not the table's: method table shades them all by xu (the same image as xu's).
TEST_F(GpuMirror, TableShadesEccentricFibresByXu) {
    FiberParams p;
    p.eccentricity = 0.9;
    std::vector<SrbfLight> lights = studio_lights(5);
    for (glm::vec4& m : sheet_.hair.modifiers) m = glm::vec4(1.0f); // nothing painted
    renderer_->set_hair(sheet_.hair);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    renderer_->render(front_orthographic(), settings_);
    Image xu = renderer_->read_linear();
    settings_.method = ShadingMethod::Table;
    renderer_->render(front_orthographic(), settings_);
    Image table = renderer_->read_linear();
    RelativeDifference d = relative_difference(table, xu);
    EXPECT_LT(d.l1, 1e-5);
    // and a parameter edit back to round fibres gives the table's image, which differs from xu's
    p.eccentricity = 1.0;
    renderer_->set_params(p);
    renderer_->render(front_orthographic(), settings_);
    Image round_table = renderer_->read_linear();
    settings_.method = ShadingMethod::Xu;
    renderer_->render(front_orthographic(), settings_);
    EXPECT_GT(relative_difference(round_table, renderer_->read_linear()).l1, 1e-3);
}

// The display pass is the mirror's hs_display_encode of the linear image, to 8-bit rounding.
TEST_F(GpuMirror, DisplayEncodingMatchesCpu) {
    std::vector<SrbfLight> lights = studio_lights(5);
    renderer_->set_lights(lights);
    for (ToneCurve curve : {ToneCurve::Clamp, ToneCurve::Reinhard, ToneCurve::Aces}) {
        settings_.tone_curve = curve;
        settings_.exposure = 0.7f;
        renderer_->render(front_orthographic(), settings_);
        Image linear = renderer_->read_linear(), display = renderer_->read_display();
        float worst = 0.0f;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                glm::vec3 v(linear.at(x, y, 0), linear.at(x, y, 1), linear.at(x, y, 2));
                glm::vec3 e = display_encode_cpu(v, settings_.exposure, int(curve));
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(display.at(x, y, c) - e[c]));
            }
        EXPECT_LE(worst, 0.6f / 255.0f) << "tone curve "
                                        << tone_curve_name(curve); // rounding to 8 bits, plus float noise
    }
}

// The background is the environment in each pixel's view direction (orthographic: -z everywhere).
TEST_F(GpuMirror, BackgroundIsTheEnvironmentBehind) {
    std::vector<SrbfLight> lights = studio_lights(5);
    lights[2].xi = glm::vec3(0.0f, 0.0f, -1.0f); // the rim light straight behind the sheet, for a bright sky there
    auto radiance = [&](const glm::vec3& w) { return srbf_radiance(lights, w); };
    renderer_->set_environment(equirect_image(radiance, 512, 256));
    settings_.background = true;
    renderer_->render(front_orthographic(), settings_);
    Image linear = renderer_->read_linear();
    glm::vec3 want = radiance(glm::vec3(0.0f, 0.0f, -1.0f));
    ASSERT_GT(want.x, 1.0f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(linear.at(32, 0, c), want[c], 0.01f * want[c]) << "channel " << c;
}

// Dual scattering alone (lobe gains 0, shading.multiple_scattering on; no self-shadowing, so the direct
// fraction is 1, no fibre lies towards a light and only the local term remains) against the mirror, with the
// strands' painted sigma_a and beta_R scales.
TEST_F(GpuMirror, DualScatteringMatchesCpuPerPixel) {
    FiberParams p;
    p.sigma_a = {0.126, 0.209, 0.411}; // eumelanin 0.3: blond
    std::vector<SrbfLight> lights = studio_lights(6);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    settings_.multiple_scattering = true;
    settings_.lobe_gains = glm::vec3(0.0f);
    renderer_->render(front_orthographic(), settings_);
    Image gpu = renderer_->read_linear();
    std::vector<float> direct(lights.size(), 1.0f), crossed(lights.size(), 0.0f);
    std::vector<glm::vec3> want;
    float peak = 0.0f;
    for (int k = 0; k < kStrands; ++k) {
        want.push_back(shade_dual_cpu(p, geometry(k), lights, direct, crossed));
        peak = std::max({peak, want.back().x, want.back().y, want.back().z});
    }
    ASSERT_GT(peak, 1e-3f);
    Comparison c = compare_rows(
        gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
    EXPECT_GT(c.compared, kStrands * 3 * 48 * 2);
    EXPECT_LT(c.worst, 1e-3);
    // each painted strand's own multiple scattering: the strands' sigma_a scales differ, and so do their values
    EXPECT_GT(std::abs(want[0].x - want[7].x), 0.05f * want[0].x);
}

// Multiple scattering off leaves the image as it was (the programs without HS_DUAL); on, it adds its own
// term to the lobes: shaded = lobes + dual within float noise, and blond hair is brighter.
TEST_F(GpuMirror, MultipleScatteringAddsToTheLobesAndOffIsUnchanged) {
    FiberParams p;
    p.sigma_a = {0.126, 0.209, 0.411};
    std::vector<SrbfLight> lights = studio_lights(6);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    renderer_->render(front_orthographic(), settings_);
    Image before = renderer_->read_linear();
    settings_.multiple_scattering = true;
    renderer_->render(front_orthographic(), settings_);
    Image both = renderer_->read_linear();
    settings_.lobe_gains = glm::vec3(0.0f);
    renderer_->render(front_orthographic(), settings_);
    Image dual = renderer_->read_linear();
    settings_.multiple_scattering = false;
    settings_.lobe_gains = glm::vec3(1.0f);
    renderer_->render(front_orthographic(), settings_);
    Image after = renderer_->read_linear();
    EXPECT_EQ(after.pixels, before.pixels); // off again: bit for bit
    double sum_before = 0.0, sum_dual = 0.0, worst = 0.0;
    for (size_t i = 0; i < both.pixels.size(); ++i) {
        double expect = double(before.pixels[i]) + double(dual.pixels[i]);
        worst = std::max(worst, std::abs(double(both.pixels[i]) - expect) / std::max(expect, 1e-3));
        sum_before += before.pixels[i];
        sum_dual += dual.pixels[i];
    }
    std::printf("[ mirror   ] dual adds %.1f%% to the blond sheet (no shadows: the local term); sum worst %.1e\n",
                100.0 * sum_dual / sum_before, worst);
    EXPECT_LT(worst, 1e-4);
    EXPECT_GT(sum_dual, 0.01 * sum_before);
}

// Method table adds the same dual-scattering term after its lobes, for the strands it holds and for the
// painted ones it shades by xu.
TEST_F(GpuMirror, TableAddsTheSameDualScattering) {
    FiberParams p;
    p.sigma_a = {0.126, 0.209, 0.411};
    std::vector<SrbfLight> lights = studio_lights(5);
    for (int k = 0; k < kStrands; ++k)
        if (k != 2 && k != 5) sheet_.hair.modifiers[size_t(k)] = glm::vec4(1.0f);
    renderer_->set_hair(sheet_.hair);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    settings_.method = ShadingMethod::Table;
    settings_.multiple_scattering = true;
    settings_.lobe_gains = glm::vec3(0.0f);
    renderer_->render(front_orthographic(), settings_);
    Image gpu = renderer_->read_linear();
    std::vector<float> direct(lights.size(), 1.0f), crossed(lights.size(), 0.0f);
    std::vector<glm::vec3> want;
    float peak = 0.0f;
    for (int k = 0; k < kStrands; ++k) {
        want.push_back(shade_dual_cpu(p, geometry(k), lights, direct, crossed));
        peak = std::max({peak, want.back().x, want.back().y, want.back().z});
    }
    ASSERT_GT(peak, 1e-3f);
    Comparison c = compare_rows(
        gpu, [&](int k) { return want[size_t(k)]; }, 1e-3f * peak);
    EXPECT_GT(c.compared, kStrands * 3 * 48 * 2);
    EXPECT_LT(c.worst, 1e-3);
}

// shading.energy_conserving: M_p with unit area over theta_i halves every lobe of S, for xu, the table and
// the reference alike, and the dual-scattering term (its lobes have unit area in theta_h as the seed's M_p;
// its attenuations are N_p's energies and do not change): on = half the lobes + half the dual term, within
// float noise.
TEST_F(GpuMirror, EnergyConservingHalvesTheLobesAndTheDualTerm) {
    FiberParams p;
    p.sigma_a = {0.126, 0.209, 0.411};
    std::vector<SrbfLight> lights = studio_lights(5);
    renderer_->set_params(p);
    renderer_->set_lights(lights);
    renderer_->set_reference_directions(
        cube_directions([&](const glm::vec3& w) { return srbf_radiance(lights, w); }, 384));
    for (ShadingMethod m : {ShadingMethod::Xu, ShadingMethod::Table, ShadingMethod::Reference}) {
        settings_.method = m;
        const bool dual = m != ShadingMethod::Reference;
        settings_.multiple_scattering = false;
        settings_.energy_conserving = false;
        renderer_->render(front_orthographic(), settings_);
        Image lobes = renderer_->read_linear();
        Image term;
        if (dual) {
            settings_.multiple_scattering = true; // the dual term alone
            settings_.lobe_gains = glm::vec3(0.0f);
            renderer_->render(front_orthographic(), settings_);
            term = renderer_->read_linear();
            settings_.lobe_gains = glm::vec3(1.0f);
        }
        settings_.energy_conserving = true;
        renderer_->render(front_orthographic(), settings_);
        Image conserving = renderer_->read_linear();
        double worst = 0.0, sum_lobes = 0.0, sum_conserving = 0.0;
        for (size_t i = 0; i < lobes.pixels.size(); ++i) {
            double expect = 0.5 * (double(lobes.pixels[i]) + (dual ? double(term.pixels[i]) : 0.0));
            worst = std::max(worst, std::abs(double(conserving.pixels[i]) - expect) / std::max(expect, 1e-3));
            sum_lobes += lobes.pixels[i];
            sum_conserving += conserving.pixels[i];
        }
        std::printf("[ mirror   ] %s: energy conserving %.3f of the seed's (%s); worst %.1e\n", method_name(m),
                    sum_conserving / sum_lobes, dual ? "the dual term" : "no dual term", worst);
        EXPECT_GT(sum_lobes, 1.0) << method_name(m);
        EXPECT_LT(worst, 1e-4) << method_name(m);
        if (!dual) {
            EXPECT_NEAR(sum_conserving / sum_lobes, 0.5, 1e-5);
        } else {
            EXPECT_GT(sum_conserving / sum_lobes, 0.5); // the dual term adds to the halved lobes
        }
        settings_.energy_conserving = false;
    }
}

} // namespace
} // namespace hairshade
