// The pieces of the specula._core extension, each bound in its own file, and the one rule for
// errors: a specula error value becomes a specula.Error (a RuntimeError) carrying its message;
// a bad argument the binding itself rejects raises ValueError.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <vector>

#include <specula/result.h>
#include <specula/scene.h>

namespace specula::python {

// Raised as specula.Error (registered in module.cpp).
struct LibraryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline void throw_if_error(const Status& status) {
  if (!status) throw LibraryError(status.error());
}

template <class T>
T take_or_throw(Result<T>&& result) {
  if (!result) throw LibraryError(result.error());
  return std::move(result).value();
}

// What specula.Scene holds: the scene and what loading it ignored or replaced. Immutable once
// made, so renders on several threads may read it at once.
struct SceneHandle {
  Scene scene;
  std::vector<std::string> warnings;
  std::string name;  // the file, "<bytes>" name or built-in name it came from
};

void bind_scene(pybind11::module_& m);   // Scene, load_gltf, builtin_scene
void bind_render(pybind11::module_& m);  // Renderer, render
void bind_cosn(pybind11::module_& m);    // the cosn submodule

}  // namespace specula::python
