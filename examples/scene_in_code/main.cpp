// A scene built in code (a UV sphere, one point light, a camera), rendered into this program's
// own buffer and written as a PPM.  Usage: scene_in_code OUT.ppm
#include <specula/specula.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "../ppm.h"

// A unit sphere of `segments` x `rings` quads, counter-clockwise seen from outside.
static specula::Mesh uv_sphere(int segments, int rings) {
  specula::Mesh mesh;
  const float pi = 3.14159265f;
  for (int r = 0; r <= rings; ++r) {
    for (int s = 0; s <= segments; ++s) {
      const float theta = pi * r / rings, phi = 2 * pi * s / segments;
      const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      mesh.positions.push_back(p);
      mesh.normals.push_back(p);
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
  return mesh;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]);
    return 2;
  }
  specula::Scene scene;
  scene.meshes.push_back(uv_sphere(64, 32));
  specula::Material gold;
  gold.kd = {0.6f, 0.4f, 0.1f};
  gold.ks = {0.5f, 0.45f, 0.3f};
  gold.shininess = 64.0f;  // Blinn exponent
  scene.materials.push_back(gold);
  scene.instances.push_back({0, glm::mat4(1.0f)});
  specula::Light light;
  light.position = {2.0f, 3.0f, 4.0f};
  light.intensity = 30.0f;  // candela
  scene.lights.push_back(light);
  specula::Camera camera;
  camera.world[3] = glm::vec4(0.0f, 0.0f, 3.5f, 1.0f);  // at z = 3.5, looking down -z
  scene.cameras.push_back(camera);

  const int width = 640, height = 480;
  std::vector<uint8_t> pixels(static_cast<std::size_t>(width) * height * 4);
  const specula::ImageView view{pixels.data(), width, height, static_cast<std::size_t>(width) * 4,
                                specula::PixelFormat::rgba8_srgb};
  specula::Renderer renderer;
  specula::FrameReport report;
  if (const specula::Status s = renderer.render(scene, {}, view, &report); !s) {
    std::fprintf(stderr, "render: %s\n", s.error().c_str());
    return 1;
  }
  for (const specula::MaterialReport& m : report.materials)
    std::printf("%s: cos^n by %s (n = %g), at most %.2f levels off exact\n", m.material.c_str(),
                m.method.c_str(), m.n, m.bound_levels);
  if (!write_ppm(argv[1], pixels, width, height)) {
    std::fprintf(stderr, "%s: cannot write\n", argv[1]);
    return 1;
  }
  return 0;
}
