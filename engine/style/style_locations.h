// Where each element of a parsed style came from, so that the validator can report its findings
// as file:line:column. Mirrors the Style it belongs to element by element; a Style built in code
// has none, and the validator then names elements by path instead.
#pragma once

#include <vector>

#include "core/error.h"

namespace shaker {

// A line of values: `at` is its first token (a bodypart name for a key's joint line, the first
// number of a frame line), columns[i] the column of value i.
struct ValuesLocation {
  SourceLocation at;
  std::vector<int> columns;

  SourceLocation value(size_t i) const {
    SourceLocation s = at;
    if (i < columns.size()) s.column = columns[i];
    return s;
  }
};

// A footstep line: its foot and the time of each event it gives (style_keywords.h's table).
struct FootstepLocations {
  SourceLocation foot, lift_off, heel_strike, toe_strike;
};

// A key's goal line: its `goal` keyword, the handle, the target's first number and the axis's
// (when given).
struct KeyGoalLocations {
  SourceLocation goal, handle, target, axis;
};

struct BaseMotionLocations {
  SourceLocation header;  // the base motion's name
  SourceLocation fps;
  std::vector<SourceLocation> key_time_names;
  std::vector<SourceLocation> key_times;  // each key-time's time
  std::vector<FootstepLocations> footsteps;
  std::vector<SourceLocation> annotations;           // each annotation's name
  std::vector<SourceLocation> keys;                  // each key's time
  std::vector<std::vector<ValuesLocation>> joints;   // per key, per joint line
  std::vector<std::vector<KeyGoalLocations>> goals;  // per key, per goal line
  SourceLocation frames;                             // the `frames` line
  std::vector<SourceLocation> channels;
  std::vector<ValuesLocation> frame_lines;
  SourceLocation end;  // the block's `end`
};

struct InvariantLocations {
  SourceLocation header, handle, target, from, to;
};

struct StyleLocations {
  SourceLocation start;  // line 1 of the file
  SourceLocation name, motion_model, character;
  SourceLocation transition_enter, transition_exit;
  std::vector<SourceLocation> transition_warp_groups;  // one per warp-named group
  std::vector<SourceLocation> defaults;
  std::vector<SourceLocation> importance;  // each tag's group name
  std::vector<InvariantLocations> invariants;
  std::vector<BaseMotionLocations> base_motions;
};

}  // namespace shaker
