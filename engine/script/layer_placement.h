// The director's layering stage (thesis 6.2, 7.1.2): after level 0 is placed — everything beneath
// a layer goes in first, which is what lets a layer's start be computed from the motion under it
// (the ordering problem of chapter 7) — each layer in turn:
//   layer_anchor   where its start method puts its start or its goal on the underlying timeline;
//   place_layer    its action executed from the rough-cut at its start (a goal-positioned layer
//                  re-executed until its goal falls on the asked frame), its motion combined per
//                  group with the composite beneath (replace, blend, differential), a transition
//                  into it and a resumption out of it over its groups only, all on the
//                  composite's next free level; the underlying actions yield the invariants on
//                  those groups over its span. A layer's later actions go on the same level,
//                  each segued from the one before it (a transition between the two layered
//                  motions), or — started by a method of its own after that one's resumption —
//                  with a resumption to the motion beneath between them.
#pragma once

#include "script/director.h"

namespace shaker::script {

// Animation seconds at which `layer`'s start method puts its anchor (its start or its goal),
// on a frame. `below` is the rough-cut under the layer. Throws for a key-time the underlying
// action lacks (with the closest name) or a canonical time past its last.
double layer_anchor(const LayerSpec& layer, const PerformedAction& under, const Clip& below,
                    double fps);

// Places script.layers[index] on the rough-cut in `state` (level 0 placed already). Throws
// shaker::Error for an underlying action that does not exist, a layer with no action, a goal
// or start that falls outside the animation, and what the motion model finds.
void place_layer(const Script& script, int index, motion::StyleLibrary& styles,
                 const motion::WorldView& world, const DirectorOptions& options,
                 DirectorState& state);

// Every layer of the script, from the rough-cut of level 0 alone; names the layer on failure.
void place_layers(const Script& script, motion::StyleLibrary& styles,
                  const motion::WorldView& world, const DirectorOptions& options,
                  DirectorState& state);

}  // namespace shaker::script
