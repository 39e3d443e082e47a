// The renderer recomputes only what changed (an edit keeps the visibility buffer, an exposure edit runs the
// display pass alone), bit for bit as a fresh renderer; a progressive frame sums to the one-shot frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "gpu/gl_context.h"
#include "hair/head.h"
#include "hair/procedural.h"
#include "image/env_sampling.h"
#include "render/camera.h"
#include "render/hair_renderer.h"
#include "render/passes/row_work_pass.h"
#include "srbf/srbf_lights.h"

namespace hairshade {
namespace {

struct State {
    FiberParams params;
    std::vector<SrbfLight> lights = studio_lights(12);
    std::vector<glm::vec4> modifiers;
    RenderSettings settings;
    Camera camera;
};

class FrameReuse : public ::testing::Test {
protected:
    void SetUp() override {
        context_ = create_headless_context(Backend::Auto);
        ProceduralHair spec;
        spec.strands = 600, spec.segments = 12;
        hair_ = generate_hair(spec);
        state_.settings.width = 96, state_.settings.height = 80;
        state_.settings.pass_items = 3; // four additive slices of the 12 lights
        state_.camera.yaw_deg = 20.0f;
        frame_bounds(state_.camera, bounds_of(hair_), 96.0f / 80.0f);
        state_.modifiers = hair_.modifiers;
        sort_by_power(state_.lights);
    }

    void upload(HairRenderer& r, const State& s) const {
        r.set_params(s.params);
        r.set_lights(s.lights);
        r.set_strand_modifiers(s.modifiers);
    }

    // The frame of `s` from a renderer that never rendered before.
    std::pair<Image, Image> fresh_frame(const State& s) const {
        HairRenderer r;
        r.set_hair(hair_);
        upload(r, s);
        r.render(s.camera, s.settings);
        return {r.read_linear(), r.read_display()};
    }

    std::unique_ptr<GlContext> context_;
    StrandSet hair_;
    State state_;
};

void expect_same_pixels(const Image& a, const Image& b, const char* what) {
    ASSERT_EQ(a.width, b.width) << what;
    ASSERT_EQ(a.height, b.height) << what;
    size_t differ = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i) differ += a.pixels[i] != b.pixels[i] ? 1 : 0;
    EXPECT_EQ(differ, 0u) << what << ": values that differ from the fresh renderer's";
}

TEST_F(FrameReuse, AnEditShadesAgainWithoutTheVisibilityPassAndEqualsAFreshFrame) {
    HairRenderer r;
    r.set_hair(hair_);
    State s = state_;
    upload(r, s);
    FrameStats first = r.render(s.camera, s.settings);
    EXPECT_TRUE(first.visibility_ran);
    size_t visibility = r.visibility_runs(), shading = r.shading_runs();
    EXPECT_EQ(visibility, 1u);

    struct Edit {
        const char* name;
        std::function<void(State&)> change;
        bool shades; // false: the display pass alone
    };
    std::vector<Edit> edits = {
        {"parameter", [](State& x) { x.params.alpha_R_deg = -5.0, x.params.eta = 1.6; }, true},
        {"lobe gains",
         [](State& x) {
             x.settings.lobe_gains = {1.5f, 0.5f, 1.0f};
         },
         true},
        {"light amplitude", [](State& x) { x.lights[0].L *= 1.7f; }, true},
        {"paint",
         [](State& x) {
             x.modifiers[7] = {2.0f, 0.5f, 0.5f, 1.3f};
         },
         true},
        {"exposure", [](State& x) { x.settings.exposure = 1.25f; }, false},
        {"tone curve", [](State& x) { x.settings.tone_curve = ToneCurve::Reinhard; }, false},
        {"m", [](State& x) { x.settings.quadrature_intervals = 6; }, true},
    };
    for (const Edit& e : edits) {
        e.change(s);
        upload(r, s);
        FrameStats stats = r.render(s.camera, s.settings);
        EXPECT_FALSE(stats.visibility_ran) << e.name;
        EXPECT_EQ(r.visibility_runs(), visibility) << e.name;
        EXPECT_EQ(stats.shading_ran, e.shades) << e.name;
        EXPECT_EQ(r.shading_runs(), shading + (e.shades ? 1 : 0)) << e.name;
        shading = r.shading_runs();
        std::pair<Image, Image> want = fresh_frame(s);
        expect_same_pixels(r.read_linear(), want.first, e.name);
        expect_same_pixels(r.read_display(), want.second, e.name);
    }

    // what the visibility buffer depends on runs it again
    s.camera.yaw_deg += 5.0f;
    EXPECT_TRUE(r.render(s.camera, s.settings).visibility_ran);
    EXPECT_EQ(r.visibility_runs(), visibility + 1);
    s.settings.width_scale = 1.5f;
    EXPECT_TRUE(r.render(s.camera, s.settings).visibility_ran);
    s.settings.samples = 2;
    EXPECT_TRUE(r.render(s.camera, s.settings).visibility_ran);
    r.set_hair(hair_);
    upload(r, s);
    EXPECT_TRUE(r.render(s.camera, s.settings).visibility_ran);
    EXPECT_EQ(r.visibility_runs(), visibility + 4);
    std::pair<Image, Image> want = fresh_frame(s);
    expect_same_pixels(r.read_linear(), want.first, "after the view changes");

    // a frame of another size in between (the editor's preview, a screenshot) keeps this size's buffer
    RenderSettings small = s.settings;
    small.width = 48, small.height = 40;
    EXPECT_TRUE(r.render(s.camera, small).visibility_ran);
    EXPECT_FALSE(r.render(s.camera, s.settings).visibility_ran);
    expect_same_pixels(r.read_linear(), want.first, "after a frame of another size");
}

// Relative difference per value, beyond float summation order of a few dozen terms.
void expect_within_summation_order(const Image& got, const Image& want, const char* what) {
    ASSERT_EQ(got.pixels.size(), want.pixels.size()) << what;
    float peak = *std::max_element(want.pixels.begin(), want.pixels.end());
    ASSERT_GT(peak, 0.0f) << what;
    double worst = 0.0;
    for (size_t i = 0; i < got.pixels.size(); ++i) {
        double d = std::abs(double(got.pixels[i]) - double(want.pixels[i]));
        worst = std::max(worst, d / std::max(std::abs(double(want.pixels[i])), 1e-3 * double(peak)));
    }
    std::printf("[ progressive ] %s: worst relative difference %.3g\n", what, worst);
    EXPECT_LE(worst, 1e-5) << what;
}

TEST_F(FrameReuse, AProgressiveFrameEqualsTheOneShotFrame) {
    HairRenderer r;
    r.set_hair(hair_);
    upload(r, state_);
    r.render(state_.camera, state_.settings);
    Image one_shot = r.read_linear();
    size_t visibility = r.visibility_runs();

    // nothing changed: the display pass alone, nothing to refine
    EXPECT_EQ(r.begin_refinement(state_.camera, state_.settings), 0);
    EXPECT_FALSE(r.refinement().active);
    expect_same_pixels(r.read_linear(), one_shot, "a refinement of an unchanged frame");
    // an edit and its undo: the frame must be shaded again
    FiberParams other = state_.params;
    other.eta = 1.7;
    auto edit_and_undo = [&] {
        r.set_params(other);
        r.set_params(state_.params);
    };

    // the same slices over one band: the same sums in the same order
    edit_and_undo();
    int steps = r.begin_refinement(state_.camera, state_.settings);
    EXPECT_EQ(steps, 4);
    EXPECT_EQ(r.visibility_runs(), visibility); // nothing changed: the buffer is kept
    while (r.refinement().active) r.refine();
    expect_same_pixels(r.read_linear(), one_shot, "same slices, one band");

    // two lights a step over three bands: sums in another order
    RefinementOptions o;
    o.items_per_step = 2, o.bands = 3;
    edit_and_undo();
    steps = r.begin_refinement(state_.camera, state_.settings, o);
    EXPECT_EQ(steps, 6 * 3);
    EXPECT_EQ(r.refinement().item_count, 12);
    EXPECT_TRUE(r.refinement().lights);
    double shaded_before = 0.0;
    int displays = 0;
    for (int i = 0; i < steps; ++i) {
        ASSERT_TRUE(r.refinement().active) << i;
        bool shown = r.refine();
        displays += shown ? 1 : 0;
        EXPECT_EQ(shown, i % 3 == 2) << "a slice is shown once over every band";
        EXPECT_GE(r.refinement().power_shaded, shaded_before);
        shaded_before = r.refinement().power_shaded;
        if (i == 2) {
            EXPECT_EQ(r.refinement().items_done, 2);
            // the brightest lights first: the first two carry more than two twelfths of the power
            EXPECT_GT(r.refinement().power_shaded, 2.0 / 12.0);
        }
    }
    EXPECT_EQ(displays, 6);
    EXPECT_FALSE(r.refinement().active);
    EXPECT_EQ(r.refinement().items_done, 12);
    EXPECT_DOUBLE_EQ(r.refinement().power_shaded, 1.0);
    EXPECT_FALSE(r.refine()); // done: nothing more
    expect_within_summation_order(r.read_linear(), one_shot, "xu, 2 lights a step, 3 bands");
    // the finished progressive frame counts as shaded: an exposure edit after it runs the display pass alone
    RenderSettings brighter = state_.settings;
    brighter.exposure = 0.5f;
    EXPECT_FALSE(r.render(state_.camera, brighter).shading_ran);

    // bands of any heights, changed between slices: the same image within summation order
    edit_and_undo();
    steps = r.begin_refinement(state_.camera, state_.settings, o);
    int height = state_.settings.height;
    EXPECT_THROW(r.set_refinement_band_starts({0, 6, height}), std::invalid_argument) << "not a multiple of 4";
    EXPECT_THROW(r.set_refinement_band_starts({0, 8, 8, height}), std::invalid_argument) << "not ascending";
    EXPECT_THROW(r.set_refinement_band_starts({0, 8}), std::invalid_argument) << "short of the height";
    r.set_refinement_band_starts({0, 4, 20, height});
    r.refine();
    EXPECT_EQ(r.refinement().bands, 3);
    int width = state_.settings.width;
    EXPECT_EQ(r.refinement().band_list,
              (std::vector<RefinementBand>{{0, 4, 0, width}, {4, 20, 0, width}, {20, height, 0, width}}));
    r.refine(2); // the first slice done
    r.set_refinement_band_starts({0, height});
    r.refine();
    EXPECT_EQ(r.refinement().bands, 1);
    EXPECT_EQ(r.refinement().steps_done, 2) << "the next slice's step, counted in its bands";
    while (r.refinement().active) r.refine();
    expect_within_summation_order(r.read_linear(), one_shot, "xu, bands of 4, 16 and the rest, then one");

    // dense rows cut by columns (the editor's planner does so where one band of rows would exceed a UI
    // frame): rows 0-3 whole, rows 4-23 in three columns, the rest whole; the same image
    edit_and_undo();
    r.begin_refinement(state_.camera, state_.settings, o);
    EXPECT_THROW(r.set_refinement_band_list({{0, 4, 0, width}, {4, height, 8, width}}), std::invalid_argument)
        << "columns 0-7 of rows 4.. left out";
    EXPECT_THROW(r.set_refinement_band_list({{0, height, 0, width / 2}, {0, height, width / 2 - 4, width}}),
                 std::invalid_argument)
        << "columns shaded twice";
    int third = width / 3;
    std::vector<RefinementBand> cut{{0, 4, 0, width},
                                    {4, 24, 0, third},
                                    {4, 24, third, 2 * third},
                                    {4, 24, 2 * third, width},
                                    {24, height, 0, width}};
    r.set_refinement_band_list(cut);
    r.refine();
    EXPECT_EQ(r.refinement().bands, 5);
    EXPECT_EQ(r.refinement().band_list, cut);
    while (r.refinement().active) r.refine();
    expect_within_summation_order(r.read_linear(), one_shot, "xu, rows 4-23 cut into three columns");

    // the work per row: the pixels' shades (distinct front strands, at most max_shades), nothing where no
    // hair is, and the sum no more than samples x pixels
    edit_and_undo();
    r.begin_refinement(state_.camera, state_.settings, o);
    std::vector<uint32_t> rows = r.refinement_row_shades();
    ASSERT_EQ(rows.size(), size_t(height));
    uint64_t total = 0;
    int empty_rows = 0;
    for (uint32_t n : rows) total += n, empty_rows += n == 0 ? 1 : 0;
    int shades = std::clamp(state_.settings.max_shades, 1, state_.settings.samples);
    EXPECT_GT(total, 0u);
    EXPECT_LE(total, uint64_t(shades) * uint64_t(state_.settings.width) * uint64_t(height));
    EXPECT_GT(empty_rows, 0) << "the hair does not fill the frame's height";
    // the same shades per unit of 4 rows and column: each unit's columns sum to its rows
    const RowWork& work = r.refinement_row_work();
    ASSERT_EQ(work.width, width);
    ASSERT_EQ(work.unit_columns.size(), size_t((height + 3) / 4) * size_t(width));
    for (int u = 0; u * 4 < height; ++u) {
        uint64_t by_rows = 0, by_columns = 0;
        for (int y = 4 * u; y < std::min(height, 4 * u + 4); ++y) by_rows += rows[size_t(y)];
        for (int x = 0; x < width; ++x) by_columns += work.unit_columns[size_t(u) * size_t(width) + size_t(x)];
        EXPECT_EQ(by_rows, by_columns) << "unit " << u;
    }
    // the hair's rows from the linear image: a row with hair in it has shades
    std::vector<std::array<int, 4>> rects = r.refinement_band_rects(0, height);
    long long rect_area = 0;
    for (const auto& q : rects) rect_area += (long long)q[2] * q[3];
    RenderSettings no_background = state_.settings;
    no_background.background = false;
    r.render(state_.camera, no_background);
    Image hair_only = r.read_linear();
    // and a step shades only rectangles around the hair: none of it lies outside them, and they leave out
    // part of the image
    int outside = 0, inside = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < hair_only.width; ++x)
            if (hair_only.at(x, height - 1 - y, 0) > 0.0f) {
                bool in = false;
                for (const auto& q : rects) in = in || (x >= q[0] && x < q[0] + q[2] && y >= q[1] && y < q[1] + q[3]);
                (in ? inside : outside) += 1;
            }
    EXPECT_GT(inside, 0);
    EXPECT_EQ(outside, 0) << "hair outside the rectangles a refinement step shades";
    EXPECT_LT(rect_area, (long long)hair_only.width * height) << "the rectangles cover the whole image";
    for (int y = 0; y < height; ++y) {
        bool hair = false;
        for (int x = 0; x < hair_only.width; ++x) hair = hair || hair_only.at(x, height - 1 - y, 0) > 0.0f;
        if (hair) {
            EXPECT_GT(rows[size_t(y)], 0u) << "row " << y << " (bottom-up) shows hair";
        }
    }

    // the reference: directions
    auto radiance = [&](const glm::vec3& w) { return srbf_radiance(state_.lights, w); };
    std::vector<EnvDirection> dirs = cube_directions(radiance, 384);
    sort_by_power(dirs);
    r.set_reference_directions(dirs);
    RenderSettings ref = state_.settings;
    ref.method = ShadingMethod::Reference;
    ref.reference_chunk = 96;
    ref.pass_items = 0; // the loop budget's, then at most reference_chunk
    r.render(state_.camera, ref);
    Image reference = r.read_linear();
    o.items_per_step = 40, o.bands = 2;
    edit_and_undo();
    steps = r.begin_refinement(state_.camera, ref, o);
    EXPECT_FALSE(r.refinement().lights);
    EXPECT_EQ(r.refinement().item_count, 384);
    EXPECT_EQ(steps, 10 * 2);
    while (r.refinement().active) r.refine(3);
    expect_within_summation_order(r.read_linear(), reference, "reference, 40 directions a step, 2 bands");

    // an upload during a refinement ends it
    edit_and_undo();
    r.begin_refinement(state_.camera, state_.settings, o);
    r.refine();
    r.set_params(state_.params); // the same values: nothing changed, the refinement goes on
    EXPECT_TRUE(r.refinement().active);
    r.set_params(other);
    EXPECT_FALSE(r.refinement().active);
}

TEST_F(FrameReuse, TheTableBuiltInPartsEqualsTheTableBuiltAtOnce) {
    State table = state_;
    table.settings.method = ShadingMethod::Table;
    const XuVariant v = table.settings.xu_variant;
    const XuVariant other_variant = v == XuVariant::Improved ? XuVariant::Seed : XuVariant::Improved;
    Image at_once = fresh_frame(table).first;

    HairRenderer r;
    r.set_hair(hair_);
    upload(r, table);
    EXPECT_TRUE(r.table_stale(v));
    int total = HairRenderer::table_build_rows(), parts = 0;
    ASSERT_GT(total, 8);
    // a parameter edit in the middle starts the build again, for the new values
    EXPECT_FALSE(r.build_table_some(v, 5));
    EXPECT_EQ(r.table_build_rows_done(), 5);
    FiberParams other = table.params;
    other.eta = 1.7f;
    r.set_params(other);
    EXPECT_EQ(r.table_build_rows_done(), 0);
    EXPECT_TRUE(r.table_stale(v));
    r.set_params(table.params);
    // and so does a variant edit (the table is built from the other closed form)
    EXPECT_FALSE(r.build_table_some(other_variant, 3));
    EXPECT_EQ(r.table_build_rows_done(), 3);
    EXPECT_FALSE(r.build_table_some(v, 7));
    EXPECT_EQ(r.table_build_rows_done(), 7) << "the other variant's 3 rows are not kept";
    parts = 1;
    while (!r.build_table_some(v, 7)) {
        ++parts;
        ASSERT_LT(parts, total) << "the build ends";
    }
    EXPECT_EQ(parts, (total + 6) / 7 + 2) << "parts of 7 rows, then three lobes read back, the last returning true";
    EXPECT_FALSE(r.table_stale(v));
    EXPECT_TRUE(r.table_stale(other_variant)) << "built for one variant, stale for the other";
    EXPECT_TRUE(r.build_table_some(v, 1)) << "built: nothing to do";
    r.render(table.camera, table.settings);
    expect_same_pixels(r.read_linear(), at_once, "the table built in parts of 7 rows");
}

TEST_F(FrameReuse, TheVisibilityPassInPartsEqualsTheOneShotPass) {
    // with the head, drawn after the last part
    std::optional<Ellipsoid> scalp = procedural_scalp(ProceduralHair{});
    ASSERT_TRUE(scalp.has_value());
    HeadMesh head = ellipsoid_mesh(*scalp, 24, 12);
    HairRenderer fresh;
    fresh.set_hair(hair_);
    fresh.set_head(head);
    upload(fresh, state_);
    fresh.render(state_.camera, state_.settings);
    Image one_shot = fresh.read_linear();
    HairRenderer r;
    r.set_hair(hair_);
    r.set_head(head);
    upload(r, state_);
    size_t segments = hair_.segment_count(), parts = 1;
    ASSERT_GT(segments, 1000u);
    while (!r.draw_visibility_some(state_.camera, state_.settings, 1000)) {
        ++parts;
        EXPECT_EQ(r.visibility_segments_done(), std::min(segments, 1000 * (parts - 1)));
        ASSERT_LE(parts, segments) << "the pass ends";
    }
    EXPECT_EQ(parts, (segments + 999) / 1000);
    EXPECT_EQ(r.visibility_runs(), 1u);
    EXPECT_TRUE(r.draw_visibility_some(state_.camera, state_.settings, 1000)) << "kept: done at once";
    FrameStats stats = r.render(state_.camera, state_.settings);
    EXPECT_FALSE(stats.visibility_ran) << "the frame found the visibility drawn in parts";
    expect_same_pixels(r.read_linear(), one_shot, "the visibility pass in parts of 1,000 segments");

    // a frame of another view in between starts the parts again
    Camera turned = state_.camera;
    turned.yaw_deg += 15.0f;
    EXPECT_FALSE(r.draw_visibility_some(turned, state_.settings, 1000));
    r.render(state_.camera, state_.settings);
    EXPECT_FALSE(r.draw_visibility_some(turned, state_.settings, 1000));
    EXPECT_EQ(r.visibility_segments_done(), 1000u) << "begun again";
}

// The editor counts the rows' work of a visibility drawn in parts in parts too (30-40 ms at once at 890x800 on
// llvmpipe): the same count as begin_refinement's at once.
TEST_F(FrameReuse, TheRowsWorkCountedInPartsEqualsTheCountAtOnce) {
    Camera turned = state_.camera;
    turned.yaw_deg += 10.0f;
    HairRenderer parts, at_once;
    for (HairRenderer* r : {&parts, &at_once}) {
        r->set_hair(hair_);
        upload(*r, state_);
        r->render(state_.camera, state_.settings);
    }
    while (!parts.draw_visibility_some(turned, state_.settings, size_t(1) << 30)) {}
    const int height = state_.settings.height, rows = 7;
    int calls = 1;
    while (!parts.count_row_work_some(state_.settings, rows)) {
        ++calls;
        EXPECT_EQ(parts.row_work_rows_counted(), std::min(height, rows * (calls - 1)));
        ASSERT_LE(calls, height) << "the count ends";
    }
    EXPECT_EQ(calls, (height + rows - 1) / rows);
    EXPECT_EQ(parts.row_work_rows_counted(), height);
    EXPECT_TRUE(parts.count_row_work_some(state_.settings, rows)) << "counted: done at once";
    size_t visibility = parts.visibility_runs();
    at_once.begin_refinement(turned, state_.settings);
    parts.begin_refinement(turned, state_.settings);
    EXPECT_EQ(parts.visibility_runs(), visibility) << "the visibility drawn in parts is kept";
    const RowWork &a = parts.refinement_row_work(), &b = at_once.refinement_row_work();
    ASSERT_TRUE(a.complete());
    ASSERT_TRUE(b.complete());
    EXPECT_EQ(a.shades, b.shades);
    EXPECT_EQ(a.x_begin, b.x_begin);
    EXPECT_EQ(a.x_end, b.x_end);
    EXPECT_EQ(a.unit_columns, b.unit_columns);
    uint64_t total = 0;
    for (uint32_t n : a.shades) total += n;
    EXPECT_GT(total, 0u) << "the turned view has hair";
}

} // namespace
} // namespace hairshade
