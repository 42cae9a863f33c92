// The stages of one IK solve (ik/solver.h), MuJoCo-style: short named functions over the
// solver's workspace (buffers kept between solves, so a solve allocates nothing once warm) and
// the state of one solve (its sizes, the termination bookkeeping and the trust region). Internal
// to the solver; Solver::solve runs them in order:
//   set-up:    check_actors, set_up_columns, set_up_rows
//   iteration: evaluate_constraints, adapt_trust_region, should_stop, leave_straight_limbs_once,
//              linearise, build_objective, solve_within_limits, record_step,
//              predict_goal_progress, integrate
//   result:    write_poses
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "ik/constraint.h"
#include "ik/kinematics.h"
#include "ik/prioritized_solve.h"
#include "ik/solver.h"
#include "ik/subproblem.h"

namespace shaker::ik {

enum : char { kHeld = 0, kSettled = 1, kLive = 2 };

struct SolverWorkspace {
  std::vector<Kinematics> kin;
  std::vector<const Kinematics*> kin_ptr;
  std::vector<std::vector<double>> dofs, ref;
  std::vector<std::vector<int>> cols;
  // Per actor and bodypart: kLive, kHeld, or kSettled (held, and its last clamp changed nothing:
  // its DOFs stay as they are for the rest of the solve, so clamping them again is skipped).
  std::vector<std::vector<char>> settled;
  std::vector<const int*> col_ptr;
  std::vector<int> col_actor, col_dof;
  std::vector<const CharacterModel*> models;
  // Constraints in priority order and their first rows; level boundaries.
  std::vector<int> order, first_row, level_start;
  std::vector<double> jac, c, tol;
  std::vector<double> mass, qref, qdot, qtop, q0dot;
  std::vector<char> fixed;
  std::vector<int> tangent_of;  // per column: index into tangents, or -1
  std::vector<Tangent> tangents;
  std::vector<char> colnz;                    // per column: some constraint row depends on it
  std::vector<char> rownz;                    // per row: it depends on some column
  std::vector<std::pair<int, int>> row_span;  // per row: [first, end) of its entries not +0
  std::vector<ActiveLimit> active;
  Eigen::MatrixXd mfull;
  Subproblem sub;
  PrioritizedSolve levels;
  Eigen::VectorXd y, y_top;
};

struct SolveState {
  int actors = 0;
  int columns = 0;       // n: the live DOFs of every actor
  int constraints = 0;   // nc
  int rows = 0;          // k: constraint rows over every level
  int top_rows = 0;      // rows of the top priority level (the first ones)
  int goal_row = 0;      // first row of the goal levels below the top (rows when there are none)
  bool moments = false;  // some constraint reads subtree moments at every evaluation
  bool any_reference = false;
  // Termination: the best scaled squared residual, iterations without progress, the weight of
  // the reference pose's pull, and the polishing steps for the top level alone.
  double best = HUGE_VAL;
  int stall = 0;
  double pull = 1.0;
  bool straightened = false, polishing = false;
  int polished = 0;
  // The goals' adaptive trust region and the squared goal residual before the last step and as
  // the linear model predicted it after.
  double radius = 0.0, goal_before = 0.0, goal_predicted = 0.0;
};

// Throws for invalid actors; records their models.
void check_actors(std::span<const IkActor> actors, SolverWorkspace& w);
// Kinematics, native DOFs (clamped), reference DOFs and the state columns of the live DOFs.
void set_up_columns(std::span<const IkActor> actors, SolverWorkspace& w, SolveState& s);
// Validates the constraints, orders them by priority into rows and levels, sizes the buffers.
void set_up_rows(std::span<const ConstraintPtr> constraints, const SolverOptions& o,
                 SolverWorkspace& w, SolveState& s);

// FK, then every constraint's residual (no Jacobian); fills result's residuals, satisfied and
// solved. Returns the tolerance-scaled squared residual.
double evaluate_constraints(std::span<const ConstraintPtr> constraints, const EvalContext& ctx,
                            SolverWorkspace& w, const SolveState& s, IkResult& result);
// Grows the goals' trust region while the linear model predicted the last step well, shrinks
// it when it did not.
void adapt_trust_region(const SolverWorkspace& w, SolveState& s, int iterations);
// True when the solve should end now: out of iterations or stalled (after weakening the
// reference's pull), and the top level met or polished for the allowed steps.
bool should_stop(const SolverOptions& o, const SolverWorkspace& w, SolveState& s, double rho,
                 int iterations);
// Before the first step only: moves hinges starting on a limit inside it. True if any moved.
bool leave_straight_limbs_once(std::span<const IkActor> actors, const SolverOptions& o,
                               SolverWorkspace& w, SolveState& s, int iterations);
// The Jacobian at the last evaluated state, and which columns the top and lower levels touch.
void linearise(std::span<const ConstraintPtr> constraints, const EvalContext& ctx,
               SolverWorkspace& w, const SolveState& s);
// The mass matrix (diagonal or full) and the objective's centre q̇_ref (4.4.1).
void build_objective(const SolverOptions& o, SolverWorkspace& w, const SolveState& s);
// The step q̇ of one sub-problem within the active set of joint limits (4.3.6.5).
void solve_within_limits(const SolverOptions& o, SolverWorkspace& w, const SolveState& s,
                         IkResult& result);
// The limits that bind and the largest per-DOF change.
void record_step(const SolverWorkspace& w, const SolveState& s, IkResult& result);
// The goals' squared residual now and as the linear model predicts it after the step.
void predict_goal_progress(const SolverWorkspace& w, SolveState& s);
// q += q̇ (eq. 4.4), then back inside the limits.
void integrate(SolverWorkspace& w, const SolveState& s);
// Each actor's pose from its DOFs.
void write_poses(std::span<IkActor> actors, const SolverWorkspace& w);

}  // namespace shaker::ik
