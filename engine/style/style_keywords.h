// The words of the style format that name values, shared by the parser (which reads them and
// suggests the closest on a miss), the validator and the writer, so that each is spelled in one
// table. A new value is a new row; nothing depends on a row's position except the order in
// which messages list the words.
#pragma once

#include <optional>
#include <string_view>

#include "style/style.h"
#include "style/style_locations.h"

namespace shaker {

// A word of the format and the value it stands for.
template <typename E>
struct Keyword {
  const char* word;
  E value;
};

// The row of `table` spelled `word`, or nullptr. Works on any table whose rows have `word`.
template <typename Row, size_t N>
const Row* find_keyword(const Row (&table)[N], std::string_view word) {
  for (const Row& r : table) {
    if (word == r.word) return &r;
  }
  return nullptr;
}

// The word of `value` in `table`, or `fallback` when it has none.
template <typename E, size_t N>
const char* keyword_of(const Keyword<E> (&table)[N], E value, const char* fallback) {
  for (const Keyword<E>& r : table) {
    if (r.value == value) return r.word;
  }
  return fallback;
}

inline constexpr Keyword<Handedness> kHandednessWords[] = {
    {"none", Handedness::kNone},
    {"left", Handedness::kLeft},
    {"right", Handedness::kRight},
};

inline constexpr Keyword<InvariantKind> kInvariantKindWords[] = {
    {"position", InvariantKind::kPosition},
    {"orientation", InvariantKind::kOrientation},
    {"aim", InvariantKind::kAim},
};

// A goal line names its kind only when it is not a position: `goal Head.eyes aim X Y Z`.
inline constexpr Keyword<KeyGoalKind> kKeyGoalKindWords[] = {
    {"aim", KeyGoalKind::kAim},
};

// kUnspecified has no word: it is a missing `duration`, `geometry` or `resolve` line.
inline constexpr Keyword<TransitionDuration> kTransitionDurationWords[] = {
    {"constant", TransitionDuration::kConstant},
    {"fast-as-possible", TransitionDuration::kFastAsPossible},
    {"proportional", TransitionDuration::kProportional},
};

inline constexpr Keyword<TransitionGeometry> kTransitionGeometryWords[] = {
    {"blend", TransitionGeometry::kBlend},
    {"pose-to-pose", TransitionGeometry::kPoseToPose},
    {"warp", TransitionGeometry::kWarp},
    {"best", TransitionGeometry::kBest},
    {"warp-named", TransitionGeometry::kWarpNamed},
};

inline constexpr Keyword<GroupImportance> kGroupImportanceWords[] = {
    {"free", GroupImportance::kFree},
    {"shared", GroupImportance::kShared},
    {"exclusive", GroupImportance::kExclusive},
};

inline constexpr Keyword<TransitionResolve> kTransitionResolveWords[] = {
    {"mean", TransitionResolve::kMean},
    {"fastest-legal", TransitionResolve::kFastestLegal},
};

// The canonical times of a `transition` block: its word, its field and where the file gave it.
struct TransitionTime {
  const char* word;
  std::optional<double> TransitionPreferences::*value;
  SourceLocation StyleLocations::*where;
};

inline constexpr TransitionTime kTransitionTimes[] = {
    {"enter", &TransitionPreferences::enter, &StyleLocations::transition_enter},
    {"exit", &TransitionPreferences::exit, &StyleLocations::transition_exit},
};

// The events of a footstep (thesis 5.3), in the order the thesis and the writer give them:
// entering the free state, heel-lock, toe-lock.
struct FootstepEvent {
  const char* word;
  std::optional<double> Footstep::*time;
  SourceLocation FootstepLocations::*where;  // where the file gave the time
};

inline constexpr FootstepEvent kFootstepEvents[] = {
    {"lift-off", &Footstep::lift_off, &FootstepLocations::lift_off},
    {"heel-strike", &Footstep::heel_strike, &FootstepLocations::heel_strike},
    {"toe-strike", &Footstep::toe_strike, &FootstepLocations::toe_strike},
};

}  // namespace shaker
