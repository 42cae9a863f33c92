#include "ik/solver.h"

#include <cmath>

#include "core/error.h"
#include "ik/solver_stages.h"
#include "skeleton/dofs.h"

namespace shaker::ik {

std::vector<char> live_dofs(const CharacterModel& model, GroupSet groups) {
  std::vector<char> live(size_t(model.dof_count()), 0);
  for (int b = 0; b < model.bodypart_count(); ++b) {
    if (!has_group(groups, model.bodypart(b).group)) continue;
    const int first = model.first_dof(b);
    for (int d = 0; d < dof_count(model.bodypart(b).joint.type); ++d) live[first + d] = 1;
  }
  return live;
}

std::string describe(const CharacterModel& model, const ActiveLimit& limit) {
  const Bodypart& b = model.bodypart(limit.bodypart);
  if (limit.swing) return b.name + " swing cone";
  return b.name + " " + dof_name(b.joint, limit.dof);
}

// The buffers persist between solves (ik/solver_stages.h).
struct Solver::Workspace : SolverWorkspace {};

Solver::Solver(SolverOptions options) : options_(options), ws_(std::make_unique<Workspace>()) {}
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

IkResult Solver::solve(std::span<IkActor> actors, std::span<const ConstraintPtr> constraints,
                       double time) {
  SolverWorkspace& w = *ws_;
  const SolverOptions& o = options_;
  if (actors.empty()) throw Error("IK solve: no actors");
  SolveState s;
  check_actors(actors, w);
  set_up_columns(actors, w, s);
  set_up_rows(constraints, o, w, s);
  s.radius = o.trust_radius;
  const EvalContext ctx{w.kin_ptr, w.col_ptr, time};
  IkResult result;
  result.residuals.assign(s.constraints, 0.0);
  result.satisfied.assign(s.constraints, 0);
  for (;;) {
    const double rho = evaluate_constraints(constraints, ctx, w, s, result);
    adapt_trust_region(w, s, result.iterations);
    if (!std::isfinite(rho)) throw Error("IK solve: constraint residual is not finite");
    if (result.solved || s.columns == 0) break;
    if (should_stop(o, w, s, rho, result.iterations)) break;
    if (leave_straight_limbs_once(actors, o, w, s, result.iterations)) continue;
    ++result.iterations;
    linearise(constraints, ctx, w, s);
    build_objective(o, w, s);
    solve_within_limits(o, w, s, result);
    record_step(w, s, result);
    predict_goal_progress(w, s);
    integrate(w, s);
  }
  write_poses(actors, w);
  return result;
}

}  // namespace shaker::ik
