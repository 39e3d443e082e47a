// Editor: the viewport's progressive frame: a coarse first frame, then steps of one UI frame each, for the
// shaded views, the reference and the error view.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "editor.h"
#include "false_colour.h"
#include "input_error.h"
#include "render/passes/row_work_pass.h"

namespace hairshade {

namespace {

// the coarse first frame's shading, so that with the window's draw it is one UI frame
constexpr double kPreviewBudgetMs = 25.0;
constexpr double kPreviewPixels = 16000.0;
// a slice over the whole image, at most (when it can): fewer slices, fewer display passes
constexpr double kFirstSliceMs = 6000.0;

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// Lights, or the reference's directions (the methods other than the reference slice lights).
bool slices_lights(const RenderSettings& s) { return s.method != ShadingMethod::Reference; }

} // namespace

Editor::Stage Editor::stage_of(StageKind kind, const RenderSettings& s, bool coarse, int max_steps) {
    Stage st;
    st.kind = kind, st.settings = s, st.coarse = coarse, st.max_steps = max_steps;
    return st;
}

int Editor::viewport_pixels_w(float scale) const {
    return std::max(1, int(std::lround(float(viewport_.width) * scale)));
}
int Editor::viewport_pixels_h(float scale) const {
    return std::max(1, int(std::lround(float(viewport_.height) * scale)));
}

// The one-shot frame's slices of the lights (the reference: directions), so that the refined frame is
// render()'s bit for bit, unless a slice over the image would take longer than kFirstSliceMs (then fewer
// items a slice: the same image within float summation order). The bands follow from the measured cost
// (plan_next_slice).
RefinementOptions Editor::options_for(const RenderSettings& s, int total_items) const {
    RefinementOptions o;
    int shades = std::clamp(s.max_shades, 1, std::max(1, s.samples));
    int chunk =
        s.pass_items > 0 ? s.pass_items : loop_budget_items(s.method, s.quadrature_intervals, shades, s.shadows);
    if (!slices_lights(s)) chunk = std::min(chunk, std::max(1, s.reference_chunk));
    chunk = std::clamp(chunk, 1, std::max(1, total_items));
    double slice_ms = band_planner_.predict_slice(chunk);
    o.items_per_step = 0;           // render()'s
    if (slice_ms > kFirstSliceMs) { // smaller slices: the first refined image comes sooner
        o.items_per_step = std::max(1, int(double(chunk) * kFirstSliceMs / slice_ms));
    }
    return o;
}

void Editor::plan_stages() {
    resolve_framing();
    std::optional<std::chrono::steady_clock::time_point> edit = edit_pending_;
    edit_pending_.reset();
    if (edit && !unrefined_edit_) unrefined_edit_ = edit;
    edit_in_frame_ = edit;
    stages_.clear();
    counting_rows_ = false;
    stage_begun_ = false;
    ui_frame_max_ms_ = 0.0, ui_frame_after_first_max_ms_ = 0.0;
    refine_ui_frames_ = 0;
    table_parts_ = 0;
    int w = viewport_pixels_w(viewport_scale_), h = viewport_pixels_h(viewport_scale_);
    // the first frame: about kPreviewPixels pixels, a fixed size (another size would need its own
    // visibility pass, which costs more than the shading it saves)
    int divisor = std::max(1, int(std::ceil(std::sqrt(double(w) * double(h) / kPreviewPixels))));
    int pw = std::max(1, w / divisor), ph = std::max(1, h / divisor);
    bool error_view_now = view_ == DebugView::Error && !preview_; // a drag previews xu's shaded frame
    apply_appearance_to_renderer();
    if (settings_.method == ShadingMethod::Reference || error_view_now) ensure_reference_directions();

    if (error_view_now) {
        RenderSettings xu = frame_settings(w, h), reference = xu;
        xu.method = error_view_method(xu.method), xu.background = false;
        reference.method = ShadingMethod::Reference, reference.background = false;
        bool cached =
            error_reference_version_ == image_version_ && error_reference_.width == w && error_reference_.height == h;
        if (!cached && (pw < w || ph < h)) { // a coarse error view first
            RenderSettings cx = xu, cr = reference;
            cx.width = cr.width = pw, cx.height = cr.height = ph;
            stages_.push_back(stage_of(StageKind::ErrorXu, cx, true));
            stages_.push_back(stage_of(StageKind::ErrorReference, cr, true));
        }
        stages_.push_back(stage_of(StageKind::ErrorXu, xu, false));
        if (!cached) stages_.push_back(stage_of(StageKind::ErrorReference, reference, false));
        return;
    }
    RenderSettings full = frame_settings(w, h), coarse = full;
    coarse.width = pw, coarse.height = ph, coarse.max_shades = 1;
    // a subset of the strands, widened (the level of detail at 1 px): the visibility pass is bound by the
    // segments, not the pixels (about 230 ms for 270,000 at any size on llvmpipe), and a camera edit needs one
    coarse.lod_min_width_px = std::max(coarse.lod_min_width_px, 1.0f);
    if (!preview_ && renderer_.only_display(camera_, full)) { // exposure, tone curve: the display pass alone
        stages_.push_back(stage_of(StageKind::Frame, full, false));
        return;
    }
    // method table after a parameter edit: xu's first frame while the table is built in parts
    bool table_build = full.method == ShadingMethod::Table && renderer_.table_stale(full.xu_variant);
    if (table_build) coarse.method = ShadingMethod::Xu;
    if (pw < w || ph < h || preview_ || table_build) stages_.push_back(stage_of(StageKind::Preview, coarse, true, 1));
    if (!preview_ && table_build) stages_.push_back(stage_of(StageKind::TableBuild, full, false));
    if (!preview_) stages_.push_back(stage_of(StageKind::Visibility, full, false));
    if (!preview_) stages_.push_back(stage_of(StageKind::Frame, full, false));
}

void Editor::begin_stage(Stage& st) {
    RenderSettings& s = st.settings;
    int total = int(slices_lights(s) ? renderer_.light_count() : renderer_.direction_count());
    auto t0 = std::chrono::steady_clock::now();
    // begun once for the visibility and its work per row, again (the visibility kept) when the cost as
    // measured asks for other slices
    RefinementOptions first;
    first.items_per_step = st.kind == StageKind::Preview ? 1 : 0;
    renderer_.begin_refinement(camera_, s, forced_options_ && st.kind != StageKind::Preview ? *forced_options_ : first);
    const RowWork& work = renderer_.refinement_row_work();
    band_planner_.begin(int(s.method), s.width, work.shades, work.unit_columns);
    if (st.kind == StageKind::Preview) {
        // as many of the brightest lights as the budget allows, over one band
        double one = std::max(band_planner_.predict_slice(1), 1e-6);
        double budget = std::max(kPreviewBudgetMs - band_planner_.overhead_ms(), one);
        st.options.items_per_step = std::clamp(int(budget / one), 1, std::max(1, total));
        st.options.bands = 1;
    } else {
        st.options = forced_options_ ? *forced_options_ : options_for(s, total);
    }
    const RefinementState& rs = renderer_.refinement();
    int wanted = st.options.items_per_step > 0 ? std::min(st.options.items_per_step, rs.item_count) : 0;
    bool again = rs.active && wanted > 0 && wanted != rs.items_per_step;
    if (again && !(forced_options_ && st.kind != StageKind::Preview))
        renderer_.begin_refinement(camera_, s, st.options);
    if (st.kind != StageKind::Preview && !forced_options_) plan_next_slice(st);
    if (std::getenv("HAIRSHADE_EDIT_STEPS"))
        std::fprintf(stderr, "begin: stage %d %dx%d, %d items a step, %d bands: %.1f ms (%.2g ms a shade)\n",
                     int(st.kind), s.width, s.height, renderer_.refinement().items_per_step,
                     int(renderer_.pending_band_list().size()), ms_since(t0), band_planner_.ms_per_shade());
    stage_begun_ = true;
    stage_steps_ = 0;
}

void Editor::show_display(bool preview, int width, int height) {
    auto t0 = std::chrono::steady_clock::now();
    texture_.copy_from(renderer_.display_framebuffer(), renderer_.frame_width(), renderer_.frame_height());
    if (std::getenv("HAIRSHADE_EDIT_STEPS"))
        std::fprintf(stderr, "shown %dx%d: %.1f ms\n", width, height, ms_since(t0));
    report_.width = width, report_.height = height;
    report_.preview = preview;
}

void Editor::finish_stage() {
    Stage st = stages_.front();
    stages_.pop_front();
    stage_begun_ = false;
    if (st.kind == StageKind::ErrorXu) {
        error_xu_ = renderer_.read_linear();
        report_.stats = renderer_.refinement_stats();
        if (!stages_.empty() && stages_.front().kind == StageKind::ErrorReference) return;
        // the reference kept from before
        ErrorView ev = error_view(error_xu_, error_reference_, error_full_scale_);
        texture_.upload(ev.colours);
        report_.width = st.settings.width, report_.height = st.settings.height, report_.preview = false;
        error_l1_ = ev.hair_l1, error_worst_ = ev.worst;
    } else if (st.kind == StageKind::ErrorReference) {
        Image reference = renderer_.read_linear();
        ErrorView ev = error_view(error_xu_, reference, error_full_scale_);
        texture_.upload(ev.colours);
        report_.width = st.settings.width, report_.height = st.settings.height, report_.preview = st.coarse;
        error_l1_ = ev.hair_l1, error_worst_ = ev.worst;
        if (!st.coarse) {
            error_reference_ = std::move(reference);
            error_reference_version_ = image_version_;
        }
        if (st.coarse && edit_in_frame_) first_frame_pending_ = true;
    } else {
        report_.stats = renderer_.refinement_stats();
    }
    if (stages_.empty() && !report_.preview) refined_pending_ = true;
}

// A part of method table's convolution table, sized by the measured cost of a row.
bool Editor::run_table_build_step() {
    auto t0 = std::chrono::steady_clock::now();
    int rows = std::max(1, int(kBandBudgetMs / std::max(table_ms_per_row_, 1e-3)));
    int before = renderer_.table_build_rows_done();
    bool built = renderer_.build_table_some(stages_.front().settings.xu_variant, rows);
    ++table_parts_;
    double ms = ms_since(t0);
    int drawn = built ? HairRenderer::table_build_rows() - before : renderer_.table_build_rows_done() - before;
    if (!built && drawn > 0) table_ms_per_row_ = 0.5 * table_ms_per_row_ + 0.5 * ms / double(drawn);
    if (std::getenv("HAIRSHADE_EDIT_STEPS"))
        std::fprintf(stderr, "table build: %d rows: %.1f ms%s\n", drawn, ms, built ? " (built)" : "");
    if (built) {
        stages_.pop_front();
        stage_begun_ = false;
    }
    return false;
}

// A part of the frame's visibility pass, sized by the measured cost of a segment; once drawn, a part of the
// count of its rows' work (which the frame's first step would otherwise take at once: 30-40 ms at 890x800 on
// llvmpipe), sized by the measured cost of a row.
bool Editor::run_visibility_step(const Stage& st) {
    auto t0 = std::chrono::steady_clock::now();
    if (counting_rows_) {
        int rows = std::max(BandPlanner::kUnitRows, int(kBandBudgetMs / std::max(row_count_ms_per_row_, 1e-4)));
        int before = renderer_.row_work_rows_counted();
        bool counted = renderer_.count_row_work_some(st.settings, rows);
        double ms = ms_since(t0);
        int drawn = renderer_.row_work_rows_counted() - before;
        if (drawn >= 16) row_count_ms_per_row_ = 0.5 * row_count_ms_per_row_ + 0.5 * ms / double(drawn);
        if (std::getenv("HAIRSHADE_EDIT_STEPS"))
            std::fprintf(stderr, "rows' work: %d rows: %.1f ms%s\n", drawn, ms, counted ? " (counted)" : "");
        if (counted) {
            counting_rows_ = false;
            stages_.pop_front();
            stage_begun_ = false;
        }
        return false;
    }
    size_t segments = size_t(std::max(1000.0, kBandBudgetMs / std::max(visibility_ms_per_segment_, 1e-6)));
    size_t before = renderer_.visibility_segments_done();
    bool done = renderer_.draw_visibility_some(camera_, st.settings, segments);
    double ms = ms_since(t0);
    size_t drawn = done ? 0 : renderer_.visibility_segments_done() - before; // at once done: kept, or all drawn
    if (drawn >= 1000) visibility_ms_per_segment_ = 0.5 * visibility_ms_per_segment_ + 0.5 * ms / double(drawn);
    if (std::getenv("HAIRSHADE_EDIT_STEPS") && (drawn > 0 || ms > 1.0))
        std::fprintf(stderr, "visibility: %zu segments: %.1f ms%s\n", drawn, ms, done ? " (complete)" : "");
    // drawn: its rows counted from the next step on (at once when that costs nothing: nothing was drawn)
    if (done) counting_rows_ = true;
    if (done && ms < 1.0) return run_visibility_step(st);
    return false;
}

// One step of the first stage. True when the first frame of an edit is ready: the caller swaps it at once.
bool Editor::run_stage_step() {
    Stage& st = stages_.front();
    if (st.kind == StageKind::TableBuild) return run_table_build_step();
    if (st.kind == StageKind::Visibility) return run_visibility_step(st);
    if (!stage_begun_) begin_stage(st);
    const RefinementState& rs = renderer_.refinement();
    double predicted = next_step_ms();
    auto t0 = std::chrono::steady_clock::now();
    bool shown = renderer_.refine(1);
    double step_ms = ms_since(t0);
    // the step just done (the renderer took the planned bands at the slice's start)
    int done = std::max(0, rs.steps_done - 1), bands = std::max(1, rs.bands);
    int band = done % bands, slice_first = (done / bands) * rs.items_per_step;
    int items = std::max(0, std::min(rs.items_per_step, rs.item_count - slice_first));
    RefinementBand area =
        size_t(band) < rs.band_list.size() ? rs.band_list[size_t(band)] : band_planner_.whole(0, st.settings.height);
    // a slice's last step ends with the display pass, timed apart: the bands' cost without it
    band_planner_.learn(area, items, shown ? std::max(0.0, step_ms - rs.display_ms) : step_ms);
    if (shown)
        display_ms_per_pixel_ = rs.display_ms / std::max(1.0, double(st.settings.width) * double(st.settings.height));
    if (std::getenv("HAIRSHADE_EDIT_STEPS"))
        std::fprintf(stderr, "step: stage %d %dx%d, %d items x rows %d-%d columns %d-%d: %.1f ms (predicted %.1f)%s\n",
                     int(st.kind), st.settings.width, st.settings.height, items, area.row_begin, area.row_end,
                     area.x_begin, area.x_end, step_ms, predicted, shown ? " (shown)" : "");
    ++stage_steps_;
    bool last = !rs.active || (st.max_steps > 0 && stage_steps_ >= st.max_steps);
    if (!last && st.kind != StageKind::Preview && !forced_options_ && rs.steps_done % bands == 0)
        plan_next_slice(st); // bands for the cost as measured now
    bool shows = st.kind == StageKind::Preview || st.kind == StageKind::Frame;
    if (shown && shows) {
        show_display(st.kind == StageKind::Preview, st.settings.width, st.settings.height);
        report_.stats = renderer_.refinement_stats();
        if (st.kind == StageKind::Preview && edit_in_frame_) first_frame_pending_ = true;
        if (st.kind == StageKind::Frame && !report_.preview) error_l1_ = -1.0;
    }
    if (last) {
        if (st.kind == StageKind::Frame && !shown) show_display(false, st.settings.width, st.settings.height);
        if (st.kind == StageKind::Frame && edit_in_frame_) first_frame_pending_ = true; // no preview came first
        finish_stage();
    }
    return first_frame_pending_;
}

void Editor::plan_next_slice(const Stage& st) {
    const RefinementState& rs = renderer_.refinement();
    if (!rs.active || band_planner_.height() != st.settings.height) return;
    int slice_first = (rs.steps_done / std::max(1, rs.bands)) * rs.items_per_step;
    int items = std::max(1, std::min(rs.items_per_step, rs.item_count - slice_first));
    // bands of kBandBudgetMs; a unit of dense rows over a whole step's budget is cut by columns (a UI frame
    // is a step and the window's draw, about 14 ms on llvmpipe)
    renderer_.set_refinement_band_list(band_planner_.plan(items, kBandBudgetMs, kStepBudgetMs));
}

bool Editor::next_step_shows() const {
    if (stages_.empty() || !stage_begun_) return false;
    StageKind kind = stages_.front().kind;
    if (kind != StageKind::Preview && kind != StageKind::Frame) return false;
    const RefinementState& rs = renderer_.refinement();
    if (!rs.active) return false;
    int bands = std::max(1, rs.bands);
    return rs.steps_done % bands == bands - 1;
}

double Editor::next_step_ms() const {
    if (stages_.empty()) return 0.0;
    if (stages_.front().kind == StageKind::TableBuild || stages_.front().kind == StageKind::Visibility)
        return kBandBudgetMs;
    if (!stage_begun_) return 0.0;
    const RefinementState& rs = renderer_.refinement();
    if (!rs.active) return 0.0;
    int bands = std::max(1, rs.bands), band = rs.steps_done % bands;
    int slice_first = (rs.steps_done / bands) * rs.items_per_step;
    int items = std::max(0, std::min(rs.items_per_step, rs.item_count - slice_first));
    const std::vector<RefinementBand>& list =
        band == 0 && !renderer_.pending_band_list().empty() ? renderer_.pending_band_list() : rs.band_list;
    if (size_t(band) >= list.size()) return 0.0;
    // a slice's last band ends with the display pass
    const RenderSettings& s = stages_.front().settings;
    double display = size_t(band) + 1 == list.size() ? display_ms_per_pixel_ * double(s.width) * double(s.height) : 0.0;
    return band_planner_.predict(list[size_t(band)], items) + display;
}

bool Editor::cancel_refinement() {
    if (stages_.empty()) return false;
    bool slow = view_ == DebugView::Error || settings_.method == ShadingMethod::Reference;
    stages_.clear();
    counting_rows_ = false;
    stage_begun_ = false;
    unrefined_edit_.reset();
    if (slow) {
        note("render cancelled: back to xu");
        if (view_ == DebugView::Error) set_view(DebugView::Shaded);
        set_method(ShadingMethod::Xu);
    } else {
        note("refinement stopped: the frame shows the lights shaded so far");
    }
    return true;
}

RefinementLine Editor::refinement_line() const {
    RefinementLine l;
    if (stages_.empty()) return l;
    const Stage& st = stages_.front();
    l.refining = true;
    l.coarse = st.coarse;
    bool lights = slices_lights(st.settings);
    const RefinementState& rs = renderer_.refinement();
    l.total = int(lights ? renderer_.light_count() : renderer_.direction_count());
    l.done = stage_begun_ ? rs.items_done : 0;
    std::string items = lights ? "lights" : "directions";
    if (st.kind == StageKind::Visibility && counting_rows_) {
        l.what = "visibility: rows counted";
        l.total = st.settings.height;
        l.done = renderer_.row_work_rows_counted();
        return l;
    }
    if (st.kind == StageKind::Visibility) {
        l.what = "visibility: segments";
        l.total = int(scene_.hair.segment_count());
        l.done = int(renderer_.visibility_segments_done());
        return l;
    }
    if (st.kind == StageKind::TableBuild) {
        l.what = "building the table: rows";
        l.total = HairRenderer::table_build_rows();
        l.done = renderer_.table_build_rows_done();
        return l;
    }
    if (st.kind == StageKind::ErrorXu)
        l.what = std::string("error view: ") + method_name(st.settings.method) + " " + items;
    else if (st.kind == StageKind::ErrorReference)
        l.what = "error view: reference " + items;
    else
        l.what = items;
    return l;
}

void Editor::ui_frame_took(double ms) {
    if (stages_.empty() && !refined_pending_) return;
    ui_frame_max_ms_ = std::max(ui_frame_max_ms_, ms);
    bool shows_first_frame = first_frame_pending_ && edit_in_frame_; // frame_shown() follows in this frame
    if (!shows_first_frame) ui_frame_after_first_max_ms_ = std::max(ui_frame_after_first_max_ms_, ms);
    ++refine_ui_frames_;
}

void Editor::force_refinement(const std::optional<RefinementOptions>& options, int steps_per_frame) {
    if (options && (options->items_per_step < 0 || options->bands < 1))
        throw InputError("a refinement needs items_per_step >= 0 and bands >= 1");
    if (steps_per_frame < 0) throw InputError("steps a frame must not be negative");
    forced_options_ = options;
    steps_per_frame_ = steps_per_frame;
}

} // namespace hairshade
