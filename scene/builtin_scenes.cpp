#include "scene/builtin_scenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace specula {
namespace {

constexpr std::array<float, 6> kRowExponents = {1.0f, 8.0f, 32.0f, 128.0f, 512.0f, 1000.0f};

// Diffuse colours of the six columns (linear RGB): distinct hues of moderate value so that
// highlights stay visible and below white.
constexpr std::array<glm::vec3, 6> kColumnColors = {
    glm::vec3(0.60f, 0.08f, 0.06f), glm::vec3(0.62f, 0.32f, 0.04f), glm::vec3(0.40f, 0.50f, 0.05f),
    glm::vec3(0.05f, 0.42f, 0.20f), glm::vec3(0.05f, 0.20f, 0.55f), glm::vec3(0.34f, 0.08f, 0.40f)};

// Specular reflectance per column: broad lobes (small n) reflect less at their peak, so that the
// n = 1 and n = 8 highlights, which cover much of the sphere, do not wash it out or clip.
constexpr std::array<float, 6> kColumnSpecular = {0.10f, 0.22f, 0.32f, 0.40f, 0.42f, 0.42f};

Camera look_at_camera(glm::vec3 eye, glm::vec3 target, float yfov) {
  Camera c;
  c.name = "builtin";
  c.world = glm::inverse(glm::lookAt(eye, target, glm::vec3(0.0f, 1.0f, 0.0f)));
  c.yfov = yfov;
  c.znear = 0.1f;
  return c;
}

// Three coloured point lights (candela) placed for a scene centred at the origin, in front of
// it; IP at the spheres is about 0.4-0.6 each, so that no highlight clips at exposure 1.
void add_row_lights(Scene& s, float scale) {
  Light key;
  key.color = {1.0f, 0.86f, 0.70f};  // warm
  key.position = glm::vec3(-6.0f, 6.0f, 8.0f) * scale;
  key.intensity = 60.0f * scale * scale;
  Light cool;
  cool.color = {0.55f, 0.72f, 1.0f};  // cool blue
  cool.position = glm::vec3(7.0f, 3.0f, 7.0f) * scale;
  cool.intensity = 45.0f * scale * scale;
  Light rim;
  rim.color = {0.7f, 1.0f, 0.75f};  // green, low
  rim.position = glm::vec3(0.0f, -7.0f, 6.0f) * scale;
  rim.intensity = 30.0f * scale * scale;
  s.lights = {key, cool, rim};
  s.ambient = glm::vec3(0.04f);
}

Material sphere_material(int column, ShadingModel model) {
  Material m;
  m.name = std::string(model == ShadingModel::phong ? "phong" : "blinn") + " n=" +
           std::to_string(static_cast<int>(kRowExponents[column]));
  m.kd = kColumnColors[column];
  m.ka = m.kd;
  m.ks = glm::vec3(kColumnSpecular[column]);
  m.shininess = kRowExponents[column];
  m.model = model;
  return m;
}

// 12 materials: index = row * 6 + column, row 0 Phong, row 1 Blinn.
void add_row_materials(Scene& s) {
  for (ShadingModel model : {ShadingModel::phong, ShadingModel::blinn})
    for (int col = 0; col < 6; ++col) s.materials.push_back(sphere_material(col, model));
}

// A grid of spheres of radius 1, `columns` x `rows`, spacing `pitch`, centred at the origin in
// the z = 0 plane; sphere (c, r) uses material material_of(c, r).
template <class MaterialOf>
void add_sphere_grid(Scene& s, const Mesh& sphere, int columns, int rows, float pitch,
                     MaterialOf material_of) {
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < columns; ++c) {
      Mesh m = sphere;
      m.material = material_of(c, r);
      s.meshes.push_back(std::move(m));
      Instance inst;
      inst.mesh = static_cast<uint32_t>(s.meshes.size() - 1);
      const float x = (c - 0.5f * (columns - 1)) * pitch;
      const float y = (0.5f * (rows - 1) - r) * pitch;
      inst.world = glm::translate(glm::mat4(1.0f), glm::vec3(x, y, 0.0f));
      s.instances.push_back(inst);
    }
  }
}

Scene default_scene() {
  Scene s;
  add_row_materials(s);
  add_row_lights(s, 1.0f);
  // Phong row on top (row 0), Blinn below (row 1); columns n = 1 ... 1000.
  add_sphere_grid(s, uv_sphere(96, 48), 6, 2, 2.3f, [](int c, int r) { return r * 6 + c; });
  // A long lens (yfov 0.5 rad from 15.8 m) keeps the outer spheres round.
  s.cameras.push_back(look_at_camera({0.0f, 0.0f, 15.8f}, {0.0f, 0.0f, 0.0f}, 0.5f));
  return s;
}

Scene large_scene() {
  Scene s;
  add_row_materials(s);
  add_row_lights(s, 1.6f);
  // 50 spheres of 2 * 142 * (71 - 1) = 19880 triangles: 994000 in all.
  add_sphere_grid(s, uv_sphere(142, 71), 10, 5, 2.3f,
                  [](int c, int r) { return (r % 2) * 6 + c % 6; });
  s.cameras.push_back(look_at_camera({0.0f, 0.0f, 15.5f}, {0.0f, 0.0f, 0.0f}, 0.8f));
  return s;
}

int parse_positive(std::string_view text, std::string_view whole, const char* what) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || value <= 0)
    throw std::invalid_argument("built-in scene '" + std::string(whole) + "': " + what +
                                " must be a positive integer, not '" + std::string(text) + "'");
  return value;
}

Scene sphere_scene(std::string_view spec, std::string_view whole) {
  const size_t colon = spec.find(':');
  const std::string_view count_text = spec.substr(0, colon);
  const int triangles = parse_positive(count_text, whole, "the triangle count N");
  if (triangles < 8 || triangles > 50'000'000)
    throw std::invalid_argument("built-in scene '" + std::string(whole) +
                                "': the triangle count must be in [8, 50000000]");
  int light_count = 4;
  if (colon != std::string_view::npos) {
    light_count = parse_positive(spec.substr(colon + 1), whole, "the light count");
    if (light_count > 4)
      throw std::invalid_argument("built-in scene '" + std::string(whole) +
                                  "': the light count must be 1 to 4");
  }
  // 2 * segments * (rings - 1) triangles with segments = 2 * rings: N ~ 4 rings^2.
  const int rings = std::max(3, static_cast<int>(std::lround(std::sqrt(triangles / 4.0) + 0.5)));
  Scene s;
  Material m;
  m.name = "sphere";
  m.kd = {0.55f, 0.18f, 0.08f};
  m.ka = m.kd;
  m.ks = glm::vec3(0.4f);
  m.shininess = 32.0f;
  m.model = ShadingModel::blinn;
  s.materials.push_back(m);
  s.meshes.push_back(uv_sphere(2 * rings, rings));
  s.instances.push_back(Instance{});
  // Disc area = 1/3 of a 16:9 frame: radius r on screen = sqrt(16 / (27 pi)) of the frame
  // height = 0.434 h. With yfov 0.8 the half height at distance d is d tan(0.4), and a unit sphere
  // at distance d subtends asin(1/d) ~ 1/d: 1 / (d tan 0.4) = 2 * 0.434 -> d ~ 2.72.
  s.cameras.push_back(look_at_camera({0.0f, 0.0f, 2.72f}, {0.0f, 0.0f, 0.0f}, 0.8f));
  const std::array<glm::vec3, 4> directions = {
      glm::vec3(-0.5f, -0.6f, -0.62f), glm::vec3(0.7f, -0.3f, -0.65f),
      glm::vec3(0.1f, 0.8f, -0.6f), glm::vec3(-0.2f, 0.1f, -0.97f)};
  const std::array<glm::vec3, 4> colors = {glm::vec3(1.0f, 0.9f, 0.8f), glm::vec3(0.5f, 0.65f, 1.0f),
                                           glm::vec3(0.6f, 1.0f, 0.6f), glm::vec3(0.8f, 0.8f, 0.8f)};
  for (int i = 0; i < light_count; ++i) {
    Light l;
    l.type = LightType::directional;
    l.direction = glm::normalize(directions[i]);
    l.color = colors[i];
    l.intensity = 0.9f / light_count + 0.25f;  // lux; keeps the sum below white
    s.lights.push_back(l);
  }
  s.ambient = glm::vec3(0.04f);
  return s;
}

}  // namespace

Mesh uv_sphere(int segments, int rings) {
  Mesh m;
  const float pi = 3.14159265358979f;
  // Vertices: rings + 1 latitude lines (poles duplicated per segment for simple indexing) of
  // segments + 1 points (seam duplicated).
  for (int r = 0; r <= rings; ++r) {
    const float theta = pi * r / rings;  // from +Y (north pole)
    for (int k = 0; k <= segments; ++k) {
      const float phi = 2.0f * pi * k / segments;
      const glm::vec3 p(std::sin(theta) * std::sin(phi), std::cos(theta),
                        std::sin(theta) * std::cos(phi));
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.uvs.emplace_back(static_cast<float>(k) / segments, static_cast<float>(r) / rings);
    }
  }
  const auto at = [segments](int r, int k) { return static_cast<uint32_t>(r * (segments + 1) + k); };
  for (int r = 0; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      // Quad (r,k)-(r,k+1)-(r+1,k+1)-(r+1,k), counter-clockwise seen from outside.
      const uint32_t a = at(r, k), b = at(r + 1, k), c = at(r + 1, k + 1), d = at(r, k + 1);
      if (r != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (r != rings - 1) m.indices.insert(m.indices.end(), {b, c, d});
    }
  }
  return m;
}

bool is_builtin_scene_name(std::string_view name) {
  return name == "default" || name == "large" || name.starts_with("sphere:") || name == "sphere";
}

Scene make_builtin_scene(std::string_view name) {
  if (name == "default") return default_scene();
  if (name == "large") return large_scene();
  if (name.starts_with("sphere:")) return sphere_scene(name.substr(7), name);
  if (name == "sphere")
    throw std::invalid_argument("built-in scene 'sphere' needs a triangle count: sphere:N[:LIGHTS]");
  throw std::invalid_argument("unknown built-in scene '" + std::string(name) +
                              "' (built-ins: default, large, sphere:N[:LIGHTS])");
}

std::string builtin_scene_help() {
  return "Built-in scenes: default (12 spheres, n = 1..1000, Phong top, Blinn below, 3 point "
         "lights), large (~1M triangles), sphere:N[:LIGHTS] (one sphere of ~N triangles, 1-4 "
         "directional lights, default 4)";
}

}  // namespace specula
