// The panel's sections: fibre parameters and melanin, lobes and views, rendering, lights, hair, paint, files, messages.
#include "panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "input_error.h"

namespace hairshade {

namespace {

const char* kStyles[] = {"head", "straight", "wavy", "curly", "sheet"};
const char* kViews[] = {"shaded", "R", "TT", "TRT", "transmittance", "error", "multiple scattering"};

// What a colour of absorption looks like: light through one fibre diameter (2 radii), sRGB-encoded roughly.
ImVec4 swatch_of(const std::array<double, 3>& sigma_a) {
    float c[3];
    for (int k = 0; k < 3; ++k) c[k] = std::pow(float(std::exp(-2.0 * sigma_a[size_t(k)])), 1.0f / 2.2f);
    return ImVec4(c[0], c[1], c[2], 1.0f);
}

void help_marker(const char* text) {
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28.0f);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

// The editor's slider range of a settings key (its table's slider_min .. slider_max).
template <class S>
const SettingSpec<S>& slider_spec(const std::vector<SettingSpec<S>>& specs, const char* key) {
    const SettingSpec<S>* spec = find_setting(specs, key);
    if (!spec || spec->slider_min >= spec->slider_max) throw std::logic_error(std::string("no slider for ") + key);
    return *spec;
}

bool int_slider(const char* label, RenderSettings& s, const char* key) {
    const SettingSpec<RenderSettings>& spec = slider_spec(render_settings_spec(), key);
    return ImGui::SliderInt(label, &(s.*std::get<int RenderSettings::*>(spec.field)), int(spec.slider_min),
                            int(spec.slider_max));
}

template <class S>
bool float_slider(const char* label, float& v, const std::vector<SettingSpec<S>>& specs, const char* key,
                  const char* format, ImGuiSliderFlags flags = 0) {
    const SettingSpec<S>& spec = slider_spec(specs, key);
    return ImGui::SliderFloat(label, &v, float(spec.slider_min), float(spec.slider_max), format, flags);
}

// A combo of a choice setting's names.
bool choice_combo(const char* label, RenderSettings& s, const char* key) {
    const auto& choice = std::get<ChoiceField<RenderSettings>>(find_setting(render_settings_spec(), key)->field);
    const char* names[8];
    int count = std::min(choice.count, 8), value = choice.get(s);
    for (int i = 0; i < count; ++i) names[i] = choice.name(i);
    if (!ImGui::Combo(label, &value, names, count)) return false;
    choice.set(s, value);
    return true;
}

} // namespace

Panel::Panel(Editor& editor) : editor_(editor) {
    light_count_ = editor.light_count();
    rotation_ = editor.environment_rotation();
    env_path_ = editor.environment_path();
    nlohmann::json hair = editor.hair_json();
    if (hair.contains("file") && hair["file"].is_string()) hair_path_ = hair["file"].get<std::string>();
    if (hair.contains("procedural") && hair["procedural"].is_object()) {
        const nlohmann::json& p = hair["procedural"];
        std::string style = p.value("style", std::string("head"));
        for (int i = 0; i < 5; ++i)
            if (style == kStyles[i]) style_ = i;
        strands_ = p.value("strands", strands_);
        segments_ = p.value("segments", segments_);
    }
    hair_options_ = hair_options_of(hair);
    if (editor.error_budget() > 0.0f) budget_percent_ = 100.0f * editor.error_budget();
}

void Panel::settings_checkbox(const char* label, bool RenderSettings::*key) {
    bool on = editor_.settings().*key;
    if (ImGui::Checkbox(label, &on))
        guarded([&] {
            editor_.settings().*key = on;
            editor_.settings_changed();
        });
}

void Panel::start_budget(double budget) {
    budget_percent_ = float(100.0 * budget);
    guarded([&] { budget_.start(editor_, budget); });
}

void Panel::guarded(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::exception& e) {
        editor_.note(e.what());
    }
}

void Panel::edit(const std::function<void(Appearance&)>& change) {
    guarded([&] {
        Appearance a = editor_.appearance();
        change(a);
        editor_.edit_appearance(a);
    });
}

void Panel::draw(float window_height, float status_height, std::vector<PanelCommand>& commands,
                 const ProgressFn& progress) {
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
    ImGui::SetNextWindowSize(ImVec2(kWidth, std::max(50.0f, window_height - status_height)));
    ImGui::Begin("hairshade", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
    ImGui::PushItemWidth(-150.0f);
    if (ImGui::Button("Undo"))
        guarded([&] {
            if (!editor_.undo()) editor_.note("nothing to undo");
        });
    ImGui::SameLine();
    if (ImGui::Button("Redo"))
        guarded([&] {
            if (!editor_.redo()) editor_.note("nothing to redo");
        });
    ImGui::SameLine();
    ImGui::TextDisabled("%zu / %zu steps (Ctrl+Z, Ctrl+Y)", editor_.undo_count(), editor_.redo_count());
    fibre_section();
    lobes_and_views_section();
    rendering_section();
    lights_section(commands);
    hair_section(commands);
    paint_section();
    files_section(commands, progress);
    messages_section();
    ImGui::PopItemWidth();
    ImGui::End();
}

void Panel::fibre_section() {
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader("Fibre (Marschner 2003)")) return;
    const FiberParams& p = editor_.appearance().params;
    for (const ParamSpec& s : param_specs()) {
        if (!s.field) {
            float sigma[3] = {float(p.sigma_a[0]), float(p.sigma_a[1]), float(p.sigma_a[2])};
            if (ImGui::DragFloat3("sigma_a", sigma, 0.01f, float(s.min), float(s.max), "%.3f",
                                  ImGuiSliderFlags_AlwaysClamp)) {
                edit([&](Appearance& a) { a.params.sigma_a = {sigma[0], sigma[1], sigma[2]}; });
                melanin_synced_ = false;
            }
            help_marker("absorption per unit fibre radius, RGB");
            continue;
        }
        float v = float(p.*s.field);
        char label[64];
        std::snprintf(label, sizeof label, "%s", s.name);
        if (ImGui::SliderFloat(label, &v, float(s.min), float(s.max), "%.3f", ImGuiSliderFlags_AlwaysClamp))
            edit([&](Appearance& a) { a.params.*s.field = double(v); });
        char tip[256];
        std::snprintf(tip, sizeof tip, "%s%s%s; Marschner's Table 1: %g .. %g", s.meaning, *s.unit ? ", " : "", s.unit,
                      s.typical_min, s.typical_max);
        help_marker(tip);
    }
    // the melanin control: d'Eon et al. 2011's concentrations -> sigma_a
    if (!melanin_synced_ && !ImGui::IsAnyItemActive()) {
        melanin_ = melanin_from_sigma_a(p.sigma_a);
        melanin_synced_ = true;
    }
    float eu = float(melanin_.eumelanin), pheo = float(melanin_.pheomelanin);
    bool changed = ImGui::SliderFloat("eumelanin", &eu, 0.0f, 10.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    help_marker(
        "melanin concentrations set sigma_a (d'Eon et al. 2011): 0 white, 1.3 brown, 8 black; pheomelanin reddens");
    changed |= ImGui::SliderFloat("pheomelanin", &pheo, 0.0f, 10.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    bool dyed = ImGui::DragFloat3("dye", dye_, 0.01f, 0.0f, 20.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
    help_marker("a dye tint: an extra absorption (RGB, per unit fibre radius as sigma_a) added to the melanin's; "
                "absorbing green and blue reddens (hair.dye in a scene)");
    if (changed || dyed) {
        melanin_ = {eu, pheo};
        guarded([&] { editor_.set_melanin(melanin_, glm::vec3(dye_[0], dye_[1], dye_[2])); });
    }
    ImGui::ColorButton("##hair colour", swatch_of(editor_.appearance().params.sigma_a), ImGuiColorEditFlags_NoTooltip,
                       ImVec2(40, 16));
    ImGui::SameLine();
    ImGui::TextDisabled("light through one fibre");
    if (ImGui::Button("Defaults")) {
        edit([](Appearance& a) { a.params = FiberParams{}; });
        melanin_synced_ = false;
        editor_.commit_edit();
    }
}

void Panel::lobes_and_views_section() {
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader("Lobes and views")) return;
    const char* names[3] = {"R", "TT", "TRT"};
    for (int k = 0; k < 3; ++k) {
        ImGui::PushID(k);
        bool on = editor_.appearance().lobe_on[size_t(k)];
        if (ImGui::Checkbox(names[k], &on)) {
            edit([&](Appearance& a) { a.lobe_on[size_t(k)] = on; });
        }
        ImGui::SameLine(70.0f);
        float gain = editor_.appearance().lobe_gains[k];
        ImGui::SetNextItemWidth(-150.0f);
        if (float_slider("gain", gain, render_settings_spec(), "lobe_gains", "%.2f", ImGuiSliderFlags_AlwaysClamp))
            edit([&](Appearance& a) { a.lobe_gains[k] = gain; });
        ImGui::PopID();
    }
    settings_checkbox("multiple scattering", &RenderSettings::multiple_scattering);
    help_marker("dual scattering (Zinke et al. 2008) per SRBF light, xu and table: light forward-scattered through "
                "the hair (its depth from the self-shadowing) and back-scattered by the fibres nearby");
    settings_checkbox("energy conserving", &RenderSettings::energy_conserving);
    help_marker("M_p with unit area over theta_i instead of theta_h (shading.energy_conserving): the lobes and the "
                "dual-scattering term halved, so that the fibre's albedo is about 1 at most and multiple scattering "
                "converges");
    int view = int(editor_.view());
    if (ImGui::Combo("view", &view, kViews, 7)) guarded([&] { editor_.set_view(DebugView(view)); });
    help_marker("R / TT / TRT: one lobe alone. transmittance: the self-shadowing alone. error: xu's relative "
                "difference from the reference per pixel (the reference is rendered once for each state). "
                "multiple scattering: the dual-scattering term alone");
    if (editor_.view() == DebugView::Error) {
        float full = editor_.error_full_scale() * 100.0f;
        if (ImGui::SliderFloat("ramp top %", &full, 1.0f, 100.0f, "%.0f%%"))
            guarded([&] { editor_.set_error_full_scale(full / 100.0f); });
        // the ramp, blue (0) to red (the top)
        ImDrawList* dl = ImGui::GetWindowDrawList();
        ImVec2 at = ImGui::GetCursorScreenPos();
        const ImU32 stops[5] = {IM_COL32(13, 26, 230, 255), IM_COL32(0, 217, 242, 255), IM_COL32(26, 217, 26, 255),
                                IM_COL32(242, 230, 0, 255), IM_COL32(242, 13, 0, 255)};
        float w = 220.0f / 4.0f;
        for (int i = 0; i < 4; ++i)
            dl->AddRectFilledMultiColor(ImVec2(at.x + w * i, at.y), ImVec2(at.x + w * (i + 1), at.y + 12.0f), stops[i],
                                        stops[i + 1], stops[i + 1], stops[i]);
        ImGui::Dummy(ImVec2(220.0f, 14.0f));
        if (editor_.reference_l1() >= 0.0)
            ImGui::Text("xu vs reference over the hair: L1 %.1f%%, worst pixel %.0f%%", 100.0 * editor_.reference_l1(),
                        100.0 * editor_.reference_worst());
    }
}

void Panel::rendering_section() {
    if (!ImGui::CollapsingHeader("Rendering")) return;
    RenderSettings& s = editor_.settings();
    const ShadingMethod method_of[] = {ShadingMethod::Xu, ShadingMethod::Reference, ShadingMethod::Table,
                                       ShadingMethod::Directional, ShadingMethod::KajiyaKay};
    int method = int(std::find(std::begin(method_of), std::end(method_of), s.method) - std::begin(method_of));
    const char* methods[] = {"xu (Xu et al. 2011)", "reference (exact, slow)", "table (Ren et al. 2010)",
                             "directional (baseline)", "kajiya-kay (baseline)"};
    if (ImGui::Combo("method", &method, methods, 5)) guarded([&] { editor_.set_method(method_of[method]); });
    help_marker(
        "the reference sums the exact model over the environment's directions: minutes a frame on llvmpipe at full "
        "size; it shows its progress and Esc or Cancel stops it. Lower the viewport scale or the directions first.");
    float scale = editor_.viewport_scale();
    if (ImGui::SliderFloat("viewport scale", &scale, 0.05f, 1.0f, "%.2f"))
        guarded([&] { editor_.set_viewport_scale(scale); });
    help_marker(
        "the hair is rendered at this fraction of the viewport's pixels (half of it while the camera is dragged)");
    float exposure = editor_.appearance().exposure;
    if (float_slider("exposure", exposure, render_settings_spec(), "exposure", "%.2f stops"))
        edit([&](Appearance& a) { a.exposure = exposure; });
    bool changed = false;
    changed |= choice_combo("tone curve", s, "tone_curve");
    changed |= int_slider("MSAA samples", s, "samples");
    changed |= int_slider("shades a pixel", s, "max_shades");
    help_marker("distinct strands shaded a pixel (render.max_shades): 1 is about 3x faster on llvmpipe");
    int variant = s.xu_variant == XuVariant::Improved ? 0 : 1;
    const char* variants[] = {"improved", "seed"};
    if (ImGui::Combo("xu variant", &variant, variants, 2)) {
        s.xu_variant = variant == 0 ? XuVariant::Improved : XuVariant::Seed;
        changed = true;
    }
    help_marker("xu.variant: improved (least-squares R, TT with compact support, Gauss-Hermite about the exact "
                "product's peak: 0.7% median error against the reference) or seed (Xu et al. 2011 as the seed writes "
                "it: 5.2%); scripts/reports/xu_accuracy.md");
    ImGui::BeginDisabled(s.xu_variant == XuVariant::Improved);
    changed |= int_slider("quadrature m", s, "quadrature_intervals");
    ImGui::EndDisabled();
    changed |= ImGui::Checkbox("background", &s.background);
    changed |= float_slider("ribbon width", s.width_scale, render_settings_spec(), "width_scale", "%.2f");
    changed |= int_slider("reference directions", s, "reference_directions");
    if (changed) guarded([&] { editor_.settings_changed(); });
    budget_control();
}

void Panel::budget_control() {
    ImGui::SliderFloat("error budget", &budget_percent_, 0.0f, 20.0f, "%.1f%%");
    help_marker(
        "render.error_budget: the cheapest configuration (lights, method, shades, m, level of detail, lobes, "
        "multiple scattering, shadow grid) whose probe render (the view at 96 pixels wide) stays within this "
        "relative L1 of the configuration now; one probe render a UI frame. 0 gives the configuration back. "
        "A scene's render.error_budget is applied when the editor opens it (--set render.error_budget=0: not).");
    ImGui::BeginDisabled(budget_.running());
    if (ImGui::Button("Choose within budget"))
        guarded([&] { budget_.start(editor_, double(budget_percent_) / 100.0); });
    ImGui::EndDisabled();
    if (budget_.running()) ImGui::ProgressBar(float(budget_.fraction_done()), ImVec2(-1.0f, 0.0f));
    if (!budget_.line().empty()) ImGui::TextWrapped("%s", budget_.line().c_str());
}

void Panel::lights_section(std::vector<PanelCommand>& commands) {
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader("Lights and environment")) return;
    ImGui::TextWrapped("%s", editor_.lights_description().c_str());
    if (!ImGui::IsAnyItemActive() && !editor_.busy()) light_count_ = editor_.light_count();
    ImGui::BeginDisabled(!editor_.lights_adjustable());
    ImGui::SliderInt("SRBF lights", &light_count_, 1, 128);
    if (ImGui::IsItemDeactivatedAfterEdit()) guarded([&] { editor_.request_light_count(light_count_); });
    ImGui::EndDisabled();
    help_marker("a refit runs in the background (through the fit cache); the old lights render until it is done");
    for (const Editor::JobLine& job : editor_.job_lines()) {
        ImGui::ProgressBar(float(job.fraction), ImVec2(-1.0f, 0.0f), job.text.c_str());
    }
    ImGui::TextUnformatted("environment map (.exr, .hdr)");
    ImGui::SetNextItemWidth(-70.0f);
    ImGui::InputText("##map", &env_path_);
    ImGui::SameLine();
    if (ImGui::Button("Load##map")) {
        std::string path = env_path_;
        commands.push_back([this, path] { editor_.set_environment_map(path); });
    }
    if (!ImGui::IsAnyItemActive()) rotation_ = editor_.environment_rotation();
    // applied when released, like the extinction: each change re-bakes the background and restarts shadowing
    ImGui::SliderFloat("rotation", &rotation_, -180.0f, 180.0f, "%.1f deg");
    if (ImGui::IsItemDeactivatedAfterEdit()) guarded([&] { editor_.set_environment_rotation(rotation_); });
    bool shadows = editor_.shadows().enabled;
    if (ImGui::Checkbox("self-shadowing", &shadows)) guarded([&] { editor_.set_shadows(shadows); });
    help_marker(
        "the effective transmittance of each light through the hair's density (Ren et al. 2010): computed in the "
        "background when the hair or the lights change, never on a parameter edit");
    float extinction = editor_.shadows().extinction;
    float_slider("extinction", extinction, shadow_settings_spec(), "extinction", "%.2f");
    if (ImGui::IsItemDeactivatedAfterEdit()) guarded([&] { editor_.set_shadow_extinction(extinction); });
}

void Panel::hair_section(std::vector<PanelCommand>& commands) {
    if (!ImGui::CollapsingHeader("Hair")) return;
    ImGui::TextWrapped("%s: %zu strands, %zu segments", editor_.hair_description().c_str(),
                       editor_.scene().hair.strand_count(), editor_.scene().hair.segment_count());
    ImGui::TextUnformatted("hair file (.hair, .data)");
    ImGui::SetNextItemWidth(-70.0f);
    ImGui::InputText("##hair", &hair_path_);
    ImGui::SameLine();
    const HairOptions options = hair_options_;
    if (ImGui::Button("Load##hair")) {
        std::string path = hair_path_;
        commands.push_back([this, path, options] { editor_.load_hair(with_hair_options({{"file", path}}, options)); });
    }
    ImGui::Combo("style", &style_, kStyles, 5);
    ImGui::SliderInt("strands", &strands_, 100, 50000);
    ImGui::SliderInt("segments", &segments_, 2, 64);
    if (ImGui::Button("Generate")) {
        nlohmann::json hair = editor_.hair_json();
        nlohmann::json p = hair.value("procedural", nlohmann::json::object());
        p["style"] = kStyles[style_];
        p["strands"] = strands_;
        p["segments"] = segments_;
        commands.push_back([this, p, options] { editor_.load_hair(with_hair_options({{"procedural", p}}, options)); });
    }
    ImGui::SameLine();
    ImGui::TextDisabled("new strands clear the undo history");
    const bool from_file = editor_.hair_json().contains("file");
    hair_options_controls(from_file);
    if (ImGui::Button("Apply##hair options")) {
        nlohmann::json hair = editor_.hair_json();
        commands.push_back([this, hair, options] { editor_.load_hair(with_hair_options(hair, options)); });
    }
    help_marker("rebuilds the current hair with the seating and children above (Load and Generate use them too)");
}

// hair.up_axis .. hair.thickness (a file's seating) and hair.children.*; values are checked when applied.
void Panel::hair_options_controls(bool from_file) {
    HairOptions& o = hair_options_;
    if (ImGui::TreeNode("Seating (hair files)")) {
        if (!from_file) ImGui::TextDisabled("procedural hair grows on the head: these apply to a file");
        const char* axes[] = {"y", "z"};
        ImGui::Combo("up axis", &o.up_axis, axes, 2);
        const char* placements[] = {"auto (roots on the head)", "none (as the file gives it)"};
        ImGui::Combo("placement", &o.placement, placements, 2);
        help_marker("auto fits the file's roots onto the head (one uniform scale and a move); none keeps its "
                    "coordinates, times the scale");
        ImGui::DragFloat3("rotation (deg)", o.rotation_deg, 1.0f, -360.0f, 360.0f, "%.0f");
        help_marker("XYZ Euler angles about the origin, x first, after the up axis");
        ImGui::DragFloat3("offset", o.offset, 0.05f, -1000.0f, 1000.0f, "%.2f");
        ImGui::DragFloat("scale", &o.scale, 0.01f, 0.001f, 1000.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
        help_marker("with auto placement a factor on the fit about the head's centre; with none a change of units");
        ImGui::DragFloat("thickness", &o.thickness, 0.001f, 0.0f, 2.0f, "%.3f");
        help_marker("every fibre's diameter in world units; 0 keeps the file's (scaled with it)");
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("Children")) {
        ImGui::SliderInt("children a guide", &o.children, 0, 64);
        ImGui::SliderFloat("spread radius", &o.child_radius, 0.01f, 5.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
        help_marker("world units: children's roots lie in this disc around their guide's");
        ImGui::SliderFloat("jitter", &o.jitter, 0.0f, 2.0f, "%.2f");
        help_marker("world units: a child drifts from its offset by up to this at the tip");
        ImGui::SliderFloat("clump", &o.clump, 0.0f, 1.0f, "%.2f");
        help_marker("1: children meet their guide at the tip");
        ImGui::SliderFloat("length variation", &o.length_variation, 0.0f, 0.9f, "%.2f");
        ImGui::InputInt("seed##children", &o.child_seed);
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("Variation")) {
        ImGui::SliderFloat("melanin +-", &o.variation_melanin, 0.0f, 0.9f, "%.2f");
        help_marker("each strand's sigma_a times a seeded factor in [1 - amount, 1 + amount]");
        ImGui::SliderFloat("beta_R +-", &o.variation_beta_R, 0.0f, 0.9f, "%.2f");
        help_marker("each strand's highlight width times a seeded factor in [1 - amount, 1 + amount]");
        ImGui::InputInt("seed##variation", &o.variation_seed);
        ImGui::TreePop();
    }
    if (ImGui::TreeNode("Root-to-tip gradient")) {
        ImGui::SliderFloat("melanin at the tip", &o.gradient_melanin, 0.05f, 20.0f, "%.2fx",
                           ImGuiSliderFlags_Logarithmic);
        help_marker("sigma_a times this at the tip, 1 at the start, geometric between: below 1 lighter tips");
        ImGui::SliderFloat("beta_R at the tip", &o.gradient_beta_R, 0.1f, 10.0f, "%.2fx", ImGuiSliderFlags_Logarithmic);
        help_marker("the highlight's width times this at the tip");
        ImGui::SliderFloat("start", &o.gradient_start, 0.0f, 0.95f, "%.2f");
        help_marker("where along the strand (root 0, tip 1) the gradient begins");
        ImGui::TreePop();
    }
}

void Panel::paint_section() {
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader("Paint")) return;
    ImGui::Checkbox("paint mode (P)", &editor_.paint_mode);
    help_marker("left drag paints where the brush touches the strands (their points' sigma_a and beta_R scales, fading "
                "across the brush and along the strand); right drag orbits; the circle shows the brush");
    Brush& b = editor_.brush;
    ImGui::SliderFloat("radius", &b.radius_px, 2.0f, 100.0f, "%.0f px");
    ImGui::Checkbox("colour", &b.paint_colour);
    ImGui::SameLine();
    ImGui::Checkbox("highlight width", &b.paint_highlight);
    ImGui::DragFloat3("sigma_a scale", &b.sigma_a_scale.x, 0.01f, kMinSigmaScale, kMaxSigmaScale, "%.2f",
                      ImGuiSliderFlags_AlwaysClamp);
    float eu = float(brush_melanin_.eumelanin), pheo = float(brush_melanin_.pheomelanin);
    bool changed = ImGui::SliderFloat("brush eumelanin", &eu, 0.0f, 10.0f, "%.2f");
    changed |= ImGui::SliderFloat("brush pheomelanin", &pheo, 0.0f, 10.0f, "%.2f");
    if (changed) {
        // the scale that turns the scene's sigma_a into this melanin's
        brush_melanin_ = {eu, pheo};
        std::array<double, 3> target = sigma_a_from_melanin(brush_melanin_);
        const std::array<double, 3>& scene = editor_.appearance().params.sigma_a;
        for (int c = 0; c < 3; ++c)
            b.sigma_a_scale[c] =
                std::clamp(float(target[size_t(c)] / std::max(scene[size_t(c)], 1e-6)), kMinSigmaScale, kMaxSigmaScale);
    }
    ImGui::SliderFloat("beta_R scale", &b.beta_R_scale, kMinBetaScale, kMaxBetaScale, "%.2f",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("strength", &b.strength, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("falloff", &b.falloff, 0.0f, 1.0f, "%.2f");
    help_marker("the outer fraction of the radius over which a dab fades to nothing (0: a hard edge)");
    ImGui::Checkbox("erase", &b.erase);
    help_marker("strokes move the paint back toward unpainted (the scene's sigma_a and beta_R)");
    float mask[2] = {b.mask_from, b.mask_to};
    if (ImGui::DragFloat2("root .. tip", mask, 0.01f, 0.0f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp) &&
        mask[0] < mask[1])
        b.mask_from = mask[0], b.mask_to = mask[1];
    help_marker("paint only the part of each strand between these fractions of its length, root 0 to tip 1");
    if (ImGui::Button("only tips")) b.mask_from = 0.6f, b.mask_to = 1.0f;
    ImGui::SameLine();
    if (ImGui::Button("only roots")) b.mask_from = 0.0f, b.mask_to = 0.4f;
    ImGui::SameLine();
    if (ImGui::Button("whole strand")) b.mask_from = 0.0f, b.mask_to = 1.0f;
    if (ImGui::Button("Clear paint")) {
        // every point unpainted (the scene's hair.gradient and hair.variation stay)
        edit([&](Appearance& a) { a.paint = initial_paint({}, editor_.scene().hair.points.size()); });
        editor_.commit_edit();
    }
}

void Panel::files_section(std::vector<PanelCommand>& commands, const ProgressFn& progress) {
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader("Presets and screenshots")) return;
    ImGui::TextUnformatted("preset (.json)");
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputText("##preset", &preset_path_);
    if (ImGui::Button("Save preset")) {
        std::string path = preset_path_;
        commands.push_back([this, path] { editor_.save_preset(path); });
    }
    ImGui::SameLine();
    if (ImGui::Button("Load preset")) {
        std::string path = preset_path_;
        commands.push_back([this, path] {
            editor_.load_preset(path);
            melanin_synced_ = false;
        });
    }
    ImGui::TextUnformatted("screenshot (.png, .exr), rendered offscreen without the panel");
    ImGui::SetNextItemWidth(-1.0f);
    ImGui::InputText("##screenshot", &screenshot_path_);
    ImGui::InputInt2("size", screenshot_size_);
    if (ImGui::Button("Screenshot")) {
        std::string path = screenshot_path_;
        int w = screenshot_size_[0], h = screenshot_size_[1];
        commands.push_back([this, path, w, h, progress] { editor_.screenshot(path, w, h, progress); });
    }
}

void Panel::messages_section() {
    if (editor_.messages().empty()) return;
    ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    if (!ImGui::CollapsingHeader("Messages")) return;
    const std::vector<std::string>& m = editor_.messages();
    for (size_t i = m.size() > 8 ? m.size() - 8 : 0; i < m.size(); ++i) ImGui::TextWrapped("%s", m[i].c_str());
    if (ImGui::Button("Clear messages")) editor_.clear_messages();
}

} // namespace hairshade
