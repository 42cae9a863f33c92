// The standard whole-body IK problems of ../shared/bench/ik_problems.tsv: on the canonical
// humanoid, both feet held where they stand at rest (ball handle position and Foot orientation,
// priority 0), then handle goals `Bodypart.handle=x,y,z` and gaze goals `gaze=x,y,z` (the Head's
// +Z from the eyes points at the point), priority 1.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "ik/constraint.h"

namespace shaker::ik {

struct HandleGoal {
  std::string handle;  // "R_Hand.palm"
  Vec3 target{0.0};
};

struct StandardProblem {
  int id = 0;
  std::string kind;  // reach, low, two_hand, far
  std::vector<HandleGoal> handles;
  bool has_gaze = false;
  Vec3 gaze{0.0};
};

// Parses the table (tab-separated: id, kind, goals...; '#' lines are comments). Throws
// shaker::Error with file:line:column for malformed rows and unknown handles.
std::vector<StandardProblem> parse_standard_problems(std::string_view text,
                                                     const std::string& filename,
                                                     const CharacterModel& model);

// The constraints of a problem for actor 0 of `model`: feet first (priority 0), then goals.
std::vector<ConstraintPtr> standard_constraints(const CharacterModel& model,
                                                const StandardProblem& problem);

// The errors the benchmark judges a solution by.
struct StandardErrors {
  double handle_mm = 0.0;      // worst handle goal
  double gaze_deg = 0.0;       // angle between the Head's +Z and the eyes→target direction
  double foot_mm = 0.0;        // worst foot ball displacement from rest
  double foot_deg = 0.0;       // worst foot rotation from rest
  bool within_limits = false;  // pose_within_limits
  bool finite = false;
  // 1 mm, 0.1°, 1 mm and 0.5°, within limits and finite.
  bool solved() const;
};
StandardErrors standard_errors(const CharacterModel& model, const StandardProblem& problem,
                               const Pose& pose);

}  // namespace shaker::ik
