// The module's vectorised point queries of `hairshade eval`: hairshade.S and hairshade.convolve.
#pragma once
#include <pybind11/pybind11.h>

namespace hairshade::python {

void bind_queries(pybind11::module_& m);

} // namespace hairshade::python
