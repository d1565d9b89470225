// Loads a glTF file and renders it with the library's defaults (cos^n chosen per material within
// 1 level, every core) into a PPM: the same pixels as `specula render FILE -o OUT.ppm`.
// Usage: load_gltf FILE.gltf|FILE.glb OUT.ppm [WIDTH HEIGHT]
#include <specula/specula.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../ppm.h"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 5) {
    std::fprintf(stderr, "usage: %s FILE.gltf OUT.ppm [WIDTH HEIGHT]\n", argv[0]);
    return 2;
  }
  const int width = argc == 5 ? std::atoi(argv[3]) : 1280;
  const int height = argc == 5 ? std::atoi(argv[4]) : 720;
  specula::Result<specula::LoadedScene> loaded = specula::load_gltf(argv[1]);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().c_str());
    return 1;
  }
  for (const std::string& w : loaded->warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (width < 1 || height < 1) {
    std::fprintf(stderr, "size %dx%d is empty\n", width, height);
    return 2;
  }
  std::vector<uint8_t> pixels(static_cast<std::size_t>(width) * height * 4);
  const specula::ImageView view{pixels.data(), width, height, static_cast<std::size_t>(width) * 4,
                                specula::PixelFormat::rgba8_srgb};
  specula::Renderer renderer;
  if (const specula::Status s = renderer.render(loaded->scene, {}, view); !s) {
    std::fprintf(stderr, "render: %s\n", s.error().c_str());
    return 1;
  }
  if (!write_ppm(argv[2], pixels, width, height)) {
    std::fprintf(stderr, "%s: cannot write\n", argv[2]);
    return 1;
  }
  return 0;
}
