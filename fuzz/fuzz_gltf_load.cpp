// libFuzzer target: specula::load_gltf on arbitrary bytes (a .gltf's JSON or a .glb, told by
// content), leniently and strictly, then a 16 x 16 render of what loads. Expected: an error
// value or a scene, never a crash, a leak or undefined behaviour; a loaded scene renders or is
// an error value, and every pixel it renders is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <vector>

#include "specula/specula.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  // External buffers resolve against a folder that does not exist, so no input reads a file.
  const std::filesystem::path nowhere = "/nonexistent-specula-fuzz";
  specula::GltfLoadOptions strict;
  strict.strict = true;
  (void)specula::load_gltf(bytes, "fuzz.gltf", nowhere, strict);
  specula::Result<specula::LoadedScene> loaded = specula::load_gltf(bytes, "fuzz.gltf", nowhere);
  if (!loaded.ok()) return 0;
  specula::Renderer renderer(specula::RendererOptions{1, {}});
  std::vector<float> rgba(16 * 16 * 4);
  const specula::ImageView view{rgba.data(), 16, 16, 16 * 16, specula::PixelFormat::rgba32f_linear};
  if (renderer.render(loaded->scene, {}, view).ok())
    for (float v : rgba)
      if (!std::isfinite(v)) std::abort();  // a loaded scene rendered a NaN or infinite pixel
  return 0;
}
