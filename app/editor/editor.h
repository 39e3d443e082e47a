// The editor's document and its actions: scene, appearance with undo, camera, lights and shadows computed
// in the background, painting, presets, screenshots, and the viewport's render. No windowing or ImGui here:
// the loop (editor_loop.cpp) feeds it input and shows what it renders; the panel and scripts call its actions.
#pragma once
#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "appearance.h"
#include "background_job.h"
#include "band_planner.h"
#include "brush.h"
#include "image_texture.h"
#include "hair/melanin.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"
#include "scene/scene.h"
#include "undo_history.h"

namespace hairshade {

// What the viewport shows: the shaded hair, one lobe alone, the self-shadowing transmittance, or xu's
// per-pixel relative difference from the reference in false colour.
enum class DebugView { Shaded, LobeR, LobeTT, LobeTRT, Transmittance, Error, MultipleScattering };
// "shaded", "R", "TT", "TRT", "transmittance", "error", "multiple scattering" (the dual-scattering term alone)
const char* debug_view_name(DebugView v);
DebugView parse_debug_view(const std::string& name); // InputError for anything else

// Thrown by a ProgressFn to stop a long render (the reference); the editor keeps its last image.
struct RenderCancelled : std::runtime_error {
    RenderCancelled() : std::runtime_error("render cancelled") {}
};
// Called during a long render with what runs and its fraction done; may throw RenderCancelled.

// Where the viewport is in the window, in window pixels (y down).
struct ViewportRect {
    int x = 0, y = 0, width = 1, height = 1;
};

struct FrameReport {
    FrameStats stats;
    int width = 0, height = 0; // the frame's pixels
    bool preview = false;      // the coarse first frame only (a camera or slider drag shows no more)
    // What the user waits for, from the edit to the swap (< 0: none measured yet): the first frame an edit
    // shows (the coarse preview), and the refined frame (from the earliest edit not refined before it).
    double first_frame_ms = -1.0;
    double refined_ms = -1.0;
    double ui_frame_max_ms = 0.0; // the longest UI frame (loop iteration) of the last refinement
    // the same without the frame that showed the edit's first frame (which first_frame_ms times): the frames
    // while the image refines
    double ui_frame_after_first_max_ms = 0.0;
    int refine_frames = 0; // the UI frames (panel drawn, input taken) it took
    int table_parts = 0;   // the parts its convolution table was built in (method table; 0: not rebuilt)
    double frame_ms() const { return stats.gpu_timed ? stats.gpu_ms : stats.wall_ms; }
};

// Where the viewport's progressive frame is (the status line's `lights 24/40`).
struct RefinementLine {
    bool refining = false;
    std::string what; // "lights", "directions", "error view: xu lights", "error view: reference directions"
    int done = 0, total = 0;
    bool coarse = false; // a coarse stage (the error view's first)
};

class Editor {
public:
    // Builds the scene (fitting its lights through the cache, progress on stderr) and uploads it. Needs a
    // current GL 4.3 context. Throws InputError for a bad scene.
    Editor(nlohmann::json scene_json, std::string base_dir, float viewport_scale);
    ~Editor();

    // ---- the appearance (undoable)
    const Appearance& appearance() const { return live_; }
    // A live change (a slider being dragged): shown in the next frame; one undo step once committed.
    void edit_appearance(const Appearance& a);
    // Makes the live change one undo step (a widget released, a stroke ended, a script action done).
    void commit_edit();
    bool undo();
    bool redo();
    size_t undo_count() const { return history_.undo_count(); }
    size_t redo_count() const { return history_.redo_count(); }
    // Sets sigma_a to the melanin's plus a dye's absorption (a live edit).
    void set_melanin(const Melanin& m, const glm::vec3& dye = glm::vec3(0.0f));

    // "eta=1.6", "sigma_a=0.3,0.5,1.2", or a scene key as `render --set` takes it ("render.samples=1",
    // "camera.yaw_deg=30", "lights.count=8", "shadows.enabled=true", "hair.procedural.style=curly").
    // Nothing changes when it throws InputError.
    void set(const std::string& assignment);

    // ---- view
    const Camera& camera() const { return camera_; }
    void orbit(float yaw_deg, float pitch_deg);
    void zoom(float factor);
    void pan(float dx_px, float dy_px); // window pixels
    void frame_hair();                  // at the next frame, for the viewport's aspect then
    DebugView view() const { return view_; }
    void set_view(DebugView v); // the transmittance view turns shadowing on
    // The settings the panel edits in place (method, samples, shades, m, tone curve, background, width,
    // reference directions); call settings_changed() after. Size, exposure, gains, shadows are the editor's.
    RenderSettings& settings() { return settings_; }
    void settings_changed();
    void set_method(ShadingMethod m);
    void set_viewport(const ViewportRect& r);
    const ViewportRect& viewport() const { return viewport_; }
    float viewport_scale() const { return viewport_scale_; }
    void set_viewport_scale(float s); // 0.05 .. 1
    void set_preview(bool on);        // half the viewport scale (while the camera or a slider is dragged)
    float error_full_scale() const { return error_full_scale_; }
    // The method the error view compares with the reference: the current one, xu when that is the reference.
    static ShadingMethod error_view_method(ShadingMethod m) {
        return m == ShadingMethod::Reference ? ShadingMethod::Xu : m;
    }
    void set_error_full_scale(float s); // top of the error view's colour ramp (relative difference), 0.001 .. 10

    // ---- lights, environment, hair, shadows
    int light_count() const { return int(scene_.lights.size()); }
    bool lights_adjustable() const;  // a map or the studio preset (not a fixed list)
    void request_light_count(int n); // refit in the background (a preset: at once)
    std::string environment_path() const;
    void set_environment_map(const std::string& path); // loaded and fitted in the background
    float environment_rotation() const { return rotation_deg_; }
    void set_environment_rotation(float deg);   // the lights turn with the map at once: no refit
    void load_hair(const nlohmann::json& hair); // a scene's "hair" object; new strands clear the undo history
    const std::string& hair_description() const { return scene_.hair_description; }
    nlohmann::json hair_json() const { return json_.value("hair", nlohmann::json::object()); }
    // The scene's render.error_budget (0: none): the window applies it once the scene is open (EditorWindow).
    float error_budget() const { return error_budget_; }
    const std::string& lights_description() const { return scene_.lights_description; }
    const ShadowOptions& shadows() const { return shadows_; }
    void set_shadows(bool on);
    void set_shadow_extinction(float sigma);
    bool shadows_in_use() const; // this frame is shadowed

    void poll_jobs();  // hands finished background work to the renderer (GL thread)
    bool busy() const; // a refit or a shadow computation runs
    // The running jobs, one line each, with their fractions done.
    struct JobLine {
        std::string text;
        double fraction;
    };
    std::vector<JobLine> job_lines() const;

    // ---- painting
    Brush brush;
    bool paint_mode = false;
    void begin_stroke(glm::vec2 window_px);
    void continue_stroke(glm::vec2 window_px);
    void end_stroke(); // commits the stroke as one undo step
    bool stroking() const { return bool(stroke_); }
    // A whole stroke through window points with brush `b` (scripts): one undo step. Throws InputError for
    // a bad brush. Returns the number of points painted.
    size_t paint_stroke(const std::vector<glm::vec2>& window_points, const Brush& b);
    size_t painted_last() const { return painted_last_; }
    // Where the last dab was (window pixels), for the brush circle while the mouse is elsewhere (scripts).
    const std::optional<glm::vec2>& last_dab() const { return last_dab_; }

    // ---- files
    void save_preset(const std::string& path);
    void load_preset(const std::string& path);
    // Renders the current view offscreen at width x height (no panel) to .png (display) or .exr (linear).
    void screenshot(const std::string& path, int width, int height, const ProgressFn& progress);

    // ---- the frame
    // An edit shows a coarse first frame at once (fewer shades and lights, the brightest first), then the
    // frame refines a short step at a time (a slice of the lights over a band of the image) over the next
    // calls of render_viewport; the error view and the reference too. True while either is to come.
    bool needs_render() const { return dirty_ || !stages_.empty(); }
    bool refining() const { return !stages_.empty(); }
    // Renders the viewport's next step (one UI frame's worth: about kStepBudgetMs of rendering) when needed
    // (InputError for a frame the settings do not allow, e.g. a GL limit; the forward path renders whole
    // frames, throwing RenderCancelled through from `progress`).
    void render_viewport(const ProgressFn& progress, double budget_ms = kStepBudgetMs);
    // Counts the viewport image's uploads: the loop redraws the window when it changed.
    uint64_t image_uploads() const { return texture_.uploads(); }
    // Esc: stops the refinement. The reference and the error view go back to xu's shaded view (as a
    // cancelled render); xu keeps its partial frame. False when nothing was refining.
    bool cancel_refinement();
    RefinementLine refinement_line() const;
    void ui_frame_took(double ms); // the loop's iteration time, for the report's ui_frame_max_ms
    // Tests and measurements: these steps (not the measured cost's) for the frames after the preview, and
    // exactly `steps_per_frame` steps a UI frame (0: as many as kStepBudgetMs allows).
    void force_refinement(const std::optional<RefinementOptions>& options, int steps_per_frame);
    static constexpr double kStepBudgetMs = 30.0;
    const ImageTexture& viewport_image() const { return texture_; }
    // The loop swapped the frame that render_viewport made: closes the latency measurements.
    void frame_shown(std::chrono::steady_clock::time_point when);
    const FrameReport& last_frame() const { return report_; }
    std::string status_line() const;
    double reference_l1() const { return error_l1_; } // the error view's relative L1 (< 0: not shown)
    double reference_worst() const { return error_worst_; }

    // ---- messages for the panel (also printed on stderr)
    void note(const std::string& message);
    const std::vector<std::string>& messages() const { return messages_; }
    void clear_messages() { messages_.clear(); }

    const Scene& scene() const { return scene_; }
    HairRenderer& renderer() { return renderer_; }

private:
    // What a lights job gives back: the lights part of a scene, and the rotation it was fitted at.
    struct LightResult {
        Scene lights;
        float rotation_deg = 0.0f;
        nlohmann::json lights_json; // the scene's "lights" that gave them
    };
    void mark_dirty(bool edit = true);
    void apply_appearance_to_renderer();
    nlohmann::json json_now() const; // the scene JSON with the live state written back
    void apply_view_part(const Scene& v, bool camera_changed);
    void replace_hair(Scene&& h, const nlohmann::json& hair_json);
    void start_lights(const nlohmann::json& j);
    void apply_lights(Scene&& l, float fitted_rotation);
    void show_rotated_lights();
    void restart_shadows();
    void ensure_reference_directions();
    void resolve_framing(); // a pending frame_hair, for the viewport as it is now
    RenderSettings frame_settings(int width, int height) const;
    struct Rendered {
        Image display, linear;
        FrameStats stats;
    };
    Rendered render_view(const RenderSettings& s, const ProgressFn& progress, bool for_viewport);
    void render_whole_frame(const ProgressFn& progress); // the forward path: one-shot frames

    // ---- progressive frames (editor_progressive.cpp)
    // One refinement of the renderer: the coarse first frame, the frame itself, or the error view's xu and
    // reference images (coarse, then at full size).
    // TableBuild: method table's convolution table, built in parts after an edit (its preview is xu's);
    // Visibility: the frame's visibility pass in parts (after a camera edit; at once done when kept).
    enum class StageKind { Preview, Frame, ErrorXu, ErrorReference, TableBuild, Visibility };
    struct Stage {
        StageKind kind = StageKind::Frame;
        RenderSettings settings;
        bool coarse = false;
        int max_steps = -1; // the preview: its first step only
        RefinementOptions options;
    };
    static Stage stage_of(StageKind kind, const RenderSettings& s, bool coarse, int max_steps = -1);
    void plan_stages();    // after an edit: the stages of the viewport's next frame
    bool run_stage_step(); // one step of the first stage; true when the caller should swap now
    void begin_stage(Stage& st);
    void finish_stage();
    void show_display(bool preview, int width, int height);
    int viewport_pixels_w(float scale) const;
    int viewport_pixels_h(float scale) const;
    RefinementOptions options_for(const RenderSettings& s, int total_items) const;
    // The next step's predicted time (0 before a stage has begun): a UI frame takes no step it cannot afford.
    double next_step_ms() const;
    void plan_next_slice(const Stage& st); // bands of kBandBudgetMs each for the slice to come
    bool next_step_shows() const;          // the next step ends a slice and shows it (a UI frame's first step then)
    static constexpr double kBandBudgetMs = kStepBudgetMs / 2;
    bool run_table_build_step();               // a part of the table's build, of about kBandBudgetMs
    double table_ms_per_row_ = 0.8;            // measured as the parts run (llvmpipe at 2 threads: about 0.4 ms)
    int table_parts_ = 0;                      // of the refinement in flight
    bool run_visibility_step(const Stage& st); // a part of the visibility pass, of about kBandBudgetMs
    double visibility_ms_per_segment_ = 2e-3;  // measured (llvmpipe: about 0.85e-3 ms a segment)
    double row_count_ms_per_row_ = 0.1;        // the rows' work counted after it (llvmpipe: 0.04 ms a row at 890)
    bool counting_rows_ = false;               // the visibility stage's visibility is drawn, its rows being counted
    BandPlanner band_planner_;
    std::deque<Stage> stages_;
    bool stage_begun_ = false;
    int stage_steps_ = 0;
    Image error_xu_; // the error view's xu image, waiting for its reference
    std::optional<std::chrono::steady_clock::time_point> unrefined_edit_;
    bool first_frame_pending_ = false, refined_pending_ = false;
    double ui_frame_max_ms_ = 0.0, ui_frame_after_first_max_ms_ = 0.0;
    // the display pass that ends a slice, ms a pixel as last measured (an llvmpipe guess before: 20 ms at
    // 890x800); a pixel's, because the preview's small frame and the full frame alternate
    double display_ms_per_pixel_ = 2.8e-5;
    int refine_ui_frames_ = 0;
    std::optional<RefinementOptions> forced_options_;
    int steps_per_frame_ = 0;

    nlohmann::json json_;
    float error_budget_ = 0.0f;
    std::string base_dir_;
    Scene scene_;
    HairRenderer renderer_;
    RenderSettings settings_;
    ShadowOptions shadows_;
    Camera camera_;
    DebugView view_ = DebugView::Shaded;
    ViewportRect viewport_;
    float viewport_scale_ = 0.5f;
    bool preview_ = false;

    Appearance live_, committed_;
    UndoHistory<Appearance> history_;
    std::shared_ptr<const std::vector<glm::vec4>> uploaded_modifiers_;
    bool modifiers_changed_ = false;
    std::shared_ptr<const std::vector<glm::vec4>> uploaded_paint_;
    bool paint_changed_ = false;
    std::shared_ptr<std::vector<glm::vec4>> stroke_; // the paint a stroke writes (a copy of the live paint)
    void prepare_dabs();                             // the viewport frame's visibility to pick from, for the dabs after
    size_t dab(glm::vec2 window_px);                 // one dab of the brush at a window point: the points it changed
    glm::vec2 stroke_last_{0.0f};
    size_t painted_last_ = 0;
    std::optional<glm::vec2> last_dab_;

    // lights as fitted (at fitted_rotation_) and the rotation shown
    std::vector<SrbfLight> fitted_lights_;
    float fitted_rotation_ = 0.0f, rotation_deg_ = 0.0f;
    std::shared_ptr<const EnvironmentMap> unrotated_map_;
    std::unique_ptr<BackgroundJob<LightResult>> light_job_;
    std::optional<nlohmann::json> pending_lights_;
    int light_version_ = 0;

    std::shared_ptr<SelfShadowing> shadowing_; // idle: the job takes it and gives it back
    std::unique_ptr<BackgroundJob<std::shared_ptr<SelfShadowing>>> shadow_job_;
    bool shadow_restart_ = false;
    bool shadow_uploaded_ = false;
    size_t shadow_lights_ = 0;

    int reference_version_ = -1, reference_count_ = 0;
    int image_version_ = 0;
    int error_reference_version_ = -1;
    Image error_reference_;
    double error_l1_ = -1.0, error_worst_ = 0.0;
    float error_full_scale_ = 0.2f;

    ImageTexture texture_;
    bool dirty_ = true;
    bool frame_pending_ = false;
    bool auto_framed_ = false; // framed and not moved since: a viewport of another shape frames again
    std::optional<std::chrono::steady_clock::time_point> edit_pending_, edit_in_frame_;
    FrameReport report_;
    std::vector<std::string> messages_;
};

} // namespace hairshade
