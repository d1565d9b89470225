// The lane-set side of the public Renderer: a reused SceneFrame drawn into the caller's view,
// whole or one band of tile rows at a time for a viewport (dispatch/lane_set.h ViewRenderer).
#pragma once

#include <memory>

#include "dispatch/lane_set.h"

namespace specula {

std::unique_ptr<ViewRenderer> make_view_renderer();

}  // namespace specula
