// specula._core.cosn (specula/cosn.h): the cos^n methods on numpy arrays, for exploring their
// accuracy and cost. eval and reference run without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <span>
#include <string>

#include <specula/cosn.h>

#include "bindings.h"

namespace py = pybind11;

namespace specula::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::list methods() {
  py::list out;
  for (const cosn::MethodInfo& info : cosn::list_methods()) {
    py::dict d;
    d["name"] = std::string(info.name);
    d["formula"] = std::string(info.formula);
    d["source"] = std::string(info.source);
    d["bound_kind"] = std::string(cosn::to_string(info.bound_kind));
    d["nominal_ns"] = info.nominal_ns;
    out.append(d);
  }
  return out;
}

py::array_t<float> eval(const std::string& method, const FloatArray& x, double n) {
  const cosn::PreparedMethod prepared = take_or_throw(cosn::prepare(method, n));
  py::array_t<float> y(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  const std::span<const float> in(x.data(), static_cast<size_t>(x.size()));
  const std::span<float> out(y.mutable_data(), static_cast<size_t>(y.size()));
  Status status;
  {
    py::gil_scoped_release release;
    status = cosn::eval(prepared, in, out);
  }
  throw_if_error(status);
  return y;
}

py::array_t<double> reference(const DoubleArray& x, double n) {
  py::array_t<double> y(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
  const double* in = x.data();
  double* out = y.mutable_data();
  const py::ssize_t size = x.size();
  py::gil_scoped_release release;
  for (py::ssize_t i = 0; i < size; ++i) out[i] = cosn::reference(in[i], n);
  return y;
}

}  // namespace

void bind_cosn(py::module_& m) {
  py::module_ c = m.def_submodule("cosn", "The cos^n methods: cosn(x, n) = x^n for x > 0, else 0.");
  c.def("methods", &methods,
        "Every method, in a stable order (references first): a list of dicts with name, formula, "
        "source, bound_kind ('certified' or 'estimated') and nominal_ns (relative cost, ns per "
        "eight values on a reference machine; only the order is meaningful).");
  c.def("eval", &eval, py::arg("method"), py::arg("x"), py::arg("n"),
        "The method prepared for exponent n (0..10000) applied to every element of x (converted "
        "to float32): a new float32 array of x's shape. Raises specula.Error for an unknown "
        "method or n out of range.");
  c.def("reference", &reference, py::arg("x"), py::arg("n"),
        "The double-precision reference of every element of x: 0 for x <= 0 or NaN, 1 for "
        "x >= 1, else x**n with n clamped to [0, 10000]; a new float64 array of x's shape.");
  c.def("bound", [](const std::string& method, double n) {
    return take_or_throw(cosn::prepare(method, n)).bound();
  }, py::arg("method"), py::arg("n"),
        "Upper bound of max |eval(x) - x^n| over x in [0, 1] for this n, of the method's kind.");
  c.def("bound_kind", [](const std::string& method) {
    return std::string(cosn::to_string(take_or_throw(cosn::prepare(method, 1.0)).bound_kind()));
  }, py::arg("method"), "'certified' (proved) or 'estimated' (found by dense sampling).");
}

}  // namespace specula::python
