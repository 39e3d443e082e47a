// The render keys' table (render.*), their validation, and the tone curves' names.
#include "render/render_settings.h"

#include <algorithm>

#include "glsl_mirror.h"
#include "input_error.h"

namespace hairshade {

static_assert(int(ToneCurve::Clamp) == sl::HS_TONEMAP_CLAMP && int(ToneCurve::Reinhard) == sl::HS_TONEMAP_REINHARD &&
                  int(ToneCurve::Aces) == sl::HS_TONEMAP_ACES,
              "ToneCurve's values are the shader's");

ShadingMethod parse_method(const std::string& name) {
    if (name == "xu") return ShadingMethod::Xu;
    if (name == "reference") return ShadingMethod::Reference;
    if (name == "table") return ShadingMethod::Table;
    if (name == "directional") return ShadingMethod::Directional;
    if (name == "kajiya-kay") return ShadingMethod::KajiyaKay;
    throw InputError("unknown shading method '" + name + "' (known: xu, reference, table, directional, kajiya-kay)");
}

const char* method_name(ShadingMethod m) {
    switch (m) {
    case ShadingMethod::Xu:
        return "xu";
    case ShadingMethod::Reference:
        return "reference";
    case ShadingMethod::Table:
        return "table";
    case ShadingMethod::Directional:
        return "directional";
    case ShadingMethod::KajiyaKay:
        return "kajiya-kay";
    }
    return "xu";
}

RenderView parse_view(const std::string& name) {
    if (name == "shaded") return RenderView::Shaded;
    if (name == "transmittance") return RenderView::Transmittance;
    throw InputError("unknown view '" + name + "' (expected shaded or transmittance)");
}

const char* view_name(RenderView v) { return v == RenderView::Shaded ? "shaded" : "transmittance"; }

ShadingPath parse_path(const std::string& name) {
    if (name == "deferred") return ShadingPath::Deferred;
    if (name == "forward") return ShadingPath::Forward;
    throw InputError("unknown shading path '" + name + "' (known: deferred, forward)");
}

const char* path_name(ShadingPath p) { return p == ShadingPath::Deferred ? "deferred" : "forward"; }

int loop_budget_items(ShadingMethod method, int quadrature_intervals, int shades, bool shadows) {
    constexpr double kLoopLimit = 65535.0, kSafety = 1.5;
    // the baselines take xu's cost at m = 1: the exact S's root finding (directional) is far below it
    bool baseline = method == ShadingMethod::Directional || method == ShadingMethod::KajiyaKay;
    double cost = shades_srbf_lights(method) ? 300.0 * std::max(1, baseline ? 1 : quadrature_intervals)
                                             : (shadows ? 150.0 : 80.0);
    return std::max(1, int(kLoopLimit / (kSafety * cost * std::max(1, shades))));
}

const char* tone_curve_name(ToneCurve c) {
    switch (c) {
    case ToneCurve::Clamp:
        return "clamp";
    case ToneCurve::Reinhard:
        return "reinhard";
    case ToneCurve::Aces:
        return "aces";
    }
    return "aces";
}

ToneCurve parse_tone_curve(const std::string& name) {
    for (ToneCurve c : {ToneCurve::Clamp, ToneCurve::Reinhard, ToneCurve::Aces})
        if (name == tone_curve_name(c)) return c;
    throw InputError("unknown tone curve '" + name + "' (known: clamp, reinhard, aces)");
}

const std::vector<SettingSpec<RenderSettings>>& render_settings_spec() {
    using R = RenderSettings;
    static const std::vector<SettingSpec<R>> specs = {
        {"width", &R::width, closed(1, 16384), "px", "image width"},
        {"height", &R::height, closed(1, 16384), "px", "image height"},
        {"samples", &R::samples, closed(1, 32), "", "MSAA samples a pixel (at most the GL's GL_MAX_SAMPLES)", 1, 8},
        {"method", choice_field<&R::method, method_name, 5>(), any_value(), "",
         "xu: Xu et al. 2011's approximation under the SRBF lights; reference: the exact model summed over the "
         "environment's directions (slow); table: Ren et al. 2010's convolution table under the SRBF lights (xu "
         "for painted strands and eccentric fibres); directional and kajiya-kay: baselines, each SRBF light as a "
         "directional light of its power through the exact S, or Kajiya-Kay's tangent model (glsl/hs_baselines.glsl)"},
        {"quadrature_intervals", &R::quadrature_intervals, closed(2, 8), "",
         "m, the intervals of xu's quadrature (seed §3.2)", 2, 8},
        {"reference_directions", &R::reference_directions, closed(6, 1572864), "",
         "environment directions the reference sums", 96, 24576},
        {"reference_chunk", &R::reference_chunk, at_least(1), "",
         "directions a reference pass at most (progress is shown a pass)"},
        {"background", &R::background, any_value(), "", "draw the environment behind the hair"},
        {"exposure", &R::exposure, closed(-30, 30), "stops", "exposure of the display image", -6, 6},
        {"tone_curve", choice_field<&R::tone_curve, tone_curve_name, 3>(), any_value(), "",
         "display tone curve: clamp, reinhard (x / (1 + x)) or aces (Narkowicz 2015)"},
        {"lobe_gains", &R::lobe_gains, at_least(0), "", "gains of the R, TT and TRT lobes (0 skips a lobe)", 0, 4},
        {"width_scale", &R::width_scale, open_closed(0, 100), "", "ribbon width / fibre diameter", 0.25, 4},
        {"shading_path", choice_field<&R::path, path_name, 2>(), any_value(), "",
         "deferred (a visibility pass, then each pixel shaded once) or forward (shaded as rasterised)"},
        {"max_shades", &R::max_shades, closed(1, 32), "",
         "deferred: distinct strands shaded a pixel (1 shades once a pixel)", 1, 8},
        {"depth_prepass", &R::depth_prepass, any_value(), "", "forward path: a depth pre-pass first"},
        {"lod_min_width_px", &R::lod_min_width_px, SettingRange{0, 16, false, false, "off"}, "px",
         "level of detail: when the fibres are on average thinner than this on screen, draw a subset of the "
         "strands, widened"},
        {"lod_min_fraction", &R::lod_min_fraction, open_closed(0, 1), "",
         "level of detail: the smallest fraction of the strands drawn"},
        {"view", choice_field<&R::view, view_name, 2>(), any_value(), "",
         "shaded, or transmittance (the self-shadowing alone, grey; needs shadows.enabled)"},
    };
    return specs;
}

const std::vector<SettingSpec<RenderSettings>>& shading_settings_spec() {
    using R = RenderSettings;
    static const std::vector<SettingSpec<R>> specs = {
        {"multiple_scattering", &R::multiple_scattering, any_value(), "",
         "dual scattering (Zinke et al. 2008) per SRBF light, methods xu and table: the light forward-scattered "
         "through the hair (needs shadows.enabled for its depth) and back-scattered by the fibres nearby"},
        {"energy_conserving", &R::energy_conserving, any_value(), "",
         "M_p with unit area over theta_i, not theta_h as Marschner's (and the seed's): S and the dual-scattering "
         "term halved, so that the fibre's albedo without absorption is 0.67-1.08 instead of 1.6-2.0 and multiple "
         "scattering converges with the path depth; every method and the path tracer (docs/rendering.md)"},
    };
    return specs;
}

// M_p's area over theta_i is 2 (theta_i = 2 theta_h - theta_o): half of it is unit area   seed §3, DESIGN §4.10
float energy_scale(const RenderSettings& s) { return s.energy_conserving ? 0.5f : 1.0f; }

glm::vec3 scattering_gains(const RenderSettings& s) { return energy_scale(s) * s.lobe_gains; }

const char* xu_variant_name(XuVariant v) { return v == XuVariant::Improved ? "improved" : "seed"; }

const std::vector<SettingSpec<RenderSettings>>& xu_settings_spec() {
    using R = RenderSettings;
    static const std::vector<SettingSpec<R>> specs = {
        {"variant", choice_field<&R::xu_variant, xu_variant_name, 2>(), any_value(), "",
         "seed: Xu et al. 2011 as the seed writes it (Schlick's R, one Gaussian TT, m-interval quadrature); improved: "
         "least-squares R, TT with compact support, Gauss-Hermite about the exact product's peak "
         "(glsl/hs_xu_improved.glsl, scripts/reports/xu_accuracy.md)"},
    };
    return specs;
}

void validate(const RenderSettings& s) {
    check_ranges(s, render_settings_spec(), "render");
    if (s.view == RenderView::Transmittance && !s.shadows)
        throw InputError("render.view \"transmittance\" needs shadows.enabled (the self-shadowing it shows)");
    if (s.method == ShadingMethod::Reference && s.path == ShadingPath::Forward && !s.depth_prepass)
        throw InputError("render.method \"reference\" on the forward render.shading_path needs the depth pre-pass "
                         "(render.depth_prepass true): it sums its passes over the pre-pass depth");
}

} // namespace hairshade
