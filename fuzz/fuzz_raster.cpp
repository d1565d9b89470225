// libFuzzer target: triangle setup, clipping and rasterization on arbitrary vertex and index data
// through the public API. The input is read as: sizes and options (4 bytes), a camera (8 floats),
// then vertices (3 floats each: any bit pattern, so NaN, +-inf, huge, subnormal) and indices
// (uint32: any value, so out of range). Expected: an error value or a render, never a crash or
// undefined behaviour, and every pixel of a render finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "specula/specula.h"

namespace {

struct Reader {
  const uint8_t* data;
  size_t size;
  template <class T>
  T next() {
    T v{};
    const size_t n = size < sizeof(T) ? size : sizeof(T);
    std::memcpy(&v, data, n);
    data += n;
    size -= n;
    return v;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in{data, size};
  const uint8_t shape = in.next<uint8_t>(), flags = in.next<uint8_t>();
  const int width = 1 + in.next<uint8_t>() % 64, height = 1 + in.next<uint8_t>() % 64;

  specula::Scene scene;
  scene.materials.push_back(specula::Material{});
  scene.materials[0].double_sided = flags & 1;
  specula::Light light;
  light.type = (flags & 2) ? specula::LightType::directional : specula::LightType::point;
  light.position = {0.0f, 1.0f, 2.0f};
  scene.lights.push_back(light);
  specula::Camera camera;
  camera.type = (flags & 4) ? specula::Camera::Type::orthographic : specula::Camera::Type::perspective;
  camera.yfov = in.next<float>();
  camera.znear = in.next<float>();
  camera.zfar = in.next<float>();
  camera.xmag = in.next<float>();
  camera.ymag = in.next<float>();
  camera.world[3] = glm::vec4(in.next<float>(), in.next<float>(), in.next<float>(), 1.0f);
  scene.cameras.push_back(camera);

  specula::Mesh mesh;
  const size_t vertices = 1 + shape % 32;
  for (size_t i = 0; i < vertices; ++i) {
    const float x = in.next<float>(), y = in.next<float>(), z = in.next<float>();
    mesh.positions.push_back({x, y, z});
  }
  mesh.normals.assign(vertices, glm::vec3(0.0f, 0.0f, 1.0f));
  if (flags & 8) mesh.normals[0] = mesh.positions[0];  // any normal, zero and NaN included
  while (in.size >= 4) mesh.indices.push_back(in.next<uint32_t>() % (flags & 16 ? 0xFFFFFFFFu : vertices + 2));
  scene.meshes.push_back(std::move(mesh));
  scene.instances.push_back(specula::Instance{0, glm::mat4(1.0f)});

  specula::RenderOptions options;
  options.ssaa = (flags & 32) ? 2 : 1;
  options.shininess = (flags & 64) ? 10000.0f : 0.0f;
  specula::Renderer renderer(specula::RendererOptions{1, {}});
  std::vector<float> rgba(size_t(width) * size_t(height) * 4);
  const specula::ImageView view{rgba.data(), width, height, size_t(width) * 16,
                                specula::PixelFormat::rgba32f_linear};
  if (renderer.render(scene, options, view).ok())
    for (float v : rgba)
      if (!std::isfinite(v)) std::abort();  // a NaN or infinite pixel
  return 0;
}
