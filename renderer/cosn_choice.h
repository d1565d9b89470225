// The cos^n method of each material (docs/design.md "cos^n methods"): a named method, or under "auto"
// the cheapest method (by Method::nominal_ns) whose bound keeps every 8-bit sRGB level of the
// image within FrameOptions::tolerance. Auto relies on each method's bound as the method states
// it: certified (proved) or estimated (by dense sampling); MaterialChoice says which.
//
// The bound in levels: an error e in S moves a linear channel by at most e * sum_i ks * IP_i
// (IP_i the light's largest irradiance on the material's geometry, times exposure), and an
// 8-bit sRGB level by at most that times 255 * 12.92 (the sRGB curve's steepest slope).
#pragma once

#include <string>
#include <vector>

#include "renderer/frame_options.h"
#include "scene/scene.h"
#include "shading/cosn/cosn.h"
#include "shading/shading_light.h"

namespace specula {

// The cos^n method a material is shaded with, and the worst 8-bit error its bound allows.
struct MaterialChoice {
  std::string material;     // Material::name (or "material K")
  std::string method;       // cos^n method name
  double n = 0;             // exponent after overrides
  double bound = 0;         // max |S - x^n| (the method prepared for cosn_exponent; under auto,
                            // at least the skipped tail's)
  bool bound_certified = false;  // the method's bound is proved (else estimated by sampling)
  double bound_levels = 0;  // bound x max_channel sum ks·IP·exposure x 255 x 12.92
  // Under auto: the cos^n input (Phong R·V, Blinn (N·H)^2) at or below which S is shaded as 0
  // without evaluating it, chosen so that the skipped x^n is worth at most half the tolerance;
  // 0 otherwise (named methods skip only where they return 0, with the same bits).
  double skip_below = 0;
};

// Per material: the choice (for reports) and the method prepared for the shader's exponent.
struct ChosenMethods {
  std::vector<MaterialChoice> choices;
  std::vector<cosn::Prepared> prepared;
};

// Chooses methods frame after frame. Keeps the methods it prepared (by method and exponent) and
// its scratch arrays, so that a frame whose materials' exponents did not change prepares nothing
// and allocates nothing.
class CosnChooser {
 public:
  // Fills `out` (reusing its capacity). `lights` are the scene's lights prepared with the
  // frame's exposure (prepare_frame_lights). `instance_bounds`, when given: per instance, the
  // world bounds of its vertices (the vertex pass's), instead of transforming them here.
  void choose(const Scene& scene, const FrameOptions& options,
              const std::vector<ShadingLight>& lights, ChosenMethods& out,
              const std::vector<Bounds>* instance_bounds = nullptr);

 private:
  const cosn::Prepared& prepared(const cosn::Method& method, double n);

  struct Entry {
    const cosn::Method* method;
    double n;
    cosn::Prepared prepared;
  };
  std::vector<Entry> cache_;
  std::vector<double> scale_;
  std::vector<glm::vec3> lo_, hi_;
};

// The method chosen for each material (what a render will use), without rendering. Throws
// std::invalid_argument on bad options (validate_frame_options).
std::vector<MaterialChoice> choose_cosn_methods(const Scene& scene, const FrameOptions& options);

// The scene's lights in the shader's form, scaled by Scene::exposure times options.exposure,
// into `out` (reusing its capacity).
void prepare_frame_lights(const Scene& scene, const FrameOptions& options,
                          std::vector<ShadingLight>& out);

}  // namespace specula
