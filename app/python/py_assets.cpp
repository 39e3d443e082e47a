// hairshade.fit_env, load_hair, save_hair, default_scene: the engine's fits and loaders returning arrays.
#include "py_assets.h"

#include "fit/fit.h"
#include "hair/hair_file.h"
#include "image/env_map.h"
#include "image/image.h"
#include "input_error.h"
#include "py_convert.h"
#include "hair/melanin.h" // melanin to sigma_a, the editor's and the scene's mapping
#include "py_progress.h"
#include "scene/scene.h"

namespace hairshade::python {

namespace {

py::dict fit_env(const py::object& env, int lights, uint32_t seed, int fit_width, int max_iterations, bool repair,
                 const py::object& progress) {
    const RepairPolicy policy = repair ? RepairPolicy::Repair : RepairPolicy::Reject;
    EnvironmentMap map;
    if (is_path(env)) {
        const std::string path = path_of(env, "env");
        py::gil_scoped_release nogil;
        map = load_environment_map(path, policy);
    } else {
        map.radiance = image_from_array(env, "env");
        map.source = "array";
        check_environment_map(map, policy);
    }
    SrbfFitOptions o;
    o.lights = lights, o.seed = seed, o.fit_width = fit_width, o.max_iterations = max_iterations;
    PythonProgress report(progress);
    o.progress = report.fn();
    SrbfFitResult fit;
    {
        py::gil_scoped_release nogil;
        fit = fit_srbf_lights(map, o);
    }
    report.rethrow();
    py::dict d = lights_to_arrays(fit.lights);
    d["radiance_rel_l2"] = fit.radiance_rel_l2, d["fit_radiance_rel_l2"] = fit.fit_radiance_rel_l2;
    d["diffuse_rel_error"] = fit.diffuse_rel_error, d["glossy_rel_error"] = fit.glossy_rel_error;
    d["seconds"] = fit.seconds, d["iterations"] = fit.iterations;
    d["summary"] = fit_error_summary(fit, true);
    d["warnings"] = map.warnings;
    return d;
}

py::dict load_hair(const py::object& path, float scale, float radius) {
    HairFileOptions o;
    o.scale = scale, o.radius = radius;
    std::vector<std::string> warnings;
    o.warnings = &warnings;
    const std::string file = path_of(path, "load_hair");
    StrandSet hair;
    {
        py::gil_scoped_release nogil;
        hair = read_hair_file(file, o);
    }
    py::dict d = hair_to_arrays(hair);
    if (!warnings.empty()) py::module_::import("warnings").attr("warn")(py::str("; ").attr("join")(warnings));
    return d;
}

void save_hair(const py::object& path, const py::object& hair) {
    const std::string file = path_of(path, "save_hair");
    const StrandSet s = hair_from_arrays(hair);
    py::gil_scoped_release nogil;
    write_hair_file(file, s);
}

} // namespace

void bind_assets(py::module_& m) {
    m.def("fit_env", &fit_env, py::arg("env"), py::arg("lights"), py::arg("seed") = 1, py::arg("fit_width") = 128,
          py::arg("max_iterations") = 100, py::arg("repair") = false, py::arg("progress") = py::none(),
          "Fits `lights` Gaussian SRBF lights to an environment map (a path to .exr / .hdr, or a float (H, W, 3) "
          "latitude-longitude array, 2:1), as `hairshade fit-env`: {\"centres\", \"widths\", \"rgb\"} (render's "
          "lights=) with the error measures radiance_rel_l2, fit_radiance_rel_l2, diffuse_rel_error, "
          "glossy_rel_error, and seconds, iterations, summary, warnings. The GIL is released while it fits.");
    m.def("load_hair", &load_hair, py::arg("path"), py::arg("scale") = 1.0f, py::arg("radius") = 0.0f,
          "Reads a hair file (.hair, Cem Yuksel's; .data, USC-HairSalon's) as arrays: {\"points\" float32 (N, 3), "
          "\"strand_offsets\" uint32 (S + 1,), \"radii\" float32 (N,)} and \"transparency\" (N,), \"color\" (N, 3) "
          "when the file has them. scale multiplies coordinates and radii; radius > 0 sets every radius.");
    m.def("save_hair", &save_hair, py::arg("path"), py::arg("hair"),
          "Writes hair arrays (load_hair's dict) as a Cem Yuksel .hair file, atomically.");
    m.def(
        "sigma_a_from_melanin",
        [](double eumelanin, double pheomelanin) {
            if (!(eumelanin >= 0.0 && pheomelanin >= 0.0))
                throw InputError("melanin concentrations must be >= 0 (got " + std::to_string(eumelanin) + ", " +
                                 std::to_string(pheomelanin) + ")");
            return sigma_a_from_melanin(Melanin{eumelanin, pheomelanin});
        },
        py::arg("eumelanin"), py::arg("pheomelanin") = 0.0,
        "sigma_a (RGB, per unit fibre radius; the scene's params.sigma_a) of these melanin concentrations, the "
        "editor's mapping (d'Eon et al. 2011; 1.3 eumelanin is the bundled scene's brown, 8 black).");
    m.def(
        "read_image",
        [](const py::object& path) {
            const std::string file = path_of(path, "read_image");
            Image image;
            {
                py::gil_scoped_release nogil;
                image = read_image(file);
            }
            return image_array(image);
        },
        py::arg("path"),
        "Reads an image file through the engine (OpenImageIO) as float32 (H, W, channels), top row first; 8-bit "
        "files give their values / 255, not linearised.");
    m.def(
        "default_scene", [] { return from_json(read_scene_file(default_scene_path())); },
        "The bundled default scene (data/scenes/default.json) as a dict; render it with "
        "base_dir=os.path.dirname(default_scene_path()), its relative paths' folder.");
    m.def("default_scene_path", &default_scene_path,
          "The bundled default scene's file (data/scenes/default.json; $HAIRSHADE_DATA_DIR/scenes/ when set).");
}

} // namespace hairshade::python
