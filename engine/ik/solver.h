// The differential constrained-optimisation IK solver of thesis 4.3.6.1–4.3.6.5.
//
// Each iteration (a quadratic sub-problem) solves J q̇ = −α C(q) for the q̇ that minimises
// (q̇ − q̇_ref)^T M (q̇ − q̇_ref) through the "square root of W" substitution: with M = L L^T
// (W = M^-1, Ŵ = L^-T) the unknown becomes y, the least-squares minimum-norm solution of
// J Ŵ y = rhs, and q̇ = Ŵ y (+ the objective's centre). M is the diagonal approximation of the
// kinetic-energy mass matrix by default (linear time), or the full matrix. With a reference pose
// q̄ the objective is the minimal-deviation one of 4.4.1, (n²/k²)(q − q̄)^T (M_d + N)(q − q̄) with
// q = q_last + k q̇, whose centre is q̇_ref = −(q_last − q̄)/k.
//
// Constraints are solved in priority order, each level in the null space of the levels above
// (priority 0, e.g. planted feet, held exactly). Ill-conditioning is detected per level from the
// pivots of its Cholesky factor (max/min pivot, a lower bound on the condition number like
// LSQR's estimate), and only that level is relaxed, by damping. Joint limits form an active set
// per sub-problem (4.3.6.5): a trial step, then every joint it would carry past a limit (a DOF's
// range, a ball's twist range or its elliptical swing cone) is held on the limit's boundary and
// the sub-problem is solved again, until no limit is added. Steps are bounded per DOF, and every
// pose the solver returns lies within the joint limits.
//
// Termination: all constraints within tolerance, or no progress for a few iterations. Before
// giving up, a reference pull that keeps undoing the constraints' progress is weakened, and when
// the goals have stalled with the top level off (linearisation error of a stretched body), a few
// steps for the top level alone restore it, so planted feet are held whatever the goals do. A
// start pose that already satisfies every constraint is returned unchanged.
//
// The parts: ik/subproblem.h (the substitution within the active set), ik/prioritized_solve.h
// (the level-by-level solve), ik/joint_limits.h (the active set), ik/cholesky.h.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "ik/constraint.h"

namespace shaker::ik {

enum class MassMatrixKind { kDiagonal, kFull };

struct SolverOptions {
  MassMatrixKind mass_matrix = MassMatrixKind::kDiagonal;
  double alpha = 1.0;        // eq. 4.1: fraction of the violation removed per step
  double step = 8.0;         // k of 4.4.1: a reference pulls 1/k of the deviation per step
  double restitution = 0.5;  // n of 4.4.1: N = n·I added to M_d (kg m², kg)
  int max_iterations = 60;
  double position_tolerance = 2e-5;   // m, per constraint row
  double angle_tolerance = 2e-5;      // rad
  double max_rotation_step = 0.6;     // rad per iteration per DOF (bounded joint velocities)
  double max_translation_step = 0.1;  // m per iteration
  double relax_ratio = 1e-4;          // min/max Cholesky pivot below which a level is damped
  double damping = 1e-3;              // damping added at full relaxation, relative to max pivot
  double trust_radius = 0.3;          // goal step per sub-problem, |q̇|_M in sqrt(kg) m
  int stall_iterations = 4;           // stop when the residual has not fallen for this many
  int polish_iterations = 3;          // then at most this many steps for the top level alone
  int max_active_set_rounds = 10;
  // A hinge (or an elbow's bend) that starts exactly on a limit is moved this far inside it
  // first: the straight knee or elbow is a singular configuration (4.3.6.4) in which the limb
  // cannot shorten to first order, and the solver would only creep out of it.
  double straight_limb_margin = 0.05;  // rad
};

// One actor in the state vector (thesis 4.3.6.1: several actors may share one solve).
struct IkActor {
  const CharacterModel* model = nullptr;
  Pose pose;                        // the start pose; the solution is written back here
  const Pose* reference = nullptr;  // minimal deviation from this pose (4.4.1); null: none
  std::vector<char> live;           // per native DOF: non-zero = solved for; empty = every DOF live
};

// Every DOF of the groups in `groups` live, the rest held.
std::vector<char> live_dofs(const CharacterModel& model, GroupSet groups);

// A joint limit in the final active set: which actor's bodypart, and which of its native DOFs
// (for a ball's swing cone, dof = 1 and swing = true).
struct ActiveLimit {
  int actor = 0;
  int bodypart = 0;
  int dof = 0;
  bool swing = false;
};

struct IkResult {
  bool solved = false;                     // every constraint within tolerance
  int iterations = 0;                      // sub-problems
  int solves = 0;                          // linear solves, active-set repeats included
  bool relaxed = false;                    // some level was damped for ill-conditioning
  std::vector<double> residuals;           // per constraint: its largest row |C_i|
  std::vector<char> satisfied;             // per constraint
  std::vector<ActiveLimit> active_limits;  // binding in the last sub-problem
  double max_step = 0.0;                   // largest per-DOF change in any iteration (rad or m)
};

class Solver {
 public:
  explicit Solver(SolverOptions options = {});
  ~Solver();
  Solver(Solver&&) noexcept;
  Solver& operator=(Solver&&) noexcept;

  const SolverOptions& options() const { return options_; }

  // Solves in place: each actor's pose becomes the solution. Throws shaker::Error for invalid
  // input (no actors, a constraint referring to a missing actor or bodypart, a non-finite pose).
  IkResult solve(std::span<IkActor> actors, std::span<const ConstraintPtr> constraints,
                 double time = 0.0);

 private:
  struct Workspace;
  SolverOptions options_;
  std::unique_ptr<Workspace> ws_;
};

// "R_Bicep swing cone", "L_Shin x" — for reports.
std::string describe(const CharacterModel& model, const ActiveLimit& limit);

}  // namespace shaker::ik
