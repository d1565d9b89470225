// specula._core: the Python binding of the public C++ API (include/specula/). The package
// python/specula/ re-exports it; nothing here reaches below the public headers.
#include <pybind11/pybind11.h>

#include <specula/lane_path.h>
#include <specula/version.h>

#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "specula: a CPU rasterizer with Phong/Blinn shading and fast cos^n approximations";
  py::register_exception<specula::python::LibraryError>(m, "Error", PyExc_RuntimeError);
  m.def("version", [] { return std::string(specula::version()); },
        "The specula library's version, 'MAJOR.MINOR.PATCH'.");
  m.def("lane_path",
        [] { return std::string(specula::python::take_or_throw(specula::lane_path())); },
        "The lanes the library renders with in this process: 'avx2' or 'portable' (chosen from "
        "the CPU, or forced by the SPECULA_LANES environment variable). Raises specula.Error "
        "when no lane set can run (e.g. SPECULA_LANES=avx2 on a CPU without AVX2).");
  specula::python::bind_scene(m);
  specula::python::bind_render(m);
  specula::python::bind_cosn(m);
}
