// One lane set: everything that runs per vertex, triangle, sample or pixel (raster/, shading/,
// renderer/ but its public glue), compiled once per lane implementation (AVX2+FMA, portable) and
// partially linked into one object whose only global symbols are its entry points
// (docs/design.md "Lane dispatch"). The baseline glue reaches a set only through this table.
//
// Every type that crosses the table has the same layout in every set: no lane type (F8, I8, M8)
// is held by value in it, only pointers to functions compiled in the set.
#pragma once

#include <atomic>
#include <memory>
#include <span>
#include <string_view>

#include "specula/image.h"
#include "specula/renderer.h"
#include "specula/scene.h"

namespace specula {

struct FrameOptions;
class WorkerPool;
namespace cosn {
struct Method;
}

// A Renderer's frame state in one lane set: the prepared scene and its reused frame memory.
class ViewRenderer {
 public:
  virtual ~ViewRenderer() = default;
  // Prepares `scene` with `options` and draws the part of the options.width x options.height
  // image that `viewport` names (0x0: all of it) into `view` (and `depth` when not null), on
  // every worker of `pool`; fills `report` when not null. Returns false when `cancel` stopped
  // the frame. Throws std::invalid_argument on bad options or scene indices, std::bad_alloc.
  virtual bool render(const Scene& scene, const FrameOptions& options, const ImageView& view,
                      const DepthView* depth, const Viewport& viewport, WorkerPool& pool,
                      const std::atomic<bool>* cancel, FrameReport* report) = 0;
};

struct LaneSet {
  const char* name;  // "avx2" or "portable"
  std::span<const cosn::Method* const> (*all_methods)();
  const cosn::Method* (*find_method)(std::string_view name);
  std::unique_ptr<ViewRenderer> (*make_view_renderer)();
};

}  // namespace specula

// The entry point of each set: extern "C" so that the partial link keeps it global by its plain
// name (specula_lane_set_avx2, specula_lane_set_portable). SPECULA_LANE_SET_NAME is defined only
// for the sources compiled into a lane set.
#define SPECULA_LANE_CONCAT2(a, b) a##b
#define SPECULA_LANE_CONCAT(a, b) SPECULA_LANE_CONCAT2(a, b)
#define SPECULA_LANE_ENTRY(name) SPECULA_LANE_CONCAT(name##_, SPECULA_LANE_SET_NAME)

extern "C" {
const specula::LaneSet* specula_lane_set_avx2();
const specula::LaneSet* specula_lane_set_portable();
}
