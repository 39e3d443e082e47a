// The hairshade Python module: headless renders into numpy arrays, fits, hair arrays and eval's queries.
#include <pybind11/pybind11.h>

#include "input_error.h"
#include "py_assets.h"
#include "py_queries.h"
#include "py_renderer.h"

PYBIND11_MODULE(hairshade, m) {
    m.doc() = "hairshade: hair rendering with the Marschner fibre model under Gaussian SRBF environment light "
              "(Xu et al. 2011), headless, into numpy arrays. Bad input raises ValueError with the engine's message.";
    pybind11::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const hairshade::InputError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
    hairshade::python::bind_renderer(m);
    hairshade::python::bind_queries(m);
    hairshade::python::bind_assets(m);
}
