// Conversions between Python (numpy arrays, dicts, paths) and the engine's types, for the hairshade module.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/pybind11.h>

#include "hair/strands.h"
#include "image/image.h"
#include "srbf/srbf_lights.h"

namespace hairshade::python {

namespace py = pybind11;

// A Python object that the json module can encode, as JSON (through json.dumps); InputError when it cannot.
nlohmann::json to_json(const py::handle& value, const std::string& what);
// JSON as Python objects (through json.loads).
py::object from_json(const nlohmann::json& value);

// A str or os.PathLike as a path string; InputError naming `what` otherwise.
std::string path_of(const py::handle& value, const std::string& what);
bool is_path(const py::handle& value);

// An (N, columns) float array (any float or int dtype; columns 0: one dimension), copied as C-contiguous
// float32 or float64. InputError naming `what` for another shape.
py::array_t<float> float32_rows(const py::handle& value, int columns, const std::string& what);
py::array_t<double> float64_rows(const py::handle& value, int columns, const std::string& what);

// Hair as arrays: {"points": (N, 3) float32, "strand_offsets": (S + 1,) uint32, "radii": (N,) float32,
// and "transparency" (N,) / "color" (N, 3) when the hair has them}, and back (radii optional: the engine's
// default radius; offsets may be (S,) starts without the final N). The strands are checked as a file's.
py::dict hair_to_arrays(const StrandSet& hair);
StrandSet hair_from_arrays(const py::handle& arrays);

// SRBF lights as arrays {"centres": (N, 3), "widths": (N,) lambda, "rgb": (N, 3)} and back; from arrays
// they are the scene file's {"srbf": [...]} list, which checks them.
py::dict lights_to_arrays(const std::vector<SrbfLight>& lights);
nlohmann::json lights_json_from_arrays(const py::handle& arrays);

// An image's pixels as a (height, width, channels) float32 array, and 8-bit ones as uint8.
py::array_t<float> image_array(const Image& image);
py::array_t<uint8_t> image_array_8bit(const Image& image);
// An (H, W, 3) float array as an Image.
Image image_from_array(const py::handle& value, const std::string& what);

} // namespace hairshade::python
