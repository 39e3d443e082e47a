// The OSMesa headless context (Mesa's off-screen software GL), the fallback after EGL.
#include <GL/osmesa.h>

#include <vector>

#include "gpu/headless_contexts.h"
#include "input_error.h"

namespace hairshade {

namespace {

void* osmesa_get_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

void release_current_osmesa_context() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

const GlLibrary osmesa_library{osmesa_get_proc, release_current_osmesa_context};

class OsmesaContext final : public GlContext {
public:
    explicit OsmesaContext(OSMesaContext context) : context_(context) {}
    ~OsmesaContext() override {
        if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    // OSMesa binds a context only with a colour buffer; rendering goes to framebuffer objects, so the
    // default framebuffer is one RGBA8 pixel.
    void bind() {
        prepare_to_bind(osmesa_library);
        if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw InputError("OSMesaMakeCurrent failed");
    }
    void load_and_check() { info_ = load_gl_and_check(osmesa_get_proc, "osmesa"); }

    void make_current() override {
        bind();
        use_gl_functions_from(osmesa_get_proc);
    }
    std::string kind() const override { return "osmesa"; }

private:
    OSMesaContext context_;
    std::vector<unsigned char> pixel_ = std::vector<unsigned char>(4);
};

OSMesaContext create_43_core_context() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw InputError("OSMesaCreateContextAttribs gave no OpenGL 4.3 core context");
    return context;
}

} // namespace

std::unique_ptr<GlContext> create_osmesa_context(std::string& why_not) {
    try {
        auto context = std::make_unique<OsmesaContext>(create_43_core_context());
        context->bind();
        context->load_and_check();
        return context;
    } catch (const InputError& e) {
        why_not = std::string("osmesa: ") + e.what();
        return nullptr;
    }
}

} // namespace hairshade
