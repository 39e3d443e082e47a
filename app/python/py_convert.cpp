// Python <-> engine conversions: JSON through Python's json module, numpy arrays copied in and out.
#include "py_convert.h"

#include <cstring>

#include "input_error.h"

namespace hairshade::python {

nlohmann::json to_json(const py::handle& value, const std::string& what) {
    std::string text;
    try {
        text = py::module_::import("json").attr("dumps")(value).cast<std::string>();
    } catch (const py::error_already_set& e) {
        throw InputError(what + ": not JSON-encodable (" + std::string(e.what()) + ")");
    }
    return nlohmann::json::parse(text);
}

py::object from_json(const nlohmann::json& value) { return py::module_::import("json").attr("loads")(value.dump()); }

bool is_path(const py::handle& value) { return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__"); }

std::string path_of(const py::handle& value, const std::string& what) {
    if (!is_path(value)) throw InputError(what + ": expected a path (str or os.PathLike)");
    return py::module_::import("os").attr("fspath")(value).cast<std::string>();
}

namespace {

template <class T>
py::array_t<T> rows_of(const py::handle& value, int columns, const std::string& what) {
    py::array a;
    try {
        a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(value);
    } catch (const py::error_already_set&) {}
    if (!a) throw InputError(what + ": expected a numeric array");
    const bool ok = columns == 0 ? a.ndim() == 1 : (a.ndim() == 2 && a.shape(1) == columns);
    if (!ok)
        throw InputError(what + ": expected shape " + (columns == 0 ? "(N,)" : "(N, " + std::to_string(columns) + ")") +
                         ", got " + std::string(py::str(a.attr("shape"))));
    return py::array_t<T>(a);
}

template <class T>
py::array_t<T> new_array(std::vector<py::ssize_t> shape, const void* data) {
    py::array_t<T> a(shape);
    std::memcpy(a.mutable_data(), data, size_t(a.size()) * sizeof(T));
    return a;
}

py::object item(const py::handle& arrays, const char* key) {
    py::dict d = py::reinterpret_borrow<py::dict>(arrays);
    return d.contains(key) ? py::reinterpret_borrow<py::object>(d[key]) : py::none();
}

} // namespace

py::array_t<float> float32_rows(const py::handle& value, int columns, const std::string& what) {
    return rows_of<float>(value, columns, what);
}
py::array_t<double> float64_rows(const py::handle& value, int columns, const std::string& what) {
    return rows_of<double>(value, columns, what);
}

py::dict hair_to_arrays(const StrandSet& hair) {
    py::dict d;
    const auto n = py::ssize_t(hair.points.size());
    d["points"] = new_array<float>({n, 3}, hair.points.data());
    d["strand_offsets"] = new_array<uint32_t>({py::ssize_t(hair.strand_start.size())}, hair.strand_start.data());
    d["radii"] = new_array<float>({n}, hair.radius.data());
    if (!hair.transparency.empty()) d["transparency"] = new_array<float>({n}, hair.transparency.data());
    if (!hair.color.empty()) d["color"] = new_array<float>({n, 3}, hair.color.data());
    return d;
}

StrandSet hair_from_arrays(const py::handle& arrays) {
    if (!py::isinstance<py::dict>(arrays))
        throw InputError(
            "hair arrays: expected a dict {\"points\", \"strand_offsets\", \"radii\"} (as load_hair gives)");
    for (auto kv : py::reinterpret_borrow<py::dict>(arrays)) {
        const std::string key = py::str(kv.first);
        if (key != "points" && key != "strand_offsets" && key != "radii" && key != "transparency" && key != "color")
            throw InputError("hair arrays: unknown key '" + key +
                             "' (known: points, strand_offsets, radii, transparency, color)");
    }
    if (item(arrays, "points").is_none() || item(arrays, "strand_offsets").is_none())
        throw InputError("hair arrays: \"points\" and \"strand_offsets\" are required");
    StrandSet s;
    py::array_t<float> points = float32_rows(item(arrays, "points"), 3, "hair arrays: points");
    s.points.resize(size_t(points.shape(0)));
    std::memcpy(s.points.data(), points.data(), s.points.size() * sizeof(glm::vec3));
    py::array_t<double> offsets = float64_rows(item(arrays, "strand_offsets"), 0, "hair arrays: strand_offsets");
    for (py::ssize_t i = 0; i < offsets.shape(0); ++i) {
        const double o = offsets.at(i);
        if (!(o >= 0.0 && o <= double(s.points.size())) || o != double(uint32_t(o)))
            throw InputError("hair arrays: strand_offsets[" + std::to_string(i) + "] is not a point index 0 .. " +
                             std::to_string(s.points.size()));
        s.strand_start.push_back(uint32_t(o));
    }
    if (!s.strand_start.empty() && s.strand_start.back() != s.points.size())
        s.strand_start.push_back(uint32_t(s.points.size())); // the strands' starts only
    auto per_point = [&](const char* key, auto& out) {
        py::object v = item(arrays, key);
        if (v.is_none()) return;
        const int columns = sizeof(out[0]) / sizeof(float) == 3 ? 3 : 0;
        py::array_t<float> a = float32_rows(v, columns, std::string("hair arrays: ") + key);
        out.resize(size_t(a.shape(0)));
        std::memcpy(out.data(), a.data(), out.size() * sizeof(out[0]));
    };
    per_point("radii", s.radius);
    per_point("transparency", s.transparency);
    per_point("color", s.color);
    finalize_strands(s, "hair arrays");
    return s;
}

py::dict lights_to_arrays(const std::vector<SrbfLight>& lights) {
    const auto n = py::ssize_t(lights.size());
    py::array_t<float> centres({n, py::ssize_t(3)}), widths({n}), rgb({n, py::ssize_t(3)});
    for (py::ssize_t i = 0; i < n; ++i) {
        const SrbfLight& l = lights[size_t(i)];
        for (int c = 0; c < 3; ++c) centres.mutable_at(i, c) = l.xi[c], rgb.mutable_at(i, c) = l.L[c];
        widths.mutable_at(i) = l.lambda;
    }
    py::dict d;
    d["centres"] = centres, d["widths"] = widths, d["rgb"] = rgb;
    return d;
}

nlohmann::json lights_json_from_arrays(const py::handle& arrays) {
    if (!py::isinstance<py::dict>(arrays))
        throw InputError("lights arrays: expected a dict {\"centres\": (N, 3), \"widths\": (N,), \"rgb\": (N, 3)}");
    py::dict d = py::reinterpret_borrow<py::dict>(arrays);
    for (const char* key : {"centres", "widths", "rgb"})
        if (!d.contains(key)) throw InputError(std::string("lights arrays: missing \"") + key + "\"");
    py::array_t<float> centres = float32_rows(d["centres"], 3, "lights arrays: centres");
    py::array_t<float> widths = float32_rows(d["widths"], 0, "lights arrays: widths");
    py::array_t<float> rgb = float32_rows(d["rgb"], 3, "lights arrays: rgb");
    if (widths.shape(0) != centres.shape(0) || rgb.shape(0) != centres.shape(0))
        throw InputError("lights arrays: centres, widths and rgb must have one row a light");
    nlohmann::json list = nlohmann::json::array();
    for (py::ssize_t i = 0; i < centres.shape(0); ++i)
        list.push_back({{"xi", {centres.at(i, 0), centres.at(i, 1), centres.at(i, 2)}},
                        {"lambda", widths.at(i)},
                        {"L", {rgb.at(i, 0), rgb.at(i, 1), rgb.at(i, 2)}}});
    return {{"srbf", list}};
}

py::array_t<float> image_array(const Image& image) {
    return new_array<float>({image.height, image.width, image.channels}, image.pixels.data());
}

py::array_t<uint8_t> image_array_8bit(const Image& image) {
    const std::vector<unsigned char> bytes = quantized_8bit(image.pixels);
    return new_array<uint8_t>({image.height, image.width, image.channels}, bytes.data());
}

Image image_from_array(const py::handle& value, const std::string& what) {
    py::array a;
    try {
        a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
    } catch (const py::error_already_set&) {}
    if (!a || a.ndim() != 3 || a.shape(2) != 3) throw InputError(what + ": expected an (H, W, 3) float array");
    Image image(int(a.shape(1)), int(a.shape(0)), 3);
    std::memcpy(image.pixels.data(), a.data(), image.pixels.size() * sizeof(float));
    return image;
}

} // namespace hairshade::python
