// Lights (contract in gltf_lights.h).
#include "scene/gltf_lights.h"

#include <algorithm>
#include <cmath>

namespace specula::gltf {

Light placed_light(const GltfSource& source, int node_index, const tinygltf::Value& extension,
                   const glm::dmat4& world) {
  const tinygltf::Model& model = source.model;
  const std::string where = "node " + std::to_string(node_index);
  if (!extension.IsObject() || !extension.Has("light") || !extension.Get("light").IsNumber())
    source.fail(where + ": KHR_lights_punctual needs a light index");
  const int index = extension.Get("light").GetNumberAsInt();
  if (index < 0 || size_t(index) >= model.lights.size())
    source.fail(where + ": light index " + std::to_string(index) + " is out of range (the file has " +
                std::to_string(model.lights.size()) + " lights)");
  const tinygltf::Light& l = model.lights[size_t(index)];
  const std::string lwhere = "light " + std::to_string(index);
  Light light;
  if (l.type == "point") {
    light.type = LightType::point;
  } else if (l.type == "spot") {
    light.type = LightType::spot;
    light.inner_cone = float(l.spot.innerConeAngle);
    light.outer_cone = float(l.spot.outerConeAngle);
    if (!(light.inner_cone >= 0.0f && light.inner_cone < light.outer_cone &&
          light.outer_cone <= 1.5707964f))
      source.fail(lwhere + ": spot cone angles must satisfy 0 <= inner < outer <= pi/2");
  } else if (l.type == "directional") {
    light.type = LightType::directional;
  } else {
    source.fail(lwhere + " has the unknown type \"" + l.type + "\"");
  }
  if (!l.color.empty()) {
    if (l.color.size() != 3) source.fail(lwhere + ": color must have 3 numbers");
    light.color = glm::vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
  }
  light.intensity = float(l.intensity);
  light.range = float(l.range);
  if (!(glm::all(glm::greaterThanEqual(light.color, glm::vec3(0.0f))) &&
        std::isfinite(light.color.x + light.color.y + light.color.z)))
    source.fail(lwhere + ": color must be finite and non-negative");
  if (!(light.intensity >= 0.0f && std::isfinite(light.intensity)))
    source.fail(lwhere + ": intensity must be finite and non-negative");
  if (!(light.range >= 0.0f && std::isfinite(light.range)))
    source.fail(lwhere + ": range must be positive");
  light.position = glm::vec3(world[3]);
  const glm::dvec3 dir = glm::dmat3(world) * glm::dvec3(0.0, 0.0, -1.0);
  if (!(glm::length(dir) > 0.0)) source.fail(where + " places a light with a degenerate matrix");
  light.direction = glm::vec3(glm::normalize(dir));
  return light;
}

float balanced_exposure(const Scene& scene) {
  const Bounds b = world_bounds(scene);
  const glm::vec3 centre = b.empty() ? glm::vec3(0.0f) : 0.5f * (b.min + b.max);
  const double radius =
      b.empty() ? 1.0 : std::max(0.5 * glm::length(glm::dvec3(b.max - b.min)), 1e-6);
  double irradiance = 0.0;
  for (const Light& l : scene.lights) {
    if (l.type == LightType::directional) {
      irradiance += l.intensity;
    } else {
      const double d = std::max(double(glm::length(l.position - centre)), radius);
      irradiance += l.intensity / (d * d);
    }
  }
  return irradiance > 0.0 && std::isfinite(1.0 / irradiance) ? float(1.0 / irradiance) : 1.0f;
}

void add_default_light_rig(Scene& scene) {
  auto directional = [&](glm::vec3 from, float lux) {
    Light l;
    l.type = LightType::directional;
    l.intensity = lux;
    l.direction = -glm::normalize(from);
    scene.lights.push_back(l);
  };
  directional({0.5f, 1.0f, 0.7f}, 0.6f);    // key: above, right, in front
  directional({-0.8f, 0.3f, 0.6f}, 0.25f);  // fill: left, in front
  directional({0.0f, -0.4f, -1.0f}, 0.15f); // back: below, behind
  scene.exposure = 1.0f;
}

}  // namespace specula::gltf
