// The scene of `shaker bench render` and `shaker bench ground-truth`: ten humanoids on two rows,
// each in a different pose (deterministic, no random numbers), and five boxes.
#pragma once

#include "render/draw_list.h"

namespace shaker::app {

render::DrawList benchmark_set();

}  // namespace shaker::app
