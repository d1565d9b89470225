// specula._core: the Python binding of the public C++ API (include/specula/). The package
// python/specula/ re-exports it; nothing here reaches below the public headers.
#include <pybind11/pybind11.h>

#include <specula/version.h>

#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "specula: a CPU rasterizer with Phong/Blinn shading and fast cos^n approximations";
  py::register_exception<specula::python::LibraryError>(m, "Error", PyExc_RuntimeError);
  m.def("version", [] { return std::string(specula::version()); },
        "The specula library's version, 'MAJOR.MINOR.PATCH'.");
  specula::python::bind_scene(m);
  specula::python::bind_render(m);
  specula::python::bind_cosn(m);
}
