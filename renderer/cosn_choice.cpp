// The cos^n method per material (see renderer/cosn_choice.h).
#include "renderer/cosn_choice.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "shading/shading_material.h"

namespace specula {
namespace {

constexpr double kLevelsPerLinearUnit = 255.0 * 12.92;  // steepest slope of the sRGB curve

std::string material_label(const Scene& scene, size_t index) {
  const std::string& name = scene.materials[index].name;
  return name.empty() ? "material " + std::to_string(index) : name;
}

// Distance (m) from p to the axis-aligned box [lo, hi]; 0 inside.
float distance_to_box(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
  return glm::length(d);
}

struct InstanceBounds {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
};

std::vector<InstanceBounds> instance_bounds(const Scene& scene) {
  std::vector<InstanceBounds> out(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
      const glm::vec3 w = glm::vec3(inst.world * glm::vec4(p, 1.0f));
      out[i].lo = glm::min(out[i].lo, w);
      out[i].hi = glm::max(out[i].hi, w);
    }
  }
  return out;
}

// Per material: max over channels of sum_i ks·IP_i, IP_i at the material's nearest geometry to
// light i (an error e in S moves a linear channel by at most e times this).
std::vector<double> specular_scale_per_material(const Scene& scene,
                                                const std::vector<ShadingLight>& lights) {
  const std::vector<InstanceBounds> bounds = instance_bounds(scene);
  std::vector<double> scale(scene.materials.size(), 0.0);
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    glm::dvec3 sum(0.0);
    for (const ShadingLight& light : lights) {
      float nearest = std::numeric_limits<float>::infinity();
      for (size_t i = 0; i < scene.instances.size(); ++i) {
        if (scene.meshes[scene.instances[i].mesh].material != m) continue;
        nearest = std::min(nearest, distance_to_box(light.position, bounds[i].lo, bounds[i].hi));
      }
      if (nearest == std::numeric_limits<float>::infinity()) continue;  // material unused
      const double ip = max_irradiance(light, nearest);
      sum += glm::dvec3(scene.materials[m].ks) * ip;
    }
    scale[m] = std::max({sum.x, sum.y, sum.z});
  }
  return scale;
}

std::vector<const cosn::Method*> methods_by_cost() {
  std::vector<const cosn::Method*> v(cosn::all_methods().begin(), cosn::all_methods().end());
  std::stable_sort(v.begin(), v.end(), [](const cosn::Method* a, const cosn::Method* b) {
    return a->nominal_ns < b->nominal_ns;
  });
  return v;
}

// The method name material m asks for: its per-material override, else the frame's.
const std::string& requested_method(const FrameOptions& options, size_t m) {
  for (const MaterialCosnOverride& o : options.material_cosn)
    if (o.material == static_cast<int>(m)) return o.method;
  return options.cosn;
}

}  // namespace

std::vector<ShadingLight> prepare_frame_lights(const Scene& scene, const FrameOptions& options) {
  std::vector<ShadingLight> lights;
  lights.reserve(scene.lights.size());
  for (const Light& l : scene.lights)
    lights.push_back(prepare_light(l, scene.exposure * options.exposure));
  return lights;
}

ChosenMethods choose_methods(const Scene& scene, const FrameOptions& options,
                             const std::vector<ShadingLight>& lights) {
  ChosenMethods out;
  const std::vector<double> scale = specular_scale_per_material(scene, lights);
  static const std::vector<const cosn::Method*> candidates = methods_by_cost();
  const cosn::Method* exact = cosn::find_method("exact");
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    const std::string& requested = requested_method(options, m);
    const bool automatic = requested == "auto";
    const double n = effective_shininess(scene.materials[m], options.overrides);
    // The exponent the shader hands the method (Blinn: n/2 of (N·H)^2), whose bound is S's.
    const double shader_n = cosn_exponent(effective_model(scene.materials[m], options.overrides), n);
    // Auto's fallback, when nothing cheaper fits, is exact.
    const cosn::Method* pick = automatic ? exact : cosn::find_method(requested);
    double bound = -1.0, skip_below = 0.0;  // bound < 0: pick not prepared yet
    if (automatic) {
      for (const cosn::Method* c : candidates) {
        const double b = c->prepare(shader_n).bound;
        if (b * scale[m] * kLevelsPerLinearUnit <= options.tolerance) {
          pick = c;
          bound = b;
          break;
        }
      }
    }
    if (bound < 0.0) bound = pick->prepare(shader_n).bound;
    if (automatic && shader_n > 0.0) {
      // The highlight tail x^n <= half the tolerance is not shown (S = 0 there, not evaluated).
      // A lane is either skipped or evaluated, so its error is the tail's or the method's.
      // scale 0 (no ks, or unlit): nothing of S shows, all of it is skipped at no error.
      const double tail = 0.5 * options.tolerance / (scale[m] * kLevelsPerLinearUnit);
      skip_below = tail >= 1.0 ? 1.0 : std::pow(tail, 1.0 / shader_n);
      if (scale[m] > 0.0) bound = std::max(bound, std::pow(skip_below, shader_n));
    }
    out.methods.push_back(pick);
    out.choices.push_back({material_label(scene, m), std::string(pick->name), n, bound,
                           bound * scale[m] * kLevelsPerLinearUnit, skip_below});
  }
  return out;
}

std::vector<MaterialChoice> choose_cosn_methods(const Scene& scene, const FrameOptions& options) {
  validate_frame_options(scene, options);
  return choose_methods(scene, options, prepare_frame_lights(scene, options)).choices;
}

}  // namespace specula
