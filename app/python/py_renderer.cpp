// hairshade.Renderer and hairshade.Frame: scenes (paths, dicts, arrays) rendered headless into numpy arrays.
#include "py_renderer.h"

#include <filesystem>
#include <mutex>

#include "input_error.h"
#include "io/file_names.h"
#include "pathtrace_scene.h"
#include "py_convert.h"
#include "py_progress.h"
#include "render/choose_lights.h"
#include "scene/scene.h"
#include "scene_frame.h"

namespace hairshade::python {

namespace {

// The scene as JSON and the folder its relative paths start from.
std::pair<nlohmann::json, std::string> scene_json(const py::object& scene, const py::object& base_dir) {
    if (scene.is_none()) return {read_scene_file(default_scene_path()), directory_of(default_scene_path())};
    if (is_path(scene)) {
        const std::string path = path_of(scene, "scene");
        return {read_scene_file(path), directory_of(path)};
    }
    if (!py::isinstance<py::dict>(scene))
        throw InputError("scene: expected None, a path or a dict in the scene-file schema");
    nlohmann::json j = to_json(scene, "scene");
    if (!base_dir.is_none()) return {j, path_of(base_dir, "base_dir")};
    return {j, std::filesystem::current_path().string()};
}

// set= as the --set strings: {key: value} (a str value as written, anything else as JSON) or ["key=value"].
std::vector<std::string> overrides_of(const py::object& set) {
    std::vector<std::string> out;
    if (set.is_none()) return out;
    if (py::isinstance<py::dict>(set)) {
        for (auto kv : py::reinterpret_borrow<py::dict>(set)) {
            const std::string key = py::str(kv.first);
            const std::string value = py::isinstance<py::str>(kv.second) ? kv.second.cast<std::string>()
                                                                         : to_json(kv.second, "set " + key).dump();
            out.push_back(key + "=" + value);
        }
        return out;
    }
    if (py::isinstance<py::str>(set)) throw InputError("set: expected a dict {key: value} or a list of \"key=value\"");
    for (auto item : set) {
        if (!py::isinstance<py::str>(item)) throw InputError("set: expected \"key=value\" strings in the list");
        out.push_back(item.cast<std::string>());
    }
    return out;
}

PathTraceSettings pathtrace_settings(const py::object& options) {
    PathTraceSettings pt;
    if (options.is_none()) return pt;
    if (!py::isinstance<py::dict>(options))
        throw InputError(
            "pathtrace: expected a dict {\"spp\", \"max_depth\", \"seed\", \"threads\", \"pixel_filter\"}");
    for (auto kv : py::reinterpret_borrow<py::dict>(options)) {
        const std::string key = py::str(kv.first);
        auto whole = [&](const char* name) {
            if (!py::isinstance<py::int_>(kv.second) || py::isinstance<py::bool_>(kv.second))
                throw InputError(std::string("pathtrace.") + name + " must be a whole number");
            return kv.second.cast<long long>();
        };
        if (key == "spp")
            pt.spp = int(whole("spp"));
        else if (key == "max_depth")
            pt.max_depth = int(whole("max_depth"));
        else if (key == "seed")
            pt.seed = uint64_t(whole("seed"));
        else if (key == "threads")
            pt.threads = int(whole("threads"));
        else if (key == "pixel_filter")
            pt.filter = parse_pixel_filter(py::str(kv.second));
        else
            throw InputError("pathtrace: unknown key '" + key +
                             "' (known: spp, max_depth, seed, threads, pixel_filter)");
    }
    return pt;
}

py::dict stats_of(const Scene& scene, const FrameStats* st, const HairRenderer* renderer, const std::string& backend,
                  const GlInfo* gl) {
    py::dict d;
    d["width"] = scene.render.width, d["height"] = scene.render.height;
    d["strands"] = scene.hair.strand_count(), d["segments"] = scene.hair.segment_count();
    d["hair"] = scene.hair_description, d["lights"] = scene.lights_description, d["head"] = scene.head_description;
    d["light_count"] = scene.lights.size();
    d["warnings"] = scene.warnings;
    d["backend"] = backend;
    if (gl) d["gl_renderer"] = gl->renderer;
    if (st) {
        d["method"] = method_name(scene.render.method);
        d["directions"] = renderer->direction_count();
        d["samples"] = st->samples, d["shading_passes"] = st->shading_passes;
        d["gpu_timed"] = st->gpu_timed, d["gpu_ms"] = st->gpu_ms, d["wall_ms"] = st->wall_ms;
        d["background_ms"] = st->background_ms, d["prepass_ms"] = st->prepass_ms;
        d["shading_ms"] = st->shading_ms, d["resolve_ms"] = st->resolve_ms;
        d["strands_drawn"] = st->strands_drawn, d["lod_fraction"] = st->lod_fraction;
    }
    return d;
}

// The GL function pointers (glad's) are the process's, not a context's: the GL work of every Renderer takes turns,
// each making its context current (which points them at its library) first.
std::mutex& gl_turn() {
    static std::mutex m;
    return m;
}

} // namespace

void Frame::save(const std::string& path) const {
    const std::string ext = lower_extension(path);
    if (ext != ".png" && ext != ".exr") throw InputError(path + ": the output must be .png or .exr");
    write_image(path, ext == ".png" ? display : linear);
}

Renderer::Renderer(const std::string& backend) : gl_thread_(std::make_unique<GlThread>()) {
    const Backend b = parse_backend(backend);
    if (b == Backend::Glfw)
        throw InputError("backend glfw opens a window; the module renders headless: auto, egl or osmesa");
    py::gil_scoped_release nogil;
    gl_thread_->run([&] {
        std::lock_guard<std::mutex> turn(gl_turn());
        context_ = create_headless_context(b);
        renderer_ = std::make_unique<HairRenderer>();
    });
}

Renderer::~Renderer() {
    py::gil_scoped_release nogil;
    gl_thread_->run([&] { // the GL objects are deleted in their context, on its thread
        std::lock_guard<std::mutex> turn(gl_turn());
        context_->make_current();
        renderer_.reset();
        context_.reset();
    });
}

Frame Renderer::render(const py::object& scene, const py::object& set, const py::object& hair, const py::object& lights,
                       const py::object& pathtrace, const py::object& progress, const py::object& base) {
    if (!base.is_none() && !py::isinstance<py::dict>(scene))
        throw InputError("base_dir: only for a scene given as a dict (a file's paths start from its folder)");
    auto [j, base_dir] = scene_json(scene, base);
    StrandSet hair_arrays;
    const bool has_hair = !hair.is_none();
    if (has_hair) {
        hair_arrays = hair_from_arrays(hair);
        nlohmann::json& h = j["hair"];
        if (h.is_object()) h.erase("file"), h.erase("procedural"); // the arrays stand in for the scene's hair
    }
    if (!lights.is_none()) j["lights"] = lights_json_from_arrays(lights);
    for (const std::string& s : overrides_of(set)) apply_override(j, s);
    const PathTraceSettings pt = pathtrace_settings(pathtrace);
    if (!pathtrace.is_none() && !wants_pathtrace(j))
        throw InputError("pathtrace: options of render.method \"pathtrace\" (set={\"render.method\": \"pathtrace\"})");
    PythonProgress report(progress);
    const ProgressFn fn = report.fn();
    Frame frame;
    {
        py::gil_scoped_release nogil;
        gl_thread_->run([&] {
            if (wants_pathtrace(j)) {
                PathTraceFrame f = path_trace_scene(j, base_dir, pt, fn, fn, has_hair ? &hair_arrays : nullptr);
                frame.linear = std::move(f.result.image);
                frame.display = std::move(f.display);
                py::gil_scoped_acquire gil;
                frame.stats = stats_of(f.scene, nullptr, nullptr, "pathtrace", nullptr);
                frame.stats["method"] = "pathtrace", frame.stats["spp"] = f.settings.spp;
                frame.stats["rays"] = f.result.rays, frame.stats["seconds"] = f.result.seconds;
                frame.stats["error_estimate"] = f.result.error_estimate();
                return;
            }
            std::lock_guard<std::mutex> turn(gl_turn());
            context_->make_current();
            std::string budget; // render.error_budget's choice, as `render` prints it
            const Scene built =
                build_scene_within_budget(j, base_dir, fn, fn, &budget, has_hair ? &hair_arrays : nullptr);
            const FrameStats st = render_scene_frame(*renderer_, shadowing_, built, fn, fn);
            frame.linear = renderer_->read_linear();
            frame.display = renderer_->read_display();
            py::gil_scoped_acquire gil;
            frame.stats = stats_of(built, &st, renderer_.get(), context_->kind(), &context_->info());
            if (!budget.empty()) frame.stats["budget"] = budget;
        });
    }
    report.rethrow();
    return frame;
}

void bind_renderer(py::module_& m) {
    py::class_<Frame>(m, "Frame", "A rendered image: linear radiance and its display encoding, with the frame's stats")
        .def_property_readonly(
            "linear", [](const Frame& f) { return image_array(f.linear); },
            "linear RGB radiance, float32 (H, W, 3), top row first (what an EXR of `hairshade render` holds)")
        .def_property_readonly(
            "display", [](const Frame& f) { return image_array_8bit(f.display); },
            "the display-encoded image, uint8 (H, W, 3), top row first (what a PNG of `hairshade render` holds)")
        .def_readonly("stats", &Frame::stats, "the frame's figures: size, method, lights, strands, times (ms), ...")
        .def_property_readonly("width", [](const Frame& f) { return f.linear.width; })
        .def_property_readonly("height", [](const Frame& f) { return f.linear.height; })
        .def(
            "save", [](const Frame& f, const py::object& path) { f.save(path_of(path, "save")); }, py::arg("path"),
            "writes .png (the display image, 8-bit) or .exr (linear float) atomically, as `hairshade render --out`");

    py::class_<Renderer>(m, "Renderer",
                         "A headless OpenGL 4.3 renderer (one context, reused for each render; use it from one thread)")
        .def(py::init<const std::string&>(), py::arg("backend") = "auto",
             "backend: \"auto\" (EGL, then OSMesa), \"egl\" or \"osmesa\"")
        .def("render", &Renderer::render, py::arg("scene") = py::none(), py::arg("set") = py::none(),
             py::arg("hair") = py::none(), py::arg("lights") = py::none(), py::arg("pathtrace") = py::none(),
             py::arg("progress") = py::none(), py::arg("base_dir") = py::none(),
             "Renders a scene (None: the bundled default; a path; or a dict in the scene-file schema, relative paths "
             "from base_dir, else the working directory) with `set` overrides ({key: value}, as --set), hair arrays "
             "(load_hair's "
             "dict) and light arrays ({centres, widths, rgb}) standing in for the scene's; `pathtrace` options with "
             "render.method \"pathtrace\". progress(stage, fraction) follows fits, shadows and reference passes. The "
             "GIL is released while it renders. Returns a Frame; ValueError for bad input.")
        .def_property_readonly("backend", &Renderer::backend, "the context in use: egl-device, egl-surfaceless, osmesa")
        .def_property_readonly("gl_renderer", [](const Renderer& r) { return r.gl().renderer; })
        .def_property_readonly("gl_version", [](const Renderer& r) { return r.gl().version; });
}

} // namespace hairshade::python
