// The module's Renderer (one headless GL context and renderer, scenes rendered on it) and its Frame.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "gl_thread.h"
#include "gpu/gl_context.h"
#include "image/image.h"
#include "render/hair_renderer.h"
#include "render/self_shadowing.h"

namespace hairshade::python {

namespace py = pybind11;

// A rendered image: linear RGB and its display encoding (what `hairshade render` writes to EXR and PNG).
struct Frame {
    Image linear;
    Image display; // display-encoded floats in [0, 1]; .display gives them as PNG's 8 bits
    py::dict stats;
    void save(const std::string& path) const; // .png: display, .exr: linear; through the atomic writer
};

// One headless GL context and renderer on a thread of their own; the renders of any thread take turns on it.
class Renderer {
public:
    explicit Renderer(const std::string& backend);
    ~Renderer();
    // scene: None (the bundled default), a path, or a dict in the scene-file schema (relative paths from the
    // working directory, or base_dir); set: {key: value} or ["key=value"] as --set takes them; hair: arrays (load_hair's
    // dict) instead of the scene's hair; lights: {"centres", "widths", "rgb"} instead of the scene's lights;
    // pathtrace: {"spp", "max_depth", "seed", "threads", "pixel_filter"} for render.method "pathtrace".
    Frame render(const py::object& scene, const py::object& set, const py::object& hair, const py::object& lights,
                 const py::object& pathtrace, const py::object& progress, const py::object& base_dir);
    std::string backend() const { return context_->kind(); }
    const GlInfo& gl() const { return context_->info(); }

private:
    std::unique_ptr<GlContext> context_; // current on gl_thread_, where every GL call is made
    std::unique_ptr<GlThread> gl_thread_;
    std::unique_ptr<HairRenderer> renderer_;
    SelfShadowing shadowing_;
};

void bind_renderer(py::module_& m);

} // namespace hairshade::python
