// specula.Renderer and specula.render (specula/renderer.h): a frame rendered straight into the
// memory of a new numpy array, which owns it (no copy), with the GIL released while it renders.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <specula/renderer.h>

#include "bindings.h"

namespace py = pybind11;

namespace specula::python {
namespace {

std::optional<ShadingModel> parse_model(const std::optional<std::string>& model) {
  if (!model) return std::nullopt;
  if (*model == "phong") return ShadingModel::phong;
  if (*model == "blinn") return ShadingModel::blinn;
  throw py::value_error("model '" + *model + "': use 'phong', 'blinn' or None");
}

py::dict report_dict(const FrameReport& r) {
  py::list materials;
  for (const MaterialReport& m : r.materials) {
    py::dict d;
    d["material"] = m.material;
    d["method"] = m.method;
    d["n"] = m.n;
    d["bound"] = m.bound;
    d["bound_certified"] = m.bound_certified;
    d["bound_levels"] = m.bound_levels;
    materials.append(d);
  }
  py::dict d;
  d["wall_seconds"] = r.wall_seconds;
  d["setup_seconds"] = r.setup_seconds;
  d["raster_seconds"] = r.raster_seconds;
  d["shade_seconds"] = r.shade_seconds;
  d["resolve_seconds"] = r.resolve_seconds;
  d["triangles_in"] = r.triangles_in;
  d["triangles_culled"] = r.triangles_culled;
  d["triangles_clipped"] = r.triangles_clipped;
  d["triangles_invalid"] = r.triangles_invalid;
  d["triangles_rasterized"] = r.triangles_rasterized;
  d["samples_shaded"] = r.samples_shaded;
  d["threads"] = r.threads;
  d["materials"] = materials;
  return d;
}

// A Renderer and the report of its last frame. One frame at a time: a render() on another
// thread while one runs raises specula.Error ("busy").
class PyRenderer {
 public:
  explicit PyRenderer(int threads) {
    if (threads < 0) throw py::value_error("threads " + std::to_string(threads) + " is negative");
    RendererOptions options;
    options.threads = threads;
    renderer_ = std::make_unique<Renderer>(options);
    throw_if_error(renderer_->status());
  }

  int threads() const { return renderer_->threads(); }
  py::dict last_report() const { return report_dict(report_); }

  // Pixel sizes outside the library's range are passed on with an empty array and a placeholder
  // pointer, so that the library reports the size (its message) and nothing large is allocated;
  // an error writes nothing to the view.
  py::array render(const SceneHandle& scene, int width, int height,
                   const std::optional<std::string>& model, const std::string& cosn,
                   std::optional<float> n, int ssaa, bool linear, int camera, double tolerance,
                   float exposure) {
    RenderOptions options;
    options.model = parse_model(model);
    options.cosn = cosn;
    options.shininess = n;
    options.ssaa = ssaa;
    options.camera = camera;
    options.tolerance = tolerance;
    options.exposure = exposure;
    const bool sized = width >= 1 && width <= 16384 && height >= 1 && height <= 16384;
    const py::ssize_t rows = sized ? height : 0, columns = sized ? width : 0;
    py::array image = linear ? py::array(py::array_t<float>({rows, columns, py::ssize_t{4}}))
                             : py::array(py::array_t<uint8_t>({rows, columns, py::ssize_t{4}}));
    ImageView view;
    alignas(16) std::byte placeholder[16];
    view.pixels = sized ? image.mutable_data() : static_cast<void*>(placeholder);
    view.width = width;
    view.height = height;
    view.format = linear ? PixelFormat::rgba32f_linear : PixelFormat::rgba8_srgb;
    view.row_stride_bytes = static_cast<size_t>(width > 0 ? width : 0) * bytes_per_pixel(view.format);
    Status status;
    {
      py::gil_scoped_release release;
      status = renderer_->render(scene.scene, options, view, &report_);
    }
    throw_if_error(status);
    return image;
  }

 private:
  std::unique_ptr<Renderer> renderer_;
  FrameReport report_;
};

constexpr const char* kRenderDoc = R"(Renders `scene` into a new numpy array and returns it.

The array is H x W x 4 (R, G, B, A): uint8 with sRGB-encoded colour (the exact table) or, with
linear=True, float32 linear. The frame is drawn straight into the array's memory, which the array
owns. model: 'phong' or 'blinn' replaces every material's model (None: the materials'). cosn: a
method name (specula.cosn.methods()), 'exact' or 'auto' (per material, the cheapest method whose
bound keeps every 8-bit level within `tolerance` levels). n: replaces every material's exponent
(the model's own n, 0..10000). ssaa: 1, 2 or 4 (ssaa x ssaa samples per pixel). camera: index
into the scene's cameras (-1: the first, or a framing camera). The bytes do not depend on the
thread count. Errors raise specula.Error with the library's message; a bad model ValueError.)";

const std::string& render_function_doc() {
  static const std::string doc = std::string(kRenderDoc) +
      "\n\nthreads: 0 for every CPU this process may run on (its affinity); a Renderer is made "
      "for this call (keep a specula.Renderer to reuse one).";
  return doc;
}

}  // namespace

void bind_render(py::module_& m) {
  py::class_<PyRenderer>(m, "Renderer",
                         "A reusable renderer: its worker threads start once, in the constructor.")
      .def(py::init<int>(), py::arg("threads") = 0,
           "threads: 0 for every CPU this process may run on (its affinity), else 1..1024.")
      .def_property_readonly("threads", &PyRenderer::threads,
                             "Worker count, the calling thread included.")
      .def_property_readonly("last_report", &PyRenderer::last_report,
                             "What the last frame cost and drew (times in seconds), as a dict.")
      .def("render", &PyRenderer::render, py::arg("scene"), py::kw_only(),
           py::arg("width") = 1280, py::arg("height") = 720, py::arg("model") = py::none(),
           py::arg("cosn") = "auto", py::arg("n") = py::none(), py::arg("ssaa") = 1,
           py::arg("linear") = false, py::arg("camera") = -1, py::arg("tolerance") = 1.0,
           py::arg("exposure") = 1.0f, kRenderDoc);

  m.def("render",
        [](const SceneHandle& scene, int width, int height, const std::optional<std::string>& model,
           const std::string& cosn, std::optional<float> n, int threads, int ssaa, bool linear,
           int camera, double tolerance, float exposure) {
          PyRenderer renderer(threads);
          return renderer.render(scene, width, height, model, cosn, n, ssaa, linear, camera,
                                 tolerance, exposure);
        },
        py::arg("scene"), py::kw_only(), py::arg("width") = 1280, py::arg("height") = 720,
        py::arg("model") = py::none(), py::arg("cosn") = "auto", py::arg("n") = py::none(),
        py::arg("threads") = 0, py::arg("ssaa") = 1, py::arg("linear") = false,
        py::arg("camera") = -1, py::arg("tolerance") = 1.0, py::arg("exposure") = 1.0f,
        render_function_doc().c_str());
}

}  // namespace specula::python
