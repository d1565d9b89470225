// This lane set's entry table (dispatch/lane_set.h), compiled into every set.
#include "dispatch/lane_set.h"
#include "renderer/view_renderer.h"
#include "shading/cosn/cosn.h"

#if !defined(SPECULA_LANE_SET_NAME)
#error "dispatch/lane_set_entry.cpp is compiled only into a lane set (cmake/lane_sets.cmake)"
#endif

#define SPECULA_LANE_STRING2(x) #x
#define SPECULA_LANE_STRING(x) SPECULA_LANE_STRING2(x)

namespace {
constinit const specula::LaneSet kLaneSet{SPECULA_LANE_STRING(SPECULA_LANE_SET_NAME),
                                          &specula::cosn::all_methods,
                                          &specula::cosn::find_method,
                                          &specula::make_view_renderer};
}  // namespace

extern "C" const specula::LaneSet* SPECULA_LANE_ENTRY(specula_lane_set)() { return &kLaneSet; }
