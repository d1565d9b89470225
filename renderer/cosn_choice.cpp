// The cos^n method per material (see renderer/cosn_choice.h).
#include "renderer/cosn_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/glm.hpp>

#include "shading/shading_material.h"

namespace specula {
namespace {

constexpr double kLevelsPerLinearUnit = 255.0 * 12.92;  // steepest slope of the sRGB curve

// Material m's name, or "material m", into `out`.
void assign_material_label(const Scene& scene, size_t m, std::string& out) {
  const std::string& name = scene.materials[m].name;
  if (!name.empty()) {
    out.assign(name);
  } else {
    char label[32];
    const int n = std::snprintf(label, sizeof label, "material %zu", m);
    out.assign(label, static_cast<size_t>(n));
  }
}

// Distance (m) from p to the axis-aligned box [lo, hi]; 0 inside.
float distance_to_box(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
  const glm::vec3 d = glm::max(glm::max(lo - p, p - hi), glm::vec3(0.0f));
  return glm::length(d);
}

// Per material: max over channels of sum_i ks·IP_i, IP_i at the material's nearest geometry to
// light i (an error e in S moves a linear channel by at most e times this). lo, hi: scratch for
// the instances' world bounds.
void specular_scale_per_material(const Scene& scene, const std::vector<ShadingLight>& lights,
                                 std::vector<glm::vec3>& lo, std::vector<glm::vec3>& hi,
                                 std::vector<double>& scale) {
  lo.assign(scene.instances.size(), glm::vec3(std::numeric_limits<float>::max()));
  hi.assign(scene.instances.size(), glm::vec3(-std::numeric_limits<float>::max()));
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const Instance& inst = scene.instances[i];
    for (const glm::vec3& p : scene.meshes[inst.mesh].positions) {
      const glm::vec3 w = glm::vec3(inst.world * glm::vec4(p, 1.0f));
      lo[i] = glm::min(lo[i], w);
      hi[i] = glm::max(hi[i], w);
    }
  }
  scale.assign(scene.materials.size(), 0.0);
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    glm::dvec3 sum(0.0);
    for (const ShadingLight& light : lights) {
      float nearest = std::numeric_limits<float>::infinity();
      for (size_t i = 0; i < scene.instances.size(); ++i) {
        if (scene.meshes[scene.instances[i].mesh].material != m) continue;
        nearest = std::min(nearest, distance_to_box(light.position, lo[i], hi[i]));
      }
      if (nearest == std::numeric_limits<float>::infinity()) continue;  // material unused
      const double ip = max_irradiance(light, nearest);
      sum += glm::dvec3(scene.materials[m].ks) * ip;
    }
    scale[m] = std::max({sum.x, sum.y, sum.z});
  }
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

void prepare_frame_lights(const Scene& scene, const FrameOptions& options,
                          std::vector<ShadingLight>& out) {
  out.clear();
  for (const Light& l : scene.lights)
    out.push_back(prepare_light(l, scene.exposure * options.exposure));
}

const cosn::Prepared& CosnChooser::prepared(const cosn::Method& method, double n) {
  for (const Entry& e : cache_)
    if (e.method == &method && e.n == n) return e.prepared;
  constexpr size_t kMaxEntries = 512;  // exponents that change every frame: start afresh
  if (cache_.size() == kMaxEntries) cache_.clear();
  cache_.push_back({&method, n, method.prepare(n)});
  return cache_.back().prepared;
}

const cosn::PreparedRange& CosnChooser::prepared_range(const cosn::Method& method, double n_lo,
                                                       double n_hi) {
  for (const RangeEntry& e : range_cache_)
    if (e.method == &method && e.n_lo == n_lo && e.n_hi == n_hi) return e.prepared;
  constexpr size_t kMaxEntries = 256;  // ranges that change every frame: start afresh
  if (range_cache_.size() == kMaxEntries) range_cache_.clear();
  range_cache_.push_back({&method, n_lo, n_hi, cosn::prepare_range(method, n_lo, n_hi)});
  return range_cache_.back().prepared;
}

void CosnChooser::choose_for_range(const Material& material, size_t m, const FrameOptions& options,
                                   double scale, ShininessRange range, ChosenMethods& out) {
  static const std::vector<const cosn::Method*> candidates = methods_by_cost();
  const cosn::Method* exact = cosn::find_method("exact");
  const std::string& requested = requested_method(options, m);
  const bool automatic = requested == "auto";
  const ShadingModel model = effective_model(material, options.overrides);
  // The shader's exponents (Blinn: n/2), monotone in n, so the range maps end to end.
  const double lo = cosn_exponent(model, std::min(range.lo, range.hi)),
               hi = cosn_exponent(model, std::max(range.lo, range.hi));
  const cosn::PreparedRange* pick = nullptr;
  MaterialChoice& choice = out.choices[m];
  choice.unsupported_request.clear();
  if (automatic) {
    for (const cosn::Method* c : candidates) {
      if (!c->supports_varying_n()) continue;
      const cosn::PreparedRange& p = prepared_range(*c, lo, hi);
      if (p.bound * scale * kLevelsPerLinearUnit <= options.tolerance) {
        pick = &p;
        break;
      }
    }
  } else if (const cosn::Method* named = cosn::find_method(requested); !named->supports_varying_n()) {
    choice.unsupported_request = requested;
  } else {
    pick = &prepared_range(*named, lo, hi);
  }
  if (!pick) pick = &prepared_range(*exact, lo, hi);
  double bound = pick->bound, skip_below = 0.0;
  if (automatic && pick->n_lo > 0.0f) {
    // As for one n, with the tail taken at the smallest n: x <= s gives x^n <= s^n_lo.
    const double tail = 0.5 * options.tolerance / (scale * kLevelsPerLinearUnit);
    skip_below = tail >= 1.0 ? 1.0 : std::pow(tail, 1.0 / pick->n_lo);
    if (scale > 0.0) bound = std::max(bound, std::pow(skip_below, double(pick->n_lo)));
  }
  out.prepared_range[m] = *pick;
  // The per-n slot keeps the method, prepared for the range's low end (a valid state for a
  // caller that ignores the range).
  out.prepared[m] = prepared(*pick->method, lo);
  choice.method.assign(pick->method->name);
  choice.n = effective_shininess(material, options.overrides);
  choice.varying_n = true;
  choice.n_lo = std::min(range.lo, range.hi);
  choice.n_hi = std::max(range.lo, range.hi);
  choice.bound = bound;
  choice.bound_certified = pick->bound_kind() == cosn::BoundKind::certified;
  choice.bound_levels = bound * scale * kLevelsPerLinearUnit;
  choice.skip_below = skip_below;
}

void CosnChooser::choose(const Scene& scene, const FrameOptions& options,
                         const std::vector<ShadingLight>& lights, ChosenMethods& out,
                         std::span<const ShininessRange> shininess_ranges) {
  specular_scale_per_material(scene, lights, lo_, hi_, scale_);
  static const std::vector<const cosn::Method*> candidates = methods_by_cost();
  const cosn::Method* exact = cosn::find_method("exact");
  out.choices.resize(scene.materials.size());
  out.prepared.resize(scene.materials.size());
  out.prepared_range.assign(scene.materials.size(), cosn::PreparedRange{});
  if (!shininess_ranges.empty() && shininess_ranges.size() != scene.materials.size())
    throw std::invalid_argument("CosnChooser::choose: " + std::to_string(shininess_ranges.size()) +
                                " shininess ranges for " + std::to_string(scene.materials.size()) +
                                " materials");
  for (size_t m = 0; m < scene.materials.size(); ++m) {
    if (!shininess_ranges.empty() && shininess_ranges[m].varying &&
        !options.overrides.has_shininess) {
      assign_material_label(scene, m, out.choices[m].material);
      choose_for_range(scene.materials[m], m, options, scale_[m], shininess_ranges[m], out);
      continue;
    }
    const std::string& requested = requested_method(options, m);
    const bool automatic = requested == "auto";
    const double n = effective_shininess(scene.materials[m], options.overrides);
    // The exponent the shader hands the method (Blinn: n/2 of (N·H)^2), whose bound is S's.
    const double shader_n = cosn_exponent(effective_model(scene.materials[m], options.overrides), n);
    // Auto's fallback, when nothing cheaper fits, is exact.
    const cosn::Prepared* pick = nullptr;
    if (automatic) {
      for (const cosn::Method* c : candidates) {
        const cosn::Prepared& p = prepared(*c, shader_n);
        if (p.bound * scale_[m] * kLevelsPerLinearUnit <= options.tolerance) {
          pick = &p;
          break;
        }
      }
    }
    if (!pick) pick = &prepared(automatic ? *exact : *cosn::find_method(requested), shader_n);
    double bound = pick->bound, skip_below = 0.0;
    if (automatic && shader_n > 0.0) {
      // The highlight tail x^n <= half the tolerance is not shown (S = 0 there, not evaluated).
      // A lane is either skipped or evaluated, so its error is the tail's or the method's.
      // scale 0 (no ks, or unlit): nothing of S shows, all of it is skipped at no error.
      const double tail = 0.5 * options.tolerance / (scale_[m] * kLevelsPerLinearUnit);
      skip_below = tail >= 1.0 ? 1.0 : std::pow(tail, 1.0 / shader_n);
      if (scale_[m] > 0.0) bound = std::max(bound, std::pow(skip_below, shader_n));
    }
    out.prepared[m] = *pick;
    MaterialChoice& choice = out.choices[m];
    assign_material_label(scene, m, choice.material);
    choice.method.assign(pick->method->name);
    choice.n = n;
    choice.bound = bound;
    choice.bound_certified = pick->bound_kind() == cosn::BoundKind::certified;
    choice.bound_levels = bound * scale_[m] * kLevelsPerLinearUnit;
    choice.skip_below = skip_below;
    choice.varying_n = false;
    choice.n_lo = choice.n_hi = n;
    choice.unsupported_request.clear();
  }
}

std::vector<MaterialChoice> choose_cosn_methods(const Scene& scene, const FrameOptions& options,
                                                std::span<const ShininessRange> shininess_ranges) {
  validate_frame_options(scene, options);
  std::vector<ShadingLight> lights;
  prepare_frame_lights(scene, options, lights);
  CosnChooser chooser;
  ChosenMethods chosen;
  chooser.choose(scene, options, lights, chosen, shininess_ranges);
  return chosen.choices;
}

}  // namespace specula
