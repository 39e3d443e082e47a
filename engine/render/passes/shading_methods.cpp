// The method uniforms and the slicing of the lights or directions into additive passes.
#include "render/passes/shading_methods.h"

#include <algorithm>
#include <string>

#include "hs_bindings.glsl"
#include "input_error.h"

namespace hairshade {

GlProgram& MethodPrograms::get(ShadingMethod m, int quadrature_intervals, bool table_needs_xu, bool dual,
                               XuVariant variant) {
    if (m == ShadingMethod::Reference) return reference_.get();
    if (m == ShadingMethod::KajiyaKay) return kajiya_kay_.get();
    const size_t d = dual ? 1 : 0;
    if (m == ShadingMethod::Directional) {
        if (!directional_[d])
            directional_[d] = std::make_unique<LazyProgram>(vertex_, fragment_,
                                                            dual ? std::vector<std::string>{"HS_DIRECTIONAL", "HS_DUAL"}
                                                                 : std::vector<std::string>{"HS_DIRECTIONAL"});
        return directional_[d]->get();
    }
    if (m == ShadingMethod::Table && !table_needs_xu) {
        if (!table_[d])
            table_[d] = std::make_unique<LazyProgram>(vertex_, fragment_,
                                                      dual ? std::vector<std::string>{"HS_TABLE", "HS_DUAL"}
                                                           : std::vector<std::string>{"HS_TABLE"});
        return table_[d]->get();
    }
    bool table = m == ShadingMethod::Table;
    bool improved = variant == XuVariant::Improved;
    int i = improved ? 0 : std::min(std::max(quadrature_intervals, 1), kMaxQuadratureIntervals);
    std::unique_ptr<LazyProgram>& program = (table ? table_xu_ : xu_)[d][size_t(i)];
    if (!program) {
        std::vector<std::string> defines{improved ? std::string("HS_XU_IMPROVED") : "HS_XU_M " + std::to_string(i)};
        if (table) defines.insert(defines.begin(), {"HS_TABLE", "HS_TABLE_XU"});
        if (dual) defines.push_back("HS_DUAL");
        program = std::make_unique<LazyProgram>(vertex_, fragment_, defines);
    }
    return program->get();
}

void set_method_uniforms(GlProgram& p, const FrameContext& f, const GpuScene& scene) {
    const RenderSettings& s = f.settings;
    p.set("u_lobe_gains", scattering_gains(s));
    p.set("u_dual_gain", energy_scale(s)); // programs without HS_DUAL have no such uniform: a no-op
    p.set("u_head_albedo", scene.head.albedo());
    p.set("u_quadrature_intervals", s.quadrature_intervals);
    p.set("u_xu_fit_axes", scene.fibre.fit_axes());
    const std::vector<glm::vec2>& split = scene.fibre.fit_split();
    for (size_t l = 0; l < split.size(); ++l) p.set(("u_xu_fit_split[" + std::to_string(l) + "]").c_str(), split[l]);
    p.set("u_shadows", s.shadows ? 1 : 0);
    p.set("u_view", s.view == RenderView::Transmittance ? 1 : 0);
    double power = shades_srbf_lights(s.method) ? scene.lights.light_power() : scene.lights.direction_power();
    if (s.method == ShadingMethod::Table) {
        // a new texture after an edit (or a variant switch): bound here
        scene.conv_table.ensure_built(scene.textures, scene.fibre, s.xu_variant);
        glActiveTexture(GLenum(GL_TEXTURE0 + HS_UNIT_CONV_TABLE));
        glBindTexture(GL_TEXTURE_3D, scene.conv_table.get());
    }
    p.set("u_inverse_power", power > 0.0 ? float(1.0 / power) : 0.0f);
    scene.shadows.set_uniforms(p);
}

void ShadingSlices::run(GlProgram& p, FrameContext& f, const GpuScene& scene, int shades,
                        const std::function<void(int)>& draw) {
    const RenderSettings& s = f.settings;
    Plan pl = plan(f, scene, shades);
    bool xu = pl.lights;
    int total = pl.total, chunk = pl.chunk;
    int slices = std::max(1, (total + chunk - 1) / chunk);
    if (f.warming) slices = std::min(slices, 2);
    if (slices > 1 && s.path == ShadingPath::Forward && !s.depth_prepass)
        throw InputError("this many lights or directions take " + std::to_string(slices) +
                         " additive shading passes, which need the depth pre-pass on the forward path");
    if (timers_.size() < size_t(slices)) timers_.resize(size_t(slices));
    for (int slice = 0; slice < slices; ++slice) {
        int first = slice * chunk, count = std::max(0, std::min(chunk, total - first));
        set_range(p, pl, first, count);
        if (slice == 1) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ONE);
        }
        timers_[size_t(slice)].begin(f.timed);
        draw(slice);
        timers_[size_t(slice)].end();
        if (f.progress && (!xu || slices > 1) && !f.warming) { // a frame of several passes can take minutes
            glFinish();
            f.progress(xu ? "lights" : "directions",
                       total > 0 ? double(std::min((slice + 1) * chunk, total)) / double(total) : 1.0);
        }
    }
    glDisable(GL_BLEND);
    f.stats.shading_passes = slices;
}

ShadingSlices::Plan ShadingSlices::plan(const FrameContext& f, const GpuScene& scene, int shades) {
    const RenderSettings& s = f.settings;
    Plan pl;
    pl.lights = s.method != ShadingMethod::Reference;
    pl.total = int(pl.lights ? scene.lights.light_count() : scene.lights.direction_count());
    int budget =
        s.pass_items > 0 ? s.pass_items : loop_budget_items(s.method, s.quadrature_intervals, shades, s.shadows);
    pl.chunk = pl.lights ? budget : std::min(std::max(1, s.reference_chunk), budget);
    return pl;
}

void ShadingSlices::set_range(GlProgram& p, const Plan& plan, int first, int count) {
    p.set(plan.lights ? "u_light_first" : "u_direction_first", first);
    p.set(plan.lights ? "u_light_count" : "u_direction_count", count);
}

double ShadingSlices::take_ms() {
    double ms = 0.0;
    for (PassTimer& t : timers_) ms += t.take_ms();
    return ms;
}

} // namespace hairshade
