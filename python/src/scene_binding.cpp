// specula.Scene, specula.load_gltf and specula.builtin_scene (specula/scene.h). Loading runs
// without the GIL.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include <specula/scene.h>

#include "bindings.h"

namespace py = pybind11;

namespace specula::python {
namespace {

size_t triangle_count(const Scene& scene) {
  size_t triangles = 0;
  for (const Instance& instance : scene.instances)
    if (instance.mesh < scene.meshes.size()) triangles += scene.meshes[instance.mesh].indices.size() / 3;
  return triangles;
}

bool is_bytes_like(const py::object& source) {
  return py::isinstance<py::bytes>(source) || py::isinstance<py::bytearray>(source) ||
         py::isinstance<py::memoryview>(source);
}

std::shared_ptr<SceneHandle> load(const py::object& source, const py::object& name,
                                  const py::object& base_folder, int scene_index) {
  GltfLoadOptions options;
  options.scene = scene_index;
  auto handle = std::make_shared<SceneHandle>();
  if (is_bytes_like(source)) {
    const py::buffer_info bytes = py::buffer(source).request();
    if (bytes.ndim != 1 || bytes.itemsize != 1)
      throw py::value_error("load_gltf: bytes must be a flat buffer of bytes");
    handle->name = name.is_none() ? std::string("<bytes>") : py::str(name).cast<std::string>();
    const std::filesystem::path folder =
        base_folder.is_none() ? std::filesystem::path()
                              : std::filesystem::path(py::str(py::module_::import("os").attr(
                                    "fspath")(base_folder)).cast<std::string>());
    const std::span<const std::byte> span(static_cast<const std::byte*>(bytes.ptr),
                                          static_cast<size_t>(bytes.size));
    Result<LoadedScene> loaded = Error{};
    {
      py::gil_scoped_release release;
      loaded = load_gltf(span, handle->name, folder, options);
    }
    LoadedScene value = take_or_throw(std::move(loaded));
    handle->scene = std::move(value.scene);
    handle->warnings = std::move(value.warnings);
    return handle;
  }
  if (!name.is_none() || !base_folder.is_none())
    throw py::value_error("load_gltf: name and base_folder go with bytes, not with a path");
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source)).cast<std::string>();
  handle->name = path;
  Result<LoadedScene> loaded = Error{};
  {
    py::gil_scoped_release release;
    loaded = load_gltf(std::filesystem::path(path), options);
  }
  LoadedScene value = take_or_throw(std::move(loaded));
  handle->scene = std::move(value.scene);
  handle->warnings = std::move(value.warnings);
  return handle;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<SceneHandle, std::shared_ptr<SceneHandle>>(
      m, "Scene", "A scene to render: from load_gltf() or builtin_scene(). Immutable.")
      .def_readonly("name", &SceneHandle::name, "The file, bytes name or built-in name.")
      .def_readonly("warnings", &SceneHandle::warnings,
                    "What loading ignored or replaced, one line each.")
      .def_property_readonly("triangles", [](const SceneHandle& s) { return triangle_count(s.scene); },
                             "Triangles drawn: those of every instance's mesh.")
      .def_property_readonly("cameras", [](const SceneHandle& s) { return s.scene.cameras.size(); })
      .def_property_readonly("lights", [](const SceneHandle& s) { return s.scene.lights.size(); })
      .def_property_readonly("materials", [](const SceneHandle& s) {
        py::list names;
        for (const Material& material : s.scene.materials) names.append(material.name);
        return names;
      }, "The materials' names, in index order.")
      .def("__repr__", [](const SceneHandle& s) {
        return "<specula.Scene '" + s.name + "': " + std::to_string(triangle_count(s.scene)) +
               " triangles, " + std::to_string(s.scene.cameras.size()) + " cameras>";
      });

  m.def("load_gltf", &load, py::arg("source"), py::arg("name") = py::none(),
        py::arg("base_folder") = py::none(), py::arg("scene") = -1,
        R"(Loads a glTF 2.0 scene (.gltf or .glb, told by content).

source: a path (str or os.PathLike), or the file's bytes (bytes, bytearray, memoryview); with
bytes, `name` stands for the file name in messages and `base_folder` resolves external buffers.
scene: the glTF scene index; -1: the file's own. Raises specula.Error with the library's message
(it starts with the file name).)");

  m.def("builtin_scene", [](const std::string& name) {
    auto handle = std::make_shared<SceneHandle>();
    handle->scene = take_or_throw(builtin_scene(name));
    handle->name = name;
    return handle;
  }, py::arg("name"), "A built-in scene: 'default', 'large' or 'sphere:N[:LIGHTS]'.");
  m.def("builtin_scene_names", &builtin_scene_names, "The names builtin_scene() takes.");
}

}  // namespace specula::python
