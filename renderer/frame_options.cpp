// Validation of FrameOptions: every value in its documented range, with a message naming it.
#include "renderer/frame_options.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "raster/frame.h"
#include "shading/cosn/cosn.h"

namespace specula {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

void check_method_name(const std::string& name) {
  if (name == "auto" || cosn::find_method(name)) return;
  std::string names;
  for (const cosn::Method* m : cosn::all_methods())
    names += (names.empty() ? "" : ", ") + std::string(m->name);
  fail("unknown cos^n method '" + name + "' (methods: auto, " + names + ")");
}

}  // namespace

void validate_frame_options(const Scene& scene, const FrameOptions& o) {
  validate_frame_options(o);
  if (o.camera >= static_cast<int>(scene.cameras.size()) || o.camera < -1)
    fail("camera " + std::to_string(o.camera) + " does not exist (the scene has " +
         std::to_string(scene.cameras.size()) + " camera(s), numbered from 0)");
  for (const MaterialCosnOverride& m : o.material_cosn)
    if (m.material < 0 || m.material >= static_cast<int>(scene.materials.size()))
      fail("material " + std::to_string(m.material) + " of a per-material cos^n method does not "
           "exist (the scene has " + std::to_string(scene.materials.size()) +
           " material(s), numbered from 0)");
}

void validate_frame_options(const FrameOptions& o) {
  if (o.width < 1 || o.width > raster::kMaxViewport)
    fail("width " + std::to_string(o.width) + " is outside 1.." + std::to_string(raster::kMaxViewport));
  if (o.height < 1 || o.height > raster::kMaxViewport)
    fail("height " + std::to_string(o.height) + " is outside 1.." + std::to_string(raster::kMaxViewport));
  if (o.ssaa != 1 && o.ssaa != 2 && o.ssaa != 4)
    fail("ssaa " + std::to_string(o.ssaa) + " is not 1, 2 or 4");
  if (static_cast<int64_t>(o.width) * o.ssaa > raster::kMaxViewport ||
      static_cast<int64_t>(o.height) * o.ssaa > raster::kMaxViewport)
    fail("width and height times ssaa " + std::to_string(o.ssaa) + " exceed " +
         std::to_string(raster::kMaxViewport) + " samples per side");
  if (o.threads < 1 || o.threads > 1024)
    fail("threads " + std::to_string(o.threads) + " is outside 1..1024");
  check_method_name(o.cosn);
  for (const MaterialCosnOverride& m : o.material_cosn) check_method_name(m.method);
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    fail("tolerance " + std::to_string(o.tolerance) + " must be a positive number of levels");
  if (!(o.exposure >= 0.0f) || !std::isfinite(o.exposure))
    fail("exposure " + std::to_string(o.exposure) + " must be a finite number >= 0");
  if (o.overrides.has_shininess &&
      (!(o.overrides.shininess >= 0.0f) || !(o.overrides.shininess <= 10000.0f)))
    fail("shininess " + std::to_string(o.overrides.shininess) + " is outside [0, 10000]");
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(o.background[i]))
      fail("background channel " + std::to_string(i) + " is not a finite number");
}

}  // namespace specula
