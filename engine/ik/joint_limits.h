// Joint limits as an active set of equality constraints (thesis 4.3.6.5). After a trial step,
// every joint the step would carry past a limit is held on the limit's boundary for the rest of
// the sub-problem: a DOF past its range is fixed at the bound (its velocity becomes known, so it
// leaves the unknowns), and a ball joint whose swing would leave its elliptical cone moves to the
// cone's nearest boundary point and may then slide only along the cone's tangent there.
#pragma once

#include <span>
#include <vector>

#include "skeleton/character_model.h"

namespace shaker::ik {

struct ActiveLimit;

// A ball joint's swing held on its cone: q̇[c0] = q0[c0] + u0 t, q̇[c1] = q0[c1] + u1 t.
struct Tangent {
  int c0 = 0, c1 = 0;
  double u0 = 0.0, u1 = 0.0;
};

// The solver's sub-problem state that limit activation reads and extends, for one actor.
struct LimitActivation {
  const int* columns;            // per native DOF: state column or -1
  const double* dofs;            // current native DOFs
  std::vector<double>* qdot;     // trial step per column
  std::vector<double>* q0dot;    // known part of the step per column
  std::vector<char>* fixed;      // per column
  std::vector<int>* tangent_of;  // per column: index into tangents or -1
  std::vector<Tangent>* tangents;
  std::vector<ActiveLimit>* active;
  int actor;
};

// Adds every limit the trial step q + q̇ violates; returns true if any was added.
bool activate_limits(const CharacterModel& model, LimitActivation& s);

// Clamps every joint's rotational DOFs into its limits and keeps the root's rotation vector
// within the principal range (|v| <= pi).
void clamp_dofs(const CharacterModel& model, std::span<double> dofs);
// The same for one bodypart's DOFs; true when it changed any.
bool clamp_bodypart_dofs(const CharacterModel& model, int bodypart, std::span<double> dofs);

// Moves live hinges and elbow bends that sit on a limit `margin` inside it (or to mid-range
// for a narrower range); returns true if any moved. The straight knee or elbow is a singular
// configuration (4.3.6.4) in which the limb cannot shorten to first order. `live` is per native
// DOF (empty: every DOF live).
bool leave_straight_limbs(const CharacterModel& model, const std::vector<char>& live, double margin,
                          std::span<double> dofs);

}  // namespace shaker::ik
