// What a frame is asked for: size, method, sampling, display encoding, switches.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "approx/xu.h"
#include "render/setting_spec.h"

namespace hairshade {

// Xu: Xu et al. 2011's approximation under the SRBF lights; Reference: the exact model summed over the
// environment's directions; Table: Ren et al. 2010's convolution table under the same SRBF lights (xu for
// painted strands and eccentric fibres, which the table does not hold); Directional and KajiyaKay: the two cheap
// baselines under the same SRBF lights (glsl/hs_baselines.glsl: each light as a directional light of its power
// through the exact S; Kajiya-Kay's tangent model), for the speed/accuracy chart (scripts/pareto_report.py).
enum class ShadingMethod { Xu, Reference, Table, Directional, KajiyaKay };
// Deferred: a visibility pass keeps each MSAA sample's front strand and a full-screen pass shades each
// pixel once. Forward: strands are shaded as they are rasterised (after a depth pre-pass, or without
// one), the comparison path.
enum class ShadingPath { Deferred, Forward };
ShadingPath parse_path(const std::string& name); // "deferred" | "forward"
const char* path_name(ShadingPath p);
// "xu" | "reference" | "table" | "directional" | "kajiya-kay"; InputError otherwise
ShadingMethod parse_method(const std::string& name);
const char* method_name(ShadingMethod m);
// Xu, Table and the baselines shade the SRBF lights (their slices, power, effective transmittance); Reference the
// directions.
inline bool shades_srbf_lights(ShadingMethod m) { return m != ShadingMethod::Reference; }
// What the shading pass shows: the shaded hair, or (a debug view) the self-shadowing transmittance alone,
// as the light-power weighted mean over the lights (xu) or directions (reference), grey, no background.
enum class RenderView { Shaded, Transmittance };
RenderView parse_view(const std::string& name); // "shaded" | "transmittance"
const char* view_name(RenderView v);

// The display pass's tone curve. Its values are the shader's HS_TONEMAP_* (glsl/hs_display.glsl; checked in
// render_settings.cpp): the display pass hands int(curve) to its uniform.
enum class ToneCurve { Clamp = 0, Reinhard = 1, Aces = 2 };
const char* tone_curve_name(ToneCurve c);            // "clamp" | "reinhard" | "aces"
ToneCurve parse_tone_curve(const std::string& name); // InputError otherwise

struct RenderSettings {
    int width = 256;
    int height = 256;
    int samples = 4; // MSAA samples (clamped to GL_MAX_SAMPLES)
    ShadingMethod method = ShadingMethod::Xu;
    int quadrature_intervals = 4;    // m of seed §3.2 (ranges: render_settings_spec)
    int reference_directions = 6144; // environment directions of the reference method
    int reference_chunk = 384;       // directions per reference pass at most (progress is shown per pass)
    bool background = true;          // the environment behind the hair
    float exposure = 0.0f;           // stops
    ToneCurve tone_curve = ToneCurve::Aces;
    glm::vec3 lobe_gains{1.0f}; // R, TT, TRT
    float width_scale = 1.0f;   // ribbon width / fibre diameter
    ShadingPath path = ShadingPath::Deferred;
    int max_shades = 4;        // deferred: distinct strands shaded a pixel (1 .. samples); 1 shades once a pixel
    bool depth_prepass = true; // forward path only (the deferred path's visibility pass is its pre-pass)
    // Level of detail: when the fibres are on average thinner than lod_min_width_px on screen, draw a
    // fixed random subset of the strands (at least lod_min_fraction of them) widened to keep their
    // projected area. 0 turns it off (tests/bench/lod_study.cpp measures its error and speed).
    float lod_min_width_px = 0.0f;
    float lod_min_fraction = 0.05f;
    int pass_items = 0;   // lights or directions a shading pass; 0: loop_budget_items (tests/bench/loop_budget.cpp)
    bool shadows = false; // self-shadowing: needs HairRenderer::set_shadowing for the current lights
    // Zinke et al. 2008's dual scattering per SRBF light (glsl/hs_dual_scattering.glsl), methods xu and
    // table; the scene's shading.multiple_scattering
    bool multiple_scattering = false;
    // M_p with unit area over theta_i instead of theta_h (every lobe of S, the dual-scattering term's lobes and
    // each path-traced scattering halved); the scene's shading.energy_conserving
    bool energy_conserving = false;
    // Xu's variant (engine/approx/xu.h): methods xu and table (its xu-shaded strands); the scene's xu.variant
    XuVariant xu_variant = XuVariant::Improved;
    RenderView view = RenderView::Shaded;
    bool time_passes = false; // wait for the GPU after each pass and time it on the CPU clock (benchmarks)
};

// The scene's render keys (render.*): every RenderSettings member but pass_items, shadows (shadows.enabled
// sets it) and time_passes, which no scene sets.
const std::vector<SettingSpec<RenderSettings>>& render_settings_spec();

// 1, or 1/2 when energy_conserving: M_p has unit area in theta_h, so area 2 over theta_i (the fibre's albedo
// without absorption 1.6-2.0; halved, 0.67-1.08: docs/rendering.md). The dual-scattering term takes it too
// (u_dual_gain: its response lobes have unit area in theta_h like the seed's M_p; its attenuations, N_p's
// energies over phi, do not depend on M_p).
float energy_scale(const RenderSettings& s);
// The gains the lobes of S are evaluated with: lobe_gains times energy_scale. Every method's u_lobe_gains and
// the path tracer's scattering take these.
glm::vec3 scattering_gains(const RenderSettings& s);

// The scene's shading keys (shading.*): multiple_scattering, energy_conserving.
const std::vector<SettingSpec<RenderSettings>>& shading_settings_spec();

// The scene's xu keys (xu.*): variant ("seed" | "improved").
const std::vector<SettingSpec<RenderSettings>>& xu_settings_spec();
const char* xu_variant_name(XuVariant v);

// Throws InputError naming the first render key out of its range ("render.samples must be 1 .. 32 (got
// 0)"), or a combination the renderer cannot draw: the transmittance view without shadows, the reference
// method on the forward path without the depth pre-pass.
void validate(const RenderSettings& s);

// llvmpipe (Mesa's gallivm) ends the loops of a shader invocation after 65,535 iterations of all its
// loops together (LP_MAX_TGSI_LOOP_ITERATIONS), silently: 128 copies of one SRBF light gave 72 times its
// image. The renderer therefore splits the lights (xu) and the directions (reference) into additive
// passes of at most this many items for `shades` shades an invocation. Measured worst loop iterations
// (tests/bench/loop_budget.cpp): about 270 m a light (m = 4: 1,090, m = 8: 2,180) and 64 a direction, a
// shade; the budget keeps a pass within two thirds of the limit with costs of 300 m and 80.
// With self-shadowing the reference marches the density volume once a direction (at most 64 steps): a
// cost of 150 instead of 80 (80 plus the march's steps, an estimate that LoopBudget.ShadowedReference*
// checks, with one pass of 1,024 shadowed directions cut short).
// Table takes xu's budget: its pass shades painted strands and eccentric fibres by xu.
int loop_budget_items(ShadingMethod method, int quadrature_intervals, int shades, bool shadows = false);

} // namespace hairshade
