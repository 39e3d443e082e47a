// HairRenderer: GL resources and the passes of one frame (DESIGN §6).
#include "render/hair_renderer.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>

#include "approx/xu_tables.h"
#include "glsl_mirror.h"
#include "gpu/gl_objects.h"
#include "gpu/gl_program.h"
#include "input_error.h"
#include "render/gpu_layout.h"

namespace hairshade {

ShadingMethod parse_method(const std::string& name) {
    if (name == "xu") return ShadingMethod::Xu;
    if (name == "reference") return ShadingMethod::Reference;
    throw InputError("unknown shading method '" + name + "' (known: xu, reference)");
}

const char* method_name(ShadingMethod m) { return m == ShadingMethod::Xu ? "xu" : "reference"; }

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
    GlProgram depth{"hair_ribbon.vert", "hair_depth.frag"};
    GlProgram xu{"hair_ribbon.vert", "hair_xu.frag"};
    GlProgram reference{"hair_ribbon.vert", "hair_reference.frag"};
    GlProgram background{"fullscreen.vert", "background.frag"};
    GlProgram display{"fullscreen.vert", "display.frag"};

    GlVertexArray vao{gl_create_vertex_array()};
    GlBuffer points, segments, strands, lights, directions; // segments: the index buffer
    size_t segment_count = 0, light_count = 0, direction_count = 0;
    GlTexture tex_C, tex_K_TT, tex_K_TRT, tex_environment;

    // targets: MSAA colour + depth, the resolved linear image, the display image
    int width = 0, height = 0, samples = 0;
    GlRenderbuffer msaa_color, msaa_depth;
    GlFramebuffer msaa_fbo, linear_fbo, display_fbo;
    GlTexture linear_tex, display_tex;

    bool timer_queries = false;
    PassTimer t_background, t_prepass, t_resolve;
    std::vector<PassTimer> t_shading;

    Impl() {
        upload_tables();
        GLint bits = 0;
        glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &bits);
        timer_queries = bits > 0;
        set_environment(Image(2, 1, 3)); // black until told otherwise
        upload_ssbo(points, std::vector<gpu::Point>{}); // every binding valid before the first upload
        upload_ssbo(strands, std::vector<gpu::Strand>{});
        upload_ssbo(lights, std::vector<gpu::Light>{});
        upload_ssbo(directions, std::vector<gpu::Direction>{});
        for (GlProgram* p : {&xu, &reference}) {
            p->set("hs_tex_C", 0);
            p->set("hs_tex_K_TT", 1);
            p->set("hs_tex_K_TRT", 2);
        }
        background.set("u_environment", 3);
        display.set("u_linear", 4);
        set_params(FiberParams{});
    }

    void upload_tables() {
        const XuTables& t = xu_tables();
        tex_C = GlTexture(gl_create_texture());
        glBindTexture(GL_TEXTURE_2D_ARRAY, tex_C.get());
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, sl::HS_CK_SIGMA_SIZE, sl::HS_CK_PHI_SIZE, sl::HS_CK_ORDERS, 0, GL_RED,
                     GL_FLOAT, t.ck.data());
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        tex_K_TT = table_texture_2d(t.k_tt, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE);
        tex_K_TRT = table_texture_2d(t.k_trt, sl::HS_K_ETA_SIZE, sl::HS_K_THETA_SIZE);
    }

    void set_environment(const Image& img) {
        if (img.channels != 3 || img.width < 1 || img.height < 1) throw std::invalid_argument("environment image must be RGB");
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

    void set_params(const FiberParams& p) {
        validate(p);
        sl::HsFiber f = sl::hs_fiber_from(p);
        for (GlProgram* prog : {&xu, &reference}) {
            prog->set("u_fiber.eta", f.eta);
            prog->set("u_fiber.alpha_R", f.alpha_R);
            prog->set("u_fiber.beta_R", f.beta_R);
            prog->set("u_fiber.sigma_a", f.sigma_a);
            prog->set("u_fiber.eccentricity", f.eccentricity);
            prog->set("u_fiber.w_c", f.w_c);
            prog->set("u_fiber.delta_eta", f.delta_eta);
            prog->set("u_fiber.k_G", f.k_G);
            prog->set("u_fiber.delta_h_M", f.delta_h_M);
        }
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
        check_framebuffer("multisampled target");
        linear_tex = make_target_texture(GL_RGBA32F, w, h);
        linear_fbo = attach_texture(linear_tex, "linear target");
        display_tex = make_target_texture(GL_RGBA8, w, h);
        display_fbo = attach_texture(display_tex, "display target");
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
            throw InputError(std::string("the GL driver cannot make the ") + what + " (framebuffer status 0x" +
                             [&] { char b[16]; std::snprintf(b, sizeof b, "%04x", status); return std::string(b); }() + ")");
    }

    void set_view_uniforms(GlProgram& p, const Camera& cam, const glm::mat4& vp, const RenderSettings& s) {
        p.set("u_view_projection", vp);
        p.set("u_camera_position", cam.eye_position());
        p.set("u_camera_forward", cam.forward());
        p.set("u_orthographic", cam.orthographic ? 1 : 0);
        p.set("u_width_scale", s.width_scale);
    }

    void bind_hair() {
        glBindVertexArray(vao.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kPoints, points.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kStrands, strands.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLights, lights.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDirections, directions.get());
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D_ARRAY, tex_C.get());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, tex_K_TT.get());
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_2D, tex_K_TRT.get());
        glActiveTexture(GL_TEXTURE3);
        glBindTexture(GL_TEXTURE_2D, tex_environment.get());
    }

    // warming: one segment only. llvmpipe compiles a shader variant at its first draw, which would
    // otherwise land in the first frame's timings.
    bool warming = false;
    void draw_ribbons() {
        size_t n = warming ? std::min<size_t>(segment_count, 1) : segment_count;
        if (n) glDrawElements(GL_TRIANGLES, GLsizei(6 * n), GL_UNSIGNED_INT, nullptr);
    }
    void draw_fullscreen() {
        if (warming) glScissor(0, 0, 1, 1), glEnable(GL_SCISSOR_TEST);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDisable(GL_SCISSOR_TEST);
    }

    // The frame, after a warm-up of the same passes when the targets or the method are new.
    int warmed_key = -1;
    FrameStats render(const Camera& cam, const RenderSettings& s, const ProgressFn& progress) {
        int key = (s.width * 16384 + s.height) * 64 + s.samples * 2 + int(s.method == ShadingMethod::Reference);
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

    FrameStats render_frame(const Camera& cam, const RenderSettings& s, const ProgressFn& progress) {
        auto start = std::chrono::steady_clock::now();
        if (s.width < 1 || s.height < 1 || s.width > 16384 || s.height > 16384)
            throw InputError("image size must be 1 .. 16384 on each side (got " + std::to_string(s.width) + "x" +
                             std::to_string(s.height) + ")");
        if (s.quadrature_intervals < 2 || s.quadrature_intervals > 8)
            throw InputError("quadrature_intervals must be 2 .. 8 (got " + std::to_string(s.quadrature_intervals) + ")");
        GLint max_samples = 1;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        int samples = std::clamp(s.samples, 1, std::max(1, int(max_samples)));
        ensure_targets(s.width, s.height, samples);
        FrameStats stats;
        stats.samples = samples;
        stats.gpu_timed = timer_queries;
        for (PassTimer* t : {&t_background, &t_prepass, &t_resolve}) t->enabled = timer_queries;

        glm::mat4 vp = cam.projection(float(s.width) / float(s.height)) * cam.view();
        glBindFramebuffer(GL_FRAMEBUFFER, msaa_fbo.get());
        glViewport(0, 0, s.width, s.height);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        bind_hair();

        // background: the environment at the far plane, depth untouched
        t_background.begin();
        if (s.background) {
            glDisable(GL_DEPTH_TEST);
            background.use();
            background.set("u_inverse_view_projection", glm::inverse(vp));
            background.set("u_camera_forward", cam.forward());
            background.set("u_orthographic", cam.orthographic ? 1 : 0);
            draw_fullscreen();
        }
        t_background.end();

        // depth pre-pass: every strand, depth only
        glEnable(GL_DEPTH_TEST);
        t_prepass.begin();
        if (s.depth_prepass) {
            glDepthFunc(GL_LESS);
            glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            depth.use();
            set_view_uniforms(depth, cam, vp, s);
            draw_ribbons();
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        }
        t_prepass.end();

        // shading: only the fragments whose depth won the pre-pass (each sample's front strand)
        glDepthFunc(s.depth_prepass ? GL_EQUAL : GL_LESS);
        glDepthMask(s.depth_prepass ? GL_FALSE : GL_TRUE);
        GlProgram& shade = s.method == ShadingMethod::Xu ? xu : reference;
        shade.use();
        set_view_uniforms(shade, cam, vp, s);
        shade.set("u_lobe_gains", s.lobe_gains);
        int passes = 1, chunk = 0, total = 0;
        if (s.method == ShadingMethod::Xu) {
            shade.set("u_light_count", int(light_count));
            shade.set("u_quadrature_intervals", s.quadrature_intervals);
        } else {
            if (direction_count == 0) throw InputError("the reference method needs the environment's directions");
            if (!s.depth_prepass) throw InputError("the reference method sums passes and needs the depth pre-pass");
            total = int(direction_count);
            chunk = std::max(1, s.reference_chunk);
            passes = (total + chunk - 1) / chunk;
        }
        if (warming) passes = std::min(passes, 2);
        if (t_shading.size() < size_t(passes)) t_shading.resize(size_t(passes));
        for (int pass = 0; pass < passes; ++pass) {
            PassTimer& t = t_shading[size_t(pass)];
            t.enabled = timer_queries;
            if (s.method == ShadingMethod::Reference) {
                int first = pass * chunk;
                shade.set("u_direction_first", first);
                shade.set("u_direction_count", std::min(chunk, total - first));
                if (pass == 1) { // the first slice replaced the background; the rest add to it
                    glEnable(GL_BLEND);
                    glBlendFunc(GL_ONE, GL_ONE);
                }
            }
            t.begin();
            draw_ribbons();
            t.end();
            if (progress && s.method == ShadingMethod::Reference && !warming) {
                glFinish();
                progress(std::min((pass + 1) * chunk, total), total);
            }
        }
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
        stats.shading_passes = passes;

        // resolve the samples into the linear image, then encode it for display
        t_resolve.begin();
        glBindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo.get());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, linear_fbo.get());
        glBlitFramebuffer(0, 0, s.width, s.height, 0, 0, s.width, s.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, display_fbo.get());
        glDisable(GL_DEPTH_TEST);
        display.use();
        display.set("u_exposure", s.exposure);
        display.set("u_tone_curve", s.tone_curve);
        glActiveTexture(GL_TEXTURE4);
        glBindTexture(GL_TEXTURE_2D, linear_tex.get());
        draw_fullscreen();
        t_resolve.end();
        glFinish();

        stats.background_ms = t_background.ms();
        stats.prepass_ms = t_prepass.ms();
        for (int pass = 0; pass < passes; ++pass) stats.shading_ms += t_shading[size_t(pass)].ms();
        stats.resolve_ms = t_resolve.ms();
        stats.gpu_ms = stats.background_ms + stats.prepass_ms + stats.shading_ms + stats.resolve_ms;
        GLenum err = glGetError();
        if (err != GL_NO_ERROR) throw std::runtime_error("GL error 0x" + std::to_string(err) + " during the frame");
        stats.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return stats;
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
    std::vector<uint32_t> indices; // two triangles a segment over vertices 2p + side
    indices.reserve(6 * hair.segment_count());
    for (size_t k = 0; k < hair.strand_count(); ++k) {
        for (uint32_t i = hair.strand_start[k]; i < hair.strand_start[k + 1]; ++i) {
            points[i].position_radius = glm::vec4(hair.points[i], hair.radius[i]);
            points[i].tangent_strand = glm::vec4(tangents[i], float(k));
            if (i + 1 < hair.strand_start[k + 1])
                for (uint32_t v : {2 * i, 2 * i + 2, 2 * i + 3, 2 * i, 2 * i + 3, 2 * i + 1}) indices.push_back(v);
        }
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
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    upload_ssbo(impl_->strands, strands);
    impl_->segment_count = indices.size() / 6;
}

void HairRenderer::set_lights(const std::vector<SrbfLight>& lights) {
    std::vector<gpu::Light> data;
    for (const SrbfLight& l : lights) data.push_back({glm::vec4(l.xi, l.lambda), glm::vec4(l.L, 0.0f)});
    upload_ssbo(impl_->lights, data);
    impl_->light_count = lights.size();
}

void HairRenderer::set_environment(const Image& equirect) { impl_->set_environment(equirect); }

void HairRenderer::set_reference_directions(const std::vector<EnvDirection>& directions) {
    std::vector<gpu::Direction> data;
    for (const EnvDirection& d : directions) data.push_back({glm::vec4(d.direction, 0.0f), glm::vec4(d.radiance_solid_angle, 0.0f)});
    upload_ssbo(impl_->directions, data);
    impl_->direction_count = directions.size();
}

void HairRenderer::set_params(const FiberParams& p) { impl_->set_params(p); }
size_t HairRenderer::light_count() const { return impl_->light_count; }
size_t HairRenderer::direction_count() const { return impl_->direction_count; }

FrameStats HairRenderer::render(const Camera& camera, const RenderSettings& settings, const ProgressFn& progress) {
    return impl_->render(camera, settings, progress);
}

Image HairRenderer::read_linear() const { return impl_->read(impl_->linear_fbo.get(), GL_FLOAT); }
Image HairRenderer::read_display() const { return impl_->read(impl_->display_fbo.get(), GL_UNSIGNED_BYTE); }

} // namespace hairshade
