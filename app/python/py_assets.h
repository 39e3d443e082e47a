// The module's asset functions: environment-map fits, hair files as arrays, the default scene.
#pragma once
#include <pybind11/pybind11.h>

namespace hairshade::python {

void bind_assets(pybind11::module_& m);

} // namespace hairshade::python
