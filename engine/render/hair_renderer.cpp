// HairRenderer: GL resources and the passes of one frame (DESIGN §6).
#include "render/hair_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include <glm/gtc/matrix_inverse.hpp>

#include "approx/xu_tables.h"
#include "glsl_mirror.h"
#include "gpu/gl_objects.h"
#include "gpu/gl_program.h"
#include "input_error.h"
#include "render/fibre_block.h"
#include "render/gpu_layout.h"

namespace hairshade {

ShadingMethod parse_method(const std::string& name) {
    if (name == "xu") return ShadingMethod::Xu;
    if (name == "reference") return ShadingMethod::Reference;
    throw InputError("unknown shading method '" + name + "' (known: xu, reference)");
}

const char* method_name(ShadingMethod m) { return m == ShadingMethod::Xu ? "xu" : "reference"; }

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
    double cost = method == ShadingMethod::Xu ? 300.0 * std::max(1, quadrature_intervals) : (shadows ? 150.0 : 80.0);
    return std::max(1, int(kLoopLimit / (kSafety * cost * std::max(1, shades))));
}

int parse_tone_curve(const std::string& name) {
    if (name == "clamp") return sl::HS_TONEMAP_CLAMP;
    if (name == "reinhard") return sl::HS_TONEMAP_REINHARD;
    if (name == "aces") return sl::HS_TONEMAP_ACES;
    throw InputError("unknown tone curve '" + name + "' (known: clamp, reinhard, aces)");
}

namespace {

template <class T>
void upload_ssbo(GlBuffer& buffer, const std::vector<T>& data) {
    if (!buffer) buffer = GlBuffer(gl_create_buffer());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffer.get());
    // an empty buffer is not bindable as storage: keep one element
    size_t bytes = std::max<size_t>(data.size() * sizeof(T), sizeof(T));
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(bytes), data.empty() ? nullptr : data.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

GlTexture table_texture_2d(const std::vector<glm::vec3>& texels, int w, int h) {
    GlTexture t(gl_create_texture());
    glBindTexture(GL_TEXTURE_2D, t.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, w, h, 0, GL_RGB, GL_FLOAT, texels.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    return t;
}

// GL_TIME_ELAPSED around one pass, read after the frame.
struct PassTimer {
    GlQuery query;
    bool enabled = false;
    void begin() {
        if (!enabled) return;
        if (!query) query = GlQuery(gl_create_query());
        glBeginQuery(GL_TIME_ELAPSED, query.get());
    }
    void end() {
        if (enabled) glEndQuery(GL_TIME_ELAPSED);
    }
    double ms() const {
        if (!enabled || !query) return 0.0;
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query.get(), GL_QUERY_RESULT, &ns);
        return double(ns) * 1e-6;
    }
};

} // namespace

struct HairRenderer::Impl {
    // programs, compiled on first use: the pass x method variants
    std::unique_ptr<GlProgram> visibility, depth_only, background, display;
    std::unique_ptr<GlProgram> deferred[2], forward[2]; // [0] xu, [1] reference

    GlVertexArray vao{gl_create_vertex_array()};
    GlBuffer points, segments, strands, lights, directions; // segments: the index buffer
    size_t segment_count = 0, light_count = 0, direction_count = 0;
    // level of detail: the index buffer holds the strands in a fixed random order, so that its first
    // segments_before[k] segments are k strands spread over the whole hair
    std::vector<size_t> segments_before;
    float median_radius = 0.0f;
    Bounds hair_bounds;
    size_t frame_segments = 0; // drawn this frame
    float frame_width_scale = 1.0f;
    GlTexture tex_C, tex_K_TT, tex_K_TRT, tex_environment;
    FibreBlock fiber; // the std140 block of glsl/hair_radiance.glsl

    // targets: MSAA visibility (deferred) or colour (forward) with depth, the linear image, the display image
    int width = 0, height = 0, samples = 0;
    GlRenderbuffer msaa_color, msaa_depth;
    GlTexture vis_tangent, vis_position;
    GlFramebuffer msaa_fbo, visibility_fbo, linear_fbo, display_fbo;
    GlTexture linear_tex, display_tex;

    // self-shadowing: the density pyramid and the transmittance grid (1-texel stand-ins until set)
    GlTexture tex_density, tex_transmittance;
    bool has_shadowing = false;
    size_t shadow_lights = 0;
    glm::vec3 density_origin{0.0f}, grid_origin{0.0f}, grid_dims{1.0f};
    float density_voxel = 1.0f, grid_voxel = 1.0f, extinction = 0.0f;
    int grid_blocks = 1;
    double light_power = 0.0, direction_power = 0.0; // luminance, for the transmittance view

    // picking (strands_in_disc): the strand ids of four samples a pixel, copied out of the visibility target
    std::unique_ptr<GlProgram> strand_ids;
    GlTexture ids_tex;
    GlFramebuffer ids_fbo;
    int ids_width = 0, ids_height = 0;
    bool last_frame_deferred = false;

    bool timer_queries = false;
    PassTimer t_background, t_prepass, t_resolve;
    std::vector<PassTimer> t_shading;

    Impl() {
        upload_tables();
        GLint bits = 0;
        glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
        timer_queries = bits > 0;
        set_environment(Image(2, 1, 3));                // black until told otherwise
        upload_ssbo(points, std::vector<gpu::Point>{}); // every binding valid before the first upload
        upload_ssbo(strands, std::vector<gpu::Strand>{});
        upload_ssbo(lights, std::vector<gpu::Light>{});
        upload_ssbo(directions, std::vector<gpu::Direction>{});
        clear_shadowing();
    }

    static GlTexture texture_3d(GLenum internal, int w, int h, int d, GLenum format, const float* data,
                                GLint min_filter, GLint wrap) {
        GlTexture t(gl_create_texture());
        glBindTexture(GL_TEXTURE_3D, t.get());
        glTexImage3D(GL_TEXTURE_3D, 0, GLint(internal), w, h, d, 0, format, GL_FLOAT, data);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, min_filter);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum axis : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            glTexParameteri(GL_TEXTURE_3D, axis, wrap);
        const float border[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
        return t;
    }

    void clear_shadowing() {
        const float zero = 0.0f, one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        tex_density = texture_3d(GL_R32F, 1, 1, 1, GL_RED, &zero, GL_LINEAR, GL_CLAMP_TO_BORDER);
        tex_transmittance = texture_3d(GL_RGBA16F, 1, 1, 1, GL_RGBA, one, GL_LINEAR, GL_CLAMP_TO_EDGE);
        has_shadowing = false;
        shadow_lights = 0;
    }

    void set_shadowing(const DensityVolume& volume, const TransmittanceGrid& grid, float sigma) {
        GLint max_3d = 0;
        glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_3d);
        int blocks = std::max(1, (grid.lights + 3) / 4);
        glm::ivec3 stacked(grid.dims.x, grid.dims.y, grid.dims.z * blocks);
        if (std::max({volume.dims.x, volume.dims.y, volume.dims.z, stacked.x, stacked.y, stacked.z}) > max_3d)
            throw InputError("self-shadowing needs 3D textures of " +
                             std::to_string(std::max(stacked.z, volume.dims.x)) +
                             " texels a side, more than this GL's GL_MAX_3D_TEXTURE_SIZE (" + std::to_string(max_3d) +
                             "): use fewer lights or a coarser shadows.resolution");
        // the density pyramid, every level as DensityVolume holds it
        tex_density = texture_3d(GL_R32F, volume.dims.x, volume.dims.y, volume.dims.z, GL_RED, volume.levels[0].data(),
                                 GL_LINEAR_MIPMAP_LINEAR, GL_CLAMP_TO_BORDER);
        for (int l = 1; l < volume.level_count(); ++l) {
            glm::ivec3 d = volume.level_dims(l);
            glTexImage3D(GL_TEXTURE_3D, l, GL_R32F, d.x, d.y, d.z, 0, GL_RED, GL_FLOAT,
                         volume.levels[size_t(l)].data());
        }
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, volume.level_count() - 1);
        // the transmittance: four lights a texel, light j in z block j / 4 (1 past the last light)
        std::vector<float> texels(size_t(stacked.x) * stacked.y * stacked.z * 4, 1.0f);
        for (int b = 0; b < blocks; ++b)
            for (int z = 0; z < grid.dims.z; ++z)
                for (int y = 0; y < grid.dims.y; ++y)
                    for (int x = 0; x < grid.dims.x; ++x)
                        for (int c = 0; c < 4 && 4 * b + c < grid.lights; ++c)
                            texels[((size_t(b * grid.dims.z + z) * stacked.y + y) * stacked.x + x) * 4 + c] =
                                grid.at(x, y, z, 4 * b + c);
        tex_transmittance = texture_3d(GL_RGBA16F, stacked.x, stacked.y, stacked.z, GL_RGBA, texels.data(), GL_LINEAR,
                                       GL_CLAMP_TO_EDGE);
        density_origin = volume.origin, density_voxel = volume.voxel, extinction = sigma;
        grid_origin = grid.origin, grid_dims = glm::vec3(grid.dims), grid_voxel = grid.voxel, grid_blocks = blocks;
        shadow_lights = size_t(grid.lights);
        has_shadowing = true;
    }

    static GlProgram& lazily(std::unique_ptr<GlProgram>& p, const char* vs, const char* fs,
                             std::vector<std::string> defines = {}) {
        if (!p) p = std::make_unique<GlProgram>(vs, fs, defines); // samplers: layout(binding = HS_UNIT_*)
        return *p;
    }

    GlProgram& shading_program(bool deferred_path, ShadingMethod m) {
        int i = m == ShadingMethod::Reference;
        std::vector<std::string> defines;
        if (i) defines.push_back("HS_REFERENCE");
        GlProgram& p = deferred_path ? lazily(deferred[i], "fullscreen.vert", "hair_deferred.frag", defines)
                                     : lazily(forward[i], "hair_ribbon.vert", "hair_forward.frag", defines);
        return p;
    }

    void upload_tables() {
        const XuTables& t = xu_tables();
        tex_C = GlTexture(gl_create_texture());
        glBindTexture(GL_TEXTURE_2D_ARRAY, tex_C.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, sl::HS_CK_SIGMA_SIZE, sl::HS_CK_PHI_SIZE, sl::HS_CK_ORDERS, 0,
                     GL_RED, GL_FLOAT, t.ck.data());
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        tex_K_TT = table_texture_2d(t.k_tt, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE);
        tex_K_TRT = table_texture_2d(t.k_trt, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE);
    }

    void set_environment(const Image& img) {
        if (img.channels != 3 || img.width < 1 || img.height < 1)
            throw std::invalid_argument("environment image must be RGB");
        tex_environment = GlTexture(gl_create_texture());
        glBindTexture(GL_TEXTURE_2D, tex_environment.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        // row 0 (the zenith) first: texture t = 0 is the top, as hs_equirect_uv expects
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, img.width, img.height, 0, GL_RGB, GL_FLOAT, img.pixels.data());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }

    void ensure_targets(int w, int h, int s) {
        if (w == width && h == height && s == samples && msaa_fbo) return;
        width = w, height = h, samples = s;
        msaa_color = GlRenderbuffer(gl_create_renderbuffer());
        glBindRenderbuffer(GL_RENDERBUFFER, msaa_color.get());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA32F, w, h);
        msaa_depth = GlRenderbuffer(gl_create_renderbuffer());
        glBindRenderbuffer(GL_RENDERBUFFER, msaa_depth.get());
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT32F, w, h);
        msaa_fbo = GlFramebuffer(gl_create_framebuffer());
        glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo.get());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color.get());
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth.get());
        check_framebuffer("multisampled colour target");
        vis_tangent = multisample_texture(GL_RGBA32F, w, h, s);
        vis_position = multisample_texture(GL_RGBA32F, w, h, s);
        visibility_fbo = GlFramebuffer(gl_create_framebuffer());
        glBindFramebuffer(GL_FRAMEBUFFER, visibility_fbo.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, vis_tangent.get(), 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D_MULTISAMPLE, vis_position.get(), 0);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth.get());
        const GLenum both[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glDrawBuffers(2, both);
        check_framebuffer("visibility target");
        linear_tex = make_target_texture(GL_RGBA32F, w, h);
        linear_fbo = attach_texture(linear_tex, "linear target");
        display_tex = make_target_texture(GL_RGBA8, w, h);
        display_fbo = attach_texture(display_tex, "display target");
    }

    static GlTexture multisample_texture(GLenum format, int w, int h, int s) {
        GlTexture t(gl_create_texture());
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.get());
        glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, s, format, w, h, GL_TRUE);
        return t;
    }

    static GlTexture make_target_texture(GLenum format, int w, int h) {
        GlTexture t(gl_create_texture());
        glBindTexture(GL_TEXTURE_2D, t.get());
        glTexStorage2D(GL_TEXTURE_2D, 1, format, w, h);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        return t;
    }

    static GlFramebuffer attach_texture(const GlTexture& t, const char* what) {
        GlFramebuffer f(gl_create_framebuffer());
        glBindFramebuffer(GL_FRAMEBUFFER, f.get());
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.get(), 0);
        check_framebuffer(what);
        return f;
    }

    static void check_framebuffer(const char* what) {
        GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE)
            throw InputError(std::string("the GL driver cannot make the ") + what + " (framebuffer status 0x" + [&] {
                char b[16];
                std::snprintf(b, sizeof b, "%04x", status);
                return std::string(b);
            }() + ")");
    }

    // warming: one segment only. llvmpipe compiles a shader variant at its first draw, which would
    // otherwise land in the first frame's timings.
    bool warming = false;
    void draw_ribbons() {
        size_t n = warming ? std::min<size_t>(frame_segments, 1) : frame_segments;
        if (n) glDrawElements(GL_TRIANGLES, GLsizei(6 * n), GL_UNSIGNED_INT, nullptr);
    }
    void draw_fullscreen() {
        if (warming) glScissor(0, 0, 1, 1), glEnable(GL_SCISSOR_TEST);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisable(GL_SCISSOR_TEST);
    }

    // The frame, after a warm-up of the same passes when the targets or the method are new.
    std::tuple<int, int, int, int, int, bool> warmed_key{-1, -1, -1, -1, -1, false};
    FrameStats render(const Camera& cam, const RenderSettings& s, const ProgressFn& progress) {
        std::tuple<int, int, int, int, int, bool> key{s.width,       s.height,    s.samples,
                                                      int(s.method), int(s.path), s.depth_prepass};
        if (key != warmed_key) {
            warming = true;
            try {
                render_frame(cam, s, progress);
            } catch (...) {
                warming = false;
                throw;
            }
            warming = false;
            warmed_key = key;
        }
        return render_frame(cam, s, progress);
    }

    // With settings.time_passes: waits for the GPU and returns the wall time since the last mark.
    std::chrono::steady_clock::time_point last_mark;
    double wall_mark(const RenderSettings& s) {
        if (!s.time_passes) return 0.0;
        glFinish();
        auto now = std::chrono::steady_clock::now();
        double ms = std::chrono::duration<double, std::milli>(now - last_mark).count();
        last_mark = now;
        return ms;
    }

    FrameStats render_frame(const Camera& cam, const RenderSettings& s, const ProgressFn& progress) {
        auto start = std::chrono::steady_clock::now();
        check_settings(s);
        GLint max_samples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        int samples = std::clamp(s.samples, 1, std::max(1, int(max_samples)));
        ensure_targets(s.width, s.height, samples);
        FrameStats stats;
        stats.samples = samples;
        stats.gpu_timed = timer_queries;
        for (PassTimer* t : {&t_background, &t_prepass, &t_resolve}) t->enabled = timer_queries;

        choose_level_of_detail(cam, s, stats);
        View v{cam, cam.projection(float(s.width) / float(s.height)) * cam.view()};
        glViewport(0, 0, s.width, s.height);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        bind_resources();
        last_mark = std::chrono::steady_clock::now();

        bool deferred_path = s.path == ShadingPath::Deferred;
        last_frame_deferred = deferred_path;
        if (deferred_path)
            visibility_passes(v, s, stats, progress);
        else
            forward_passes(v, s, stats, progress);

        // display encoding of the linear image
        t_resolve.begin();
        glBindFramebuffer(GL_FRAMEBUFFER, display_fbo.get());
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        GlProgram& d = lazily(display, "fullscreen.vert", "display.frag");
        d.use();
        // the transmittance view shows its values as they are, clamped to [0, 1]
        d.set("u_exposure", s.view == RenderView::Transmittance ? 0.0f : s.exposure);
        d.set("u_tone_curve", s.view == RenderView::Transmittance ? parse_tone_curve("clamp") : s.tone_curve);
        draw_fullscreen();
        t_resolve.end();
        glFinish();
        stats.resolve_wall_ms += wall_mark(s);

        stats.background_ms = t_background.ms();
        stats.prepass_ms = t_prepass.ms();
        for (int pass = 0; pass < stats.shading_passes; ++pass) stats.shading_ms += t_shading[size_t(pass)].ms();
        stats.resolve_ms = t_resolve.ms();
        stats.gpu_ms = stats.background_ms + stats.prepass_ms + stats.shading_ms + stats.resolve_ms;
        GLenum err = glGetError();
        if (err != GL_NO_ERROR) throw std::runtime_error("GL error 0x" + std::to_string(err) + " during the frame");
        stats.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return stats;
    }

    // The strands this frame draws: all, or with settings.lod_min_width_px a subset widened by its inverse
    // fraction when the median fibre is thinner than that on screen (at the hair's centre).
    void choose_level_of_detail(const Camera& cam, const RenderSettings& s, FrameStats& stats) {
        size_t strands = segments_before.empty() ? 0 : segments_before.size() - 1;
        float view_height = cam.orthographic ? cam.ortho_height
                                             : 2.0f * glm::length(hair_bounds.center() - cam.eye_position()) *
                                                   std::tan(glm::radians(cam.fov_deg) * 0.5f);
        stats.fibre_width_px = 2.0f * median_radius * s.width_scale * float(s.height) / std::max(view_height, 1e-12f);
        float fraction = 1.0f;
        if (s.lod_min_width_px > 0.0f && strands > 0)
            fraction = std::clamp(stats.fibre_width_px / s.lod_min_width_px,
                                  std::clamp(s.lod_min_fraction, 1e-4f, 1.0f), 1.0f);
        size_t drawn = std::clamp<size_t>(size_t(std::lround(double(fraction) * double(strands))),
                                          std::min<size_t>(strands, 1), strands);
        stats.strands_drawn = drawn;
        stats.lod_fraction = strands ? float(double(drawn) / double(strands)) : 1.0f;
        frame_segments = strands ? segments_before[drawn] : 0;
        frame_width_scale = s.width_scale / stats.lod_fraction;
    }

    struct View {
        const Camera& camera;
        glm::mat4 view_projection;
    };

    void check_settings(const RenderSettings& s) const {
        if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
            throw InputError("image size must be 1 .. 16384 on each side (got " + std::to_string(s.width) + "x" +
                             std::to_string(s.height) + ")");
        if (s.quadrature_intervals < 2 || s.quadrature_intervals > 8)
            throw InputError("quadrature_intervals must be 2 .. 8 (got " + std::to_string(s.quadrature_intervals) +
                             ")");
        if (s.method == ShadingMethod::Reference && direction_count == 0)
            throw InputError("the reference method needs the environment's directions");
        if (s.shadows && !has_shadowing)
            throw InputError("self-shadowing is on but no transmittance has been computed for this hair");
        if (s.shadows && s.method == ShadingMethod::Xu && shadow_lights != light_count)
            throw InputError("the self-shadowing transmittance was computed for " + std::to_string(shadow_lights) +
                             " lights, but " + std::to_string(light_count) +
                             " are set: recompute it when the lights change");
        if (s.view == RenderView::Transmittance && !s.shadows)
            throw InputError("the transmittance view needs self-shadowing on (shadows.enabled)");
        if (s.method == ShadingMethod::Reference && s.path == ShadingPath::Forward && !s.depth_prepass)
            throw InputError("the reference method sums passes and needs the depth pre-pass");
    }

    void bind_resources() {
        glBindVertexArray(vao.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_POINTS, points.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_STRANDS, strands.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_LIGHTS, lights.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, HS_BINDING_DIRECTIONS, directions.get());
        glBindBufferBase(GL_UNIFORM_BUFFER, HS_BINDING_FIBER, fiber.buffer());
        struct Unit {
            int unit;
            GLenum target;
            GLuint texture;
        };
        const Unit units[] = {{HS_UNIT_TABLE_C, GL_TEXTURE_2D_ARRAY, tex_C.get()},
                              {HS_UNIT_TABLE_K_TT, GL_TEXTURE_2D, tex_K_TT.get()},
                              {HS_UNIT_TABLE_K_TRT, GL_TEXTURE_2D, tex_K_TRT.get()},
                              {HS_UNIT_ENVIRONMENT, GL_TEXTURE_2D, tex_environment.get()},
                              {HS_UNIT_LINEAR, GL_TEXTURE_2D, linear_tex.get()},
                              {HS_UNIT_VISIBILITY_TANGENT, GL_TEXTURE_2D_MULTISAMPLE, vis_tangent.get()},
                              {HS_UNIT_VISIBILITY_POSITION, GL_TEXTURE_2D_MULTISAMPLE, vis_position.get()},
                              {HS_UNIT_DENSITY, GL_TEXTURE_3D, tex_density.get()},
                              {HS_UNIT_TRANSMITTANCE, GL_TEXTURE_3D, tex_transmittance.get()}};
        for (const Unit& u : units) {
            glActiveTexture(GLenum(GL_TEXTURE0 + u.unit));
            glBindTexture(u.target, u.texture);
        }
    }

    void set_view_uniforms(GlProgram& p, const View& v, const RenderSettings& s) {
        p.set("u_view_projection", v.view_projection);
        p.set("u_inverse_view_projection", glm::inverse(v.view_projection));
        p.set("u_camera_position", v.camera.eye_position());
        p.set("u_camera_forward", v.camera.forward());
        p.set("u_orthographic", v.camera.orthographic ? 1 : 0);
        p.set("u_width_scale", frame_width_scale);
        p.set("u_viewport", glm::vec2(float(s.width), float(s.height)));
    }

    void set_method_uniforms(GlProgram& p, const RenderSettings& s) {
        p.set("u_lobe_gains", s.lobe_gains);
        p.set("u_quadrature_intervals", s.quadrature_intervals);
        p.set("u_shadows", s.shadows ? 1 : 0);
        p.set("u_view", s.view == RenderView::Transmittance ? 1 : 0);
        double power = s.method == ShadingMethod::Xu ? light_power : direction_power;
        p.set("u_inverse_power", power > 0.0 ? float(1.0 / power) : 0.0f);
        p.set("u_density_origin", density_origin);
        p.set("u_density_voxel", density_voxel);
        p.set("u_extinction", extinction);
        p.set("u_grid_origin", grid_origin);
        p.set("u_grid_dims", grid_dims);
        p.set("u_grid_voxel", grid_voxel);
        p.set("u_grid_blocks", grid_blocks);
    }

    // The slices of the shading work: chunks of the SRBF lights (xu) or of the directions (reference),
    // no larger than the loop budget allows (loop_budget_items) for `shades` shades an invocation.
    int shading_slices(const RenderSettings& s, int shades, int& chunk) const {
        int budget =
            s.pass_items > 0 ? s.pass_items : loop_budget_items(s.method, s.quadrature_intervals, shades, s.shadows);
        int items = int(s.method == ShadingMethod::Xu ? light_count : direction_count);
        chunk = s.method == ShadingMethod::Xu ? budget : std::min(std::max(1, s.reference_chunk), budget);
        int slices = std::max(1, (items + chunk - 1) / chunk);
        return warming ? std::min(slices, 2) : slices;
    }

    // Runs the shading slices with `draw`; slices after the first add to the target.
    template <class Draw>
    void shading_passes(GlProgram& p, const RenderSettings& s, int shades, FrameStats& stats,
                        const ProgressFn& progress, Draw draw) {
        int chunk = 0, total = int(s.method == ShadingMethod::Xu ? light_count : direction_count);
        int slices = shading_slices(s, shades, chunk);
        if (slices > 1 && s.path == ShadingPath::Forward && !s.depth_prepass)
            throw InputError("this many lights or directions take " + std::to_string(slices) +
                             " additive shading passes, which need the depth pre-pass on the forward path");
        if (t_shading.size() < size_t(slices)) t_shading.resize(size_t(slices));
        for (int slice = 0; slice < slices; ++slice) {
            int first = slice * chunk, count = std::max(0, std::min(chunk, total - first));
            if (s.method == ShadingMethod::Reference) {
                p.set("u_direction_first", first);
                p.set("u_direction_count", count);
            } else {
                p.set("u_light_first", first);
                p.set("u_light_count", count);
            }
            if (slice == 1) {
                glEnable(GL_BLEND);
                glBlendFunc(GL_ONE, GL_ONE);
            }
            PassTimer& t = t_shading[size_t(slice)];
            t.enabled = timer_queries;
            t.begin();
            draw(slice);
            t.end();
            if (progress && s.method == ShadingMethod::Reference && !warming) {
                glFinish();
                progress(std::min((slice + 1) * chunk, total), total);
            }
        }
        glDisable(GL_BLEND);
        stats.shading_passes = slices;
    }

    // Deferred path: the visibility pass (the depth pre-pass, keeping each sample's front strand), then
    // full-screen shading passes into the linear image, one fragment a pixel.
    void visibility_passes(const View& v, const RenderSettings& s, FrameStats& stats, const ProgressFn& progress) {
        glBindFramebuffer(GL_FRAMEBUFFER, visibility_fbo.get());
        const float no_hair[4] = {0.0f, 0.0f, 0.0f, -1.0f}, zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearBufferfv(GL_COLOR, 0, no_hair);
        glClearBufferfv(GL_COLOR, 1, zero);
        glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
        glClear(GL_DEPTH_BUFFER_BIT);
        stats.background_wall_ms = wall_mark(s);

        t_prepass.begin();
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        GlProgram& vis = lazily(visibility, "hair_ribbon.vert", "hair_visibility.frag");
        vis.use();
        set_view_uniforms(vis, v, s);
        draw_ribbons();
        t_prepass.end();
        stats.prepass_wall_ms = wall_mark(s);

        glBindFramebuffer(GL_FRAMEBUFFER, linear_fbo.get());
        glDisable(GL_DEPTH_TEST);
        GlProgram& shade = shading_program(true, s.method);
        shade.use();
        set_view_uniforms(shade, v, s);
        set_method_uniforms(shade, s);
        shade.set("u_samples", stats.samples);
        shade.set("u_max_shades", std::clamp(s.max_shades, 1, stats.samples));
        shading_passes(shade, s, std::clamp(s.max_shades, 1, stats.samples), stats, progress, [&](int slice) {
            shade.set("u_background", slice == 0 && s.background && s.view == RenderView::Shaded ? 1 : 0);
            draw_fullscreen();
        });
        stats.shading_wall_ms = wall_mark(s);
    }

    // Forward path: background, optional depth pre-pass, then the strands shaded per fragment into the
    // MSAA colour target, resolved into the linear image.
    void forward_passes(const View& v, const RenderSettings& s, FrameStats& stats, const ProgressFn& progress) {
        glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo.get());
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        t_background.begin();
        if (s.background) {
            glDisable(GL_DEPTH_TEST);
            GlProgram& b = lazily(background, "fullscreen.vert", "background.frag");
            b.use();
            set_view_uniforms(b, v, s);
            draw_fullscreen();
        }
        t_background.end();
        stats.background_wall_ms = wall_mark(s);

        glEnable(GL_DEPTH_TEST);
        t_prepass.begin();
        if (s.depth_prepass) {
            glDepthFunc(GL_LESS);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            GlProgram& d = lazily(depth_only, "hair_ribbon.vert", "hair_depth.frag");
            d.use();
            set_view_uniforms(d, v, s);
            draw_ribbons();
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        }
        t_prepass.end();
        stats.prepass_wall_ms = wall_mark(s);

        glDepthFunc(s.depth_prepass ? GL_EQUAL : GL_LESS);
        glDepthMask(s.depth_prepass ? GL_FALSE : GL_TRUE);
        GlProgram& shade = shading_program(false, s.method);
        shade.use();
        set_view_uniforms(shade, v, s);
        set_method_uniforms(shade, s);
        shading_passes(shade, s, 1, stats, progress, [&](int) { draw_ribbons(); });
        glDepthMask(GL_TRUE);
        stats.shading_wall_ms = wall_mark(s);

        t_resolve.begin();
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, linear_fbo.get());
        glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        t_resolve.end();
        stats.resolve_wall_ms = wall_mark(s);
    }

    Image read(GLuint fbo, GLenum type) const {
        if (!fbo) throw std::logic_error("no frame rendered yet");
        Image out(width, height, 3);
        std::vector<float> rgba(size_t(width) * height * 4);
        std::vector<unsigned char> bytes(type == GL_UNSIGNED_BYTE ? rgba.size() : 0);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        if (type == GL_FLOAT)
            glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, rgba.data());
        else
            glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
        for (int y = 0; y < height; ++y) // GL's rows go up from the bottom
            for (int x = 0; x < width; ++x)
                for (int c = 0; c < 3; ++c) {
                    size_t i = (size_t(height - 1 - y) * width + x) * 4 + c;
                    out.at(x, y, c) = type == GL_FLOAT ? rgba[i] : float(bytes[i]) / 255.0f;
                }
        return out;
    }
};

HairRenderer::HairRenderer() : impl_(std::make_unique<Impl>()) {}
HairRenderer::~HairRenderer() = default;

void HairRenderer::set_hair(const StrandSet& hair) {
    std::vector<glm::vec3> tangents = strand_tangents(hair);
    std::vector<gpu::Point> points(hair.points.size());
    for (size_t k = 0; k < hair.strand_count(); ++k)
        for (uint32_t i = hair.strand_start[k]; i < hair.strand_start[k + 1]; ++i) {
            points[i].position_radius = glm::vec4(hair.points[i], hair.radius[i]);
            points[i].tangent_strand = glm::vec4(tangents[i], float(k));
        }
    // the strands in a fixed random order (Fisher-Yates over a seeded mt19937) for level of detail
    std::vector<uint32_t> order(hair.strand_count());
    for (size_t k = 0; k < order.size(); ++k) order[k] = uint32_t(k);
    std::mt19937 rng(0x1a2b3c4du);
    for (size_t k = order.size(); k > 1; --k) std::swap(order[k - 1], order[rng() % k]);
    std::vector<uint32_t> indices; // two triangles a segment over vertices 2p + side
    indices.reserve(6 * hair.segment_count());
    impl_->segments_before.assign(1, 0);
    for (uint32_t k : order) {
        for (uint32_t i = hair.strand_start[k]; i + 1 < hair.strand_start[k + 1]; ++i)
            for (uint32_t v : {2 * i, 2 * i + 2, 2 * i + 3, 2 * i, 2 * i + 3, 2 * i + 1}) indices.push_back(v);
        impl_->segments_before.push_back(indices.size() / 6);
    }
    std::vector<gpu::Strand> strands(hair.strand_count());
    for (size_t k = 0; k < strands.size(); ++k) {
        strands[k].modifiers = hair.modifiers[k];
        strands[k].major_axis = glm::vec4(hair.major_axis[k], 0.0f);
    }
    upload_ssbo(impl_->points, points);
    glBindVertexArray(impl_->vao.get());
    if (!impl_->segments) impl_->segments = GlBuffer(gl_create_buffer());
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, impl_->segments.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    upload_ssbo(impl_->strands, strands);
    impl_->segment_count = indices.size() / 6;
    std::vector<float> radii = hair.radius;
    if (!radii.empty()) {
        std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
        impl_->median_radius = radii[radii.size() / 2];
    }
    impl_->hair_bounds = bounds_of(hair);
}

void HairRenderer::set_lights(const std::vector<SrbfLight>& lights) {
    std::vector<gpu::Light> data;
    for (const SrbfLight& l : lights) data.push_back({glm::vec4(l.xi, l.lambda), glm::vec4(l.L, 0.0f)});
    upload_ssbo(impl_->lights, data);
    impl_->light_count = lights.size();
    impl_->light_power = 0.0;
    for (const SrbfLight& l : lights)
        impl_->light_power += double(sl::hs_luminance(l.L)) * double(sl::hs_srbf_integral(l.lambda));
}

void HairRenderer::set_shadowing(const DensityVolume* volume, const TransmittanceGrid* grid, float extinction) {
    if (!volume || !grid) return impl_->clear_shadowing();
    impl_->set_shadowing(*volume, *grid, extinction);
}

void HairRenderer::set_environment(const Image& equirect) { impl_->set_environment(equirect); }

void HairRenderer::set_reference_directions(const std::vector<EnvDirection>& directions) {
    std::vector<gpu::Direction> data;
    for (const EnvDirection& d : directions)
        data.push_back({glm::vec4(d.direction, 0.0f), glm::vec4(d.radiance_solid_angle, 0.0f)});
    upload_ssbo(impl_->directions, data);
    impl_->direction_count = directions.size();
    impl_->direction_power = 0.0;
    for (const EnvDirection& d : directions) impl_->direction_power += double(sl::hs_luminance(d.radiance_solid_angle));
}

void HairRenderer::set_params(const FiberParams& p) { impl_->fiber.set(p); }
size_t HairRenderer::light_count() const { return impl_->light_count; }
size_t HairRenderer::direction_count() const { return impl_->direction_count; }

FrameStats HairRenderer::render(const Camera& camera, const RenderSettings& settings, const ProgressFn& progress) {
    return impl_->render(camera, settings, progress);
}

Image HairRenderer::read_linear() const { return impl_->read(impl_->linear_fbo.get(), GL_FLOAT); }
Image HairRenderer::read_display() const { return impl_->read(impl_->display_fbo.get(), GL_UNSIGNED_BYTE); }

// ---- editor support: modifiers in place, picking strands under a brush ----

void HairRenderer::set_strand_modifiers(const std::vector<glm::vec4>& modifiers) {
    size_t strands = impl_->segments_before.empty() ? 0 : impl_->segments_before.size() - 1;
    if (modifiers.size() != strands)
        throw std::invalid_argument("set_strand_modifiers: " + std::to_string(modifiers.size()) + " modifiers for " +
                                    std::to_string(strands) + " strands");
    if (strands == 0) return;
    // read-modify-write of the modifiers in the strand records, so that the major axes stay as uploaded
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, impl_->strands.get());
    void* mapped = glMapBufferRange(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(strands * sizeof(gpu::Strand)),
                                    GL_MAP_READ_BIT | GL_MAP_WRITE_BIT);
    if (!mapped) {
        glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
        throw std::runtime_error("set_strand_modifiers: the strand buffer cannot be mapped");
    }
    gpu::Strand* records = static_cast<gpu::Strand*>(mapped);
    for (size_t k = 0; k < strands; ++k) records[k].modifiers = modifiers[k];
    glUnmapBuffer(GL_SHADER_STORAGE_BUFFER);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
}

std::vector<uint32_t> HairRenderer::strands_in_disc(float x, float y, float radius) {
    Impl& m = *impl_;
    std::vector<uint32_t> ids;
    if (!m.last_frame_deferred || !m.vis_tangent || m.width < 1 || m.height < 1 || !(radius >= 0.0f)) return ids;
    // the disc's bounding box in GL's rows (bottom-up), clipped to the frame
    int x0 = std::max(0, int(std::floor(x - radius))), x1 = std::min(m.width - 1, int(std::ceil(x + radius)));
    int top = std::max(0, int(std::floor(y - radius))), bottom = std::min(m.height - 1, int(std::ceil(y + radius)));
    if (x0 > x1 || top > bottom) return ids;
    int w = x1 - x0 + 1, h = bottom - top + 1, gl_y0 = m.height - 1 - bottom;
    if (m.ids_width != m.width || m.ids_height != m.height || !m.ids_fbo) {
        m.ids_tex = Impl::make_target_texture(GL_RGBA32F, m.width, m.height);
        m.ids_fbo = Impl::attach_texture(m.ids_tex, "strand id target");
        m.ids_width = m.width, m.ids_height = m.height;
    }
    GlProgram& p = Impl::lazily(m.strand_ids, "fullscreen.vert", "strand_ids.frag");
    p.use();
    p.set("u_samples", m.samples);
    glBindFramebuffer(GL_FRAMEBUFFER, m.ids_fbo.get());
    glViewport(0, 0, m.width, m.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, gl_y0, w, h);
    glBindVertexArray(m.vao.get());
    glActiveTexture(GL_TEXTURE0 + HS_UNIT_VISIBILITY_TANGENT);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, m.vis_tangent.get());
    std::vector<float> rgba(size_t(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (int first = 0; first < m.samples; first += 4) {
        p.set("u_first_sample", first);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glReadPixels(x0, gl_y0, w, h, GL_RGBA, GL_FLOAT, rgba.data());
        for (int row = 0; row < h; ++row)
            for (int col = 0; col < w; ++col) {
                float px = float(x0 + col) + 0.5f,
                      py = float(bottom - row) + 0.5f; // row 0 of the read is the bottom one
                if ((px - x) * (px - x) + (py - y) * (py - y) > radius * radius) continue;
                for (int c = 0; c < 4 && first + c < m.samples; ++c) {
                    float id = rgba[(size_t(row) * w + col) * 4 + c];
                    if (id >= 0.0f) ids.push_back(uint32_t(id));
                }
            }
    }
    glDisable(GL_SCISSOR_TEST);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    return ids;
}

int HairRenderer::frame_width() const { return impl_->width; }
int HairRenderer::frame_height() const { return impl_->height; }

} // namespace hairshade
