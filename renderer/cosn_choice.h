// The cos^n method of each material (docs/design.md "cos^n methods"): a named method, or under "auto"
// the cheapest method (by Method::nominal_ns) whose bound keeps every 8-bit sRGB level of the
// image within FrameOptions::tolerance. Auto relies on each method's bound as the method states
// it: certified (proved) or estimated (by dense sampling); MaterialChoice says which.
//
// A material whose n varies per pixel (a metallic-roughness texture) is chosen for the range of n
// it holds: among the methods that take n per lane (cosn::Method::supports_varying_n), with the
// bound over that whole range (cosn::PreparedRange::bound, of the method's own kind).
//
// The bound in levels: an error e in S moves a linear channel by at most e * sum_i ks * IP_i
// (IP_i the light's largest irradiance on the material's geometry, times exposure), and an
// 8-bit sRGB level by at most that times 255 * 12.92 (the sRGB curve's steepest slope).
#pragma once

#include <span>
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
  // n per pixel: the material's range of n (after overrides, its model's exponent), and bound is
  // over every n of it. Uniform n: varying_n false, n_lo = n_hi = n.
  bool varying_n = false;
  double n_lo = 0, n_hi = 0;
  // The method asked for could not take n per lane: this names it ("exact" is used instead).
  std::string unsupported_request;
};

// The range of a material's shininess n (its own model's exponent, as Material::shininess) over
// its pixels, e.g. from the metallic-roughness texture's roughness range. Default: uniform n.
struct ShininessRange {
  bool varying = false;  // n varies per pixel within [lo, hi]
  float lo = 0.0f, hi = 0.0f;
};

// Per material: the choice (for reports) and the method prepared for the shader's exponent.
struct ChosenMethods {
  std::vector<MaterialChoice> choices;
  std::vector<cosn::Prepared> prepared;  // uniform n (the method prepared for the material's n)
  // n per pixel: the method prepared for the material's range in the shader's exponent
  // (cosn_exponent of n_lo, n_hi); method null where choices[m].varying_n is false.
  std::vector<cosn::PreparedRange> prepared_range;
};

// Chooses methods frame after frame. Keeps the methods it prepared (by method and exponent) and
// its scratch arrays, so that a frame whose materials' exponents did not change prepares nothing
// and allocates nothing.
class CosnChooser {
 public:
  // Fills `out` (reusing its capacity). `lights` are the scene's lights prepared with the
  // frame's exposure (prepare_frame_lights). `shininess_ranges`: empty (every n uniform) or one
  // per material; a --shininess override makes every n uniform.
  void choose(const Scene& scene, const FrameOptions& options,
              const std::vector<ShadingLight>& lights, ChosenMethods& out,
              std::span<const ShininessRange> shininess_ranges = {});

 private:
  const cosn::Prepared& prepared(const cosn::Method& method, double n);
  const cosn::PreparedRange& prepared_range(const cosn::Method& method, double n_lo, double n_hi);
  void choose_for_range(const Material& material, size_t m, const FrameOptions& options,
                        double scale, ShininessRange range, ChosenMethods& out);

  struct Entry {
    const cosn::Method* method;
    double n;
    cosn::Prepared prepared;
  };
  struct RangeEntry {
    const cosn::Method* method;
    double n_lo, n_hi;
    cosn::PreparedRange prepared;
  };
  std::vector<Entry> cache_;
  std::vector<RangeEntry> range_cache_;
  std::vector<double> scale_;
  std::vector<glm::vec3> lo_, hi_;
};

// The method chosen for each material (what a render will use), without rendering. Throws
// std::invalid_argument on bad options (validate_frame_options).
// shininess_ranges as CosnChooser::choose.
std::vector<MaterialChoice> choose_cosn_methods(const Scene& scene, const FrameOptions& options,
                                                std::span<const ShininessRange> shininess_ranges = {});

// The scene's lights in the shader's form, scaled by Scene::exposure times options.exposure,
// into `out` (reusing its capacity).
void prepare_frame_lights(const Scene& scene, const FrameOptions& options,
                          std::vector<ShadingLight>& out);

}  // namespace specula
