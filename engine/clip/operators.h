// Every clip of the clip language in one include (thesis 4.3, appendix A), for code that builds
// motion expressions: primitives, time-warp, space-warp, pivot, mirror, select, blend, mix,
// repeater, hold, trajectory, composite and frame cache, each with its make_* factory returning a
// ClipPtr (the composite's a CompositePtr, which converts to one).
#pragma once

#include "clip/blend.h"                // IWYU pragma: export
#include "clip/composite.h"            // IWYU pragma: export
#include "clip/frame_cache.h"          // IWYU pragma: export
#include "clip/hold.h"                 // IWYU pragma: export
#include "clip/keyframed_primitive.h"  // IWYU pragma: export
#include "clip/mirror.h"               // IWYU pragma: export
#include "clip/mix.h"                  // IWYU pragma: export
#include "clip/pivot.h"                // IWYU pragma: export
#include "clip/recorder.h"             // IWYU pragma: export
#include "clip/repeater.h"             // IWYU pragma: export
#include "clip/sampled_primitive.h"    // IWYU pragma: export
#include "clip/select.h"               // IWYU pragma: export
#include "clip/space_warp.h"           // IWYU pragma: export
#include "clip/time_warp.h"            // IWYU pragma: export
#include "clip/trajectory.h"           // IWYU pragma: export
