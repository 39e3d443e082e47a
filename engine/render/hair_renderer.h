// The frame: uploads (hair, lights, tables, environment) and the passes (background, depth pre-pass,
// shading by xu or reference, MSAA resolve, display encoding), timed with GL timer queries.
#pragma once
#include <array>
#include <memory>
#include <utility>
#include <vector>

#include "hair/head_mesh.h"
#include "hair/strands.h"
#include "image/image.h"
#include "progress.h"
#include "render/picked_sample.h"
#include "render/refinement_band.h"
#include "render/camera.h"
#include "srbf/srbf_lights.h"
#include "image/env_sampling.h"
#include "hair/density_volume.h"
#include "hair/transmittance.h"
#include "render/render_settings.h"
#include "scattering/fiber_params.h"

namespace hairshade {

struct FrameStats {
    // false: no GPU time (the driver has no timer queries, or they measure no GPU time, as on llvmpipe and
    // other software rasterisers: gpu/gl_driver.h), the pass times are 0; report wall_ms instead
    bool gpu_timed = false;
    double background_ms = 0; // GPU times per pass
    double prepass_ms = 0;    // rasterisation: depth only
    double shading_ms = 0;    // rasterisation again + the fragment shading
    double resolve_ms = 0;    // MSAA resolve and display encoding
    double gpu_ms = 0;        // their sum
    double wall_ms = 0;       // render() call to finished, on the CPU clock
    // with RenderSettings::time_passes: each pass's wall time, the GPU waited for after each
    double background_wall_ms = 0, prepass_wall_ms = 0, shading_wall_ms = 0, resolve_wall_ms = 0;
    int shading_passes = 0;      // additive slices of the lights (xu) or directions (reference)
    int samples = 0;             // MSAA samples used
    size_t strands_drawn = 0;    // after level of detail
    float lod_fraction = 1.0f;   // strands drawn / strands; their width is scaled by its inverse
    float fibre_width_px = 0.0f; // the median fibre's width on screen at the hair's centre, before LOD
    // What this frame recomputed: the visibility pass (false: its buffer was kept, the camera, hair, size,
    // samples and width unchanged) and the shading (false: only the display pass ran, an exposure or tone
    // curve edit of the frame before).
    bool visibility_ran = false;
    bool shading_ran = false;
};

// How the ribbons' index buffer joins a strand's vertex pairs: two triangles a segment (the default), or
// one triangle strip a strand (primitive restart between strands), the same triangles from a third of the
// indices, compared by hairshade_render_bench --compare-ribbons (scripts/reports/render_speed.md).
enum class RibbonTopology { Strips, Triangles };

// How a progressive frame (HairRenderer::begin_refinement) is cut into steps: each step shades at most
// `items_per_step` lights (the reference: directions; 0: as many as render() shades a pass) over one of
// `bands` horizontal bands of the image. A step's work is about items x covered pixels / bands.
struct RefinementOptions {
    int items_per_step = 0;
    int bands = 1;
};

// Where a progressive frame is.
struct RefinementState {
    bool active = false; // begun and not finished
    int steps_done = 0, step_count = 0;
    int items_done = 0; // items shaded over the whole image (lights 24 of 40)
    int item_count = 0;
    int items_per_step = 0;                // lights (directions) a step shades
    int bands = 1;                         // the steps of a slice
    std::vector<RefinementBand> band_list; // the slice's bands: its step b shades band_list[b]
    bool lights = true;                    // the items are lights (false: the reference's directions)
    double power_shaded = 0.0;             // the fraction of the items' luminance power in the image so far, 0 .. 1
    double display_ms = 0.0; // the last display pass at a slice's end (finished), part of that step's time
};

// The order a progressive frame wants: the brightest first (luminance x SRBF integral; for directions their
// luminance), stable among equals. Sorting changes a one-shot frame only by float summation order.
void sort_by_power(std::vector<SrbfLight>& lights);
void sort_by_power(std::vector<EnvDirection>& directions);

struct RowWork; // render/passes/row_work_pass.h

class HairRenderer {
public:
    // Needs a current GL 4.3 context (gpu/gl_context.h). Compiles the programs and uploads Xu's tables.
    HairRenderer();
    ~HairRenderer();
    HairRenderer(const HairRenderer&) = delete;
    HairRenderer& operator=(const HairRenderer&) = delete;

    void set_hair(const StrandSet& hair,
                  RibbonTopology topology = RibbonTopology::Triangles); // points, segments, per-strand data
    // The head (issue 13): drawn opaque in the visibility pass (hiding the hair behind it) and shaded as a
    // Lambertian surface under the same lights (xu, table) or directions (reference); an empty mesh
    // removes it. The deferred path only: the forward path draws no head. Shadows on the hair come from
    // the density volume (set_shadowing), built with the head (SelfShadowing::update's head).
    void set_head(const HeadMesh& head);
    void set_lights(const std::vector<SrbfLight>& lights);
    void set_environment(const Image& equirect); // linear RGB latitude-longitude background
    void set_reference_directions(const std::vector<EnvDirection>& directions);
    void set_params(const FiberParams& p); // a uniform update: no re-upload, no re-bake
    // Self-shadowing (RenderSettings::shadows): the density pyramid, which the reference marches once a
    // direction, and the effective transmittance of the current lights for xu, with the extinction both
    // use. Null clears them. Uploaded once; a parameter edit never touches them.
    void set_shadowing(const DensityVolume* volume, const TransmittanceGrid* grid, float extinction);

    size_t light_count() const;
    size_t direction_count() const;

    // A frame. Only what changed is recomputed: the visibility buffer is kept while the camera, hair, size,
    // samples, width scale and level of detail are unchanged; a frame whose only change is the exposure or
    // tone curve runs the display pass alone. The frame is the same, bit for bit, as a fresh renderer's. With
    // settings.time_passes (the benchmarks) every pass runs, every frame.
    FrameStats render(const Camera& camera, const RenderSettings& settings, const ProgressFn& progress = {});
    // How often the visibility pass ran and the shading ran (a whole frame's, or a progressive frame's first
    // step), since construction; warm-ups not counted.
    size_t visibility_runs() const;
    size_t shading_runs() const;

    // ---- progressive frames (the editor): render()'s frame in steps, each short.
    // Begins a frame of these settings (deferred path; InputError otherwise): the visibility pass when needed,
    // nothing shaded. The steps go through the lights (directions) in order, a slice over every band before
    // the next slice: the image holds the first lights of the list over the whole image early (sort the
    // lights by power, sort_by_power below, to make the first slices carry most of the light).
    // Returns the number of steps. Any other frame (render, a screenshot) ends the refinement.
    int begin_refinement(const Camera& camera, const RenderSettings& settings, const RefinementOptions& o = {});
    // Shades the next `steps` steps. When a slice is complete over the whole image (or the frame is), the
    // display pass shows it, its exposure raised by the power not shaded yet (log2(1 / power_shaded)) so
    // that the partial image is about as bright as the final one; returns true then. The last step makes
    // the frame read_linear() returns equal to render()'s within float summation order (exactly equal
    // with one band and the same slices). A step after the last, or without a refinement, does nothing.
    bool refine(int steps = 1);
    // True when a frame of these settings would run the display pass alone (render() and begin_refinement
    // then show the image shaded before, at the new exposure or tone curve; begin_refinement returns 0).
    bool only_display(const Camera& camera, const RenderSettings& settings) const;
    // The visibility pass of a frame of these settings in parts, for the editor after a camera edit: the
    // next `segments` segments drawn (the ribbon strips: all at once); true when the visibility buffer is
    // complete (at once when it is kept), equal to the one-shot pass's bit for bit. A frame of these
    // settings then finds it kept; another frame into the same targets meanwhile starts it again.
    bool draw_visibility_some(const Camera& camera, const RenderSettings& settings, size_t segments);
    size_t visibility_segments_done() const; // of the pass in parts in flight (0: none)
    // The progressive frame's work per row (refinement_row_shades) counted ahead, in parts, for the editor:
    // the next `rows` rows of the visibility that draw_visibility_some completed for `settings`; true when all
    // are counted (at once when nothing is drawn or it was counted before). begin_refinement counts the rest.
    bool count_row_work_some(const RenderSettings& settings, int rows);
    int row_work_rows_counted() const; // of the current targets (0 before any)
    // Method table: whether the convolution table must be built for the parameters uploaded and xu variant
    // `variant` (RenderSettings::xu_variant: the closed form it is built from; the next table frame builds
    // it, about 0.4 s on llvmpipe), and its build in parts for the editor, between UI frames: the next `rows`
    // of table_build_rows() drawn, the last part read back and uploaded; true when built. A progressive frame
    // in flight goes on.
    bool table_stale(XuVariant variant) const;
    bool build_table_some(XuVariant variant, int rows);
    static int table_build_rows();
    int table_build_rows_done() const;
    // Another number of bands from the next slice on (the steps' cost as measured); the steps done and
    // their count follow. Ignored without a refinement.
    void set_refinement_bands(int bands);
    // Bands of any heights from the next slice on: rows [starts[b], starts[b + 1]), starts[0] = 0, the last
    // the image's height, ascending, the others multiples of kRefinementBandRows (std::invalid_argument
    // otherwise: the full-width bands set_refinement_band_list checks). Ignored without a refinement.
    void set_refinement_band_starts(const std::vector<int>& starts);
    // Bands of any rows and columns from the next slice on, covering the image once (bands_tile_the_image:
    // std::invalid_argument otherwise): dense rows cut by columns. Ignored without a refinement.
    void set_refinement_band_list(const std::vector<RefinementBand>& bands);
    static constexpr int kRefinementBandRows = 4; // software rasterisers shade blocks of 4 x 4 pixels
    // The progressive frame's work per image row, bottom row first (the bands' rows): the shades the
    // deferred pass gives its pixels (distinct front strands, at most max_shades a pixel), counted by a
    // pass over the visibility target (a few ms) once per visibility; empty without a refinement.
    const std::vector<uint32_t>& refinement_row_shades();
    const RowWork& refinement_row_work(); // the same count, with each row's columns (empty without a refinement)
    // Rectangles {x, y, width, height} of the rows [row_begin, row_end) (bottom row 0) that hold every pixel
    // with a shade, from the same count; a step shades only these, the band's other pixels having no hair
    // in any sample. The whole band without a refinement.
    std::vector<std::array<int, 4>> refinement_band_rects(int row_begin, int row_end);
    // The bands the next slice takes (set_refinement_band*), empty when it keeps the current ones.
    const std::vector<RefinementBand>& pending_band_list() const;
    const RefinementState& refinement() const;
    FrameStats refinement_stats() const; // the progressive frame's stats (shading and wall time summed)

    // The last frame: linear RGB radiance (resolved), and display-encoded RGB in [0, 1]; top row first.
    Image read_linear() const;
    Image read_display() const;
    // The framebuffer holding the last frame's display-encoded RGBA8 image (GL's rows, bottom first;
    // frame_width() x frame_height()), to copy on the GPU (ImageTexture::copy_from) rather than read back;
    // valid until the next frame of another size.
    unsigned display_framebuffer() const;

    // For the editor (issue 6): painting and picking without re-uploading the hair.
    // Replaces the per-strand modifiers (StrandSet::modifiers: sigma_a scale rgb, beta_R scale) of the hair
    // set last, in its strand buffer: one buffer update, points and segments untouched. Throws
    // std::invalid_argument when the count is not the hair's strand count.
    void set_strand_modifiers(const std::vector<glm::vec4>& modifiers);
    // The strands in front at any MSAA sample of the last frame's pixels whose centres lie within `radius`
    // pixels of (x, y) (x right, y down from the top-left corner, in that frame's pixels), sorted, each
    // once. The deferred path's visibility pass holds them; the forward path has none (empty).
    std::vector<uint32_t> strands_in_disc(float x, float y, float radius);
    // Replaces the per-point modifiers (StrandSet::point_modifiers: one a point, or empty for all 1) in their
    // buffer: one buffer update. Throws std::invalid_argument when the count is not the hair's point count.
    void set_point_modifiers(const std::vector<glm::vec4>& modifiers);
    // Every front-most MSAA sample of the last frame's pixels whose centres lie within `radius` of (x, y), as
    // strands_in_disc: its strand, where along it (the strand's point index, fractional) and its pixel's distance.
    std::vector<PickedSample> samples_in_disc(float x, float y, float radius);
    int frame_width() const; // the last frame's size (0 before the first)
    int frame_height() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace hairshade
