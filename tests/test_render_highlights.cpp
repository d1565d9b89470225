// Highlights are where geometry says: a sphere lit from the eye has its highlight at the centre
// pixel (both models); with an off-axis light, Phong's highlight sits where R·V = 1, i.e. where
// the normal bisects L and V.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

#include "renderer/scene_frame.h"
#include "scene/builtin_scenes.h"

namespace specula {
namespace {

Scene one_sphere(ShadingModel model) {
  Scene s;
  Material m;
  m.ka = glm::vec3(0.0f);
  m.kd = glm::vec3(0.1f);
  m.ks = glm::vec3(0.8f);
  m.shininess = 200.0f;
  m.model = model;
  s.materials.push_back(m);
  s.meshes.push_back(uv_sphere(256, 128));
  s.instances.push_back(Instance{});
  return s;
}

// The pixel with the largest red value of a float render.
glm::ivec2 brightest_pixel(const Scene& scene, const FrameOptions& o) {
  std::vector<float> rgba(static_cast<size_t>(o.width) * o.height * 4);
  raster::Target t;
  t.format = raster::Target::Format::rgba32f_linear;
  t.pixels = rgba.data();
  t.row_stride_bytes = static_cast<size_t>(o.width) * 4 * sizeof(float);
  render_scene(scene, o, t);
  size_t best = 0;
  for (size_t p = 0; p < rgba.size() / 4; ++p)
    if (rgba[p * 4] > rgba[best * 4]) best = p;
  return {static_cast<int>(best % o.width), static_cast<int>(best / o.width)};
}

TEST(RenderHighlights, LightAtTheEyePutsTheHighlightAtTheCentrePixel) {
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn}) {
    Scene s = one_sphere(model);
    Camera cam;
    cam.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 4.0f));
    cam.yfov = 0.7f;
    s.cameras.push_back(cam);
    Light l;
    l.position = {0.0f, 0.0f, 4.0f};
    l.intensity = 9.0f;
    s.lights.push_back(l);
    FrameOptions o;
    o.width = o.height = 161;  // odd: the image centre is the centre of pixel (80, 80)
    EXPECT_EQ(brightest_pixel(s, o), glm::ivec2(80, 80)) << (model == ShadingModel::phong ? "phong" : "blinn");
  }
}

TEST(RenderHighlights, PhongHighlightSitsWhereReflectionMeetsTheViewer) {
  // Orthographic camera down -z: V = +z everywhere. Directional light from L. R·V = 1 where
  // N = normalize(L + V); on the unit sphere that point is N itself, seen at pixel (N.x, N.y).
  Scene s = one_sphere(ShadingModel::phong);
  Camera cam;
  cam.type = Camera::Type::orthographic;
  cam.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 5.0f));
  cam.xmag = cam.ymag = 1.2f;
  cam.znear = 0.1f;
  cam.zfar = 10.0f;
  s.cameras.push_back(cam);
  const glm::vec3 to_light = glm::normalize(glm::vec3(0.8f, 0.45f, 1.0f));
  Light l;
  l.type = LightType::directional;
  l.direction = -to_light;
  l.intensity = 1.0f;
  s.lights.push_back(l);
  FrameOptions o;
  o.width = o.height = 241;
  const glm::vec3 n = glm::normalize(to_light + glm::vec3(0.0f, 0.0f, 1.0f));
  // Pixel centres: x_world = (px + 0.5) / 241 * 2.4 - 1.2; y flips.
  const glm::vec2 expected((n.x + 1.2f) / 2.4f * 241.0f - 0.5f, (1.2f - n.y) / 2.4f * 241.0f - 0.5f);
  const glm::ivec2 got = brightest_pixel(s, o);
  EXPECT_LE(std::abs(got.x - expected.x), 1.0f) << got.x << " vs " << expected.x;
  EXPECT_LE(std::abs(got.y - expected.y), 1.0f) << got.y << " vs " << expected.y;
  // And it is not where the diffuse peak (N = L) is.
  const glm::vec2 diffuse_peak((to_light.x + 1.2f) / 2.4f * 241.0f, (1.2f - to_light.y) / 2.4f * 241.0f);
  EXPECT_GT(glm::length(glm::vec2(got) - diffuse_peak), 10.0f);
}

}  // namespace
}  // namespace specula
