#include "ik/solver.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "ik/joint_limits.h"
#include "ik/mass_matrix.h"
#include "ik/prioritized_solve.h"
#include "ik/subproblem.h"
#include "skeleton/dofs.h"

namespace shaker::ik {
namespace {

// A free root's rotation vector and its alternative v·(1 − 2π/|v|) are the same rotation.
// clamp_dofs keeps the current pose's at most π long, so near π it can flip to the other side
// while the reference stays where it was; their difference is then nearly 2π and the minimal-
// deviation pull would turn the body the long way round (20° leaps at single frames of CMU
// files facing −Z). The reference is re-expressed on the current pose's side.
void nearest_root_branch(const CharacterModel& model, std::span<const double> dofs,
                         std::span<double> ref) {
  for (int b = 0; b < model.bodypart_count(); ++b) {
    if (model.bodypart(b).joint.type != JointType::kRigidBody) continue;
    const int d = model.first_dof(b) + 3;
    const Vec3 cur(dofs[d], dofs[d + 1], dofs[d + 2]), r(ref[d], ref[d + 1], ref[d + 2]);
    const double len = glm::length(r);
    if (len < 1e-9) continue;
    const Vec3 alt = r * (1.0 - 2.0 * kPi / len);
    if (glm::length(cur - alt) < glm::length(cur - r)) {
      ref[d] = alt.x, ref[d + 1] = alt.y, ref[d + 2] = alt.z;
    }
  }
}

}  // namespace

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

struct Solver::Workspace {
  std::vector<Kinematics> kin;
  std::vector<const Kinematics*> kin_ptr;
  std::vector<std::vector<double>> dofs, ref;
  std::vector<std::vector<int>> cols;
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
  std::vector<char> colnz;  // per column: some constraint row depends on it
  std::vector<ActiveLimit> active;
  Eigen::MatrixXd mfull;
  Subproblem sub;
  PrioritizedSolve levels;
  Eigen::VectorXd y, y_top;
};

Solver::Solver(SolverOptions options) : options_(options), ws_(std::make_unique<Workspace>()) {}
Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

IkResult Solver::solve(std::span<IkActor> actors, std::span<const ConstraintPtr> constraints,
                       double time) {
  Workspace& w = *ws_;
  const SolverOptions& o = options_;
  if (actors.empty()) throw Error("IK solve: no actors");
  const int na = int(actors.size());

  // ---- Set-up: state columns, constraint rows by priority.
  w.models.resize(na);
  for (int a = 0; a < na; ++a) {
    const IkActor& act = actors[a];
    if (!act.model) throw Error("IK solve: actor " + std::to_string(a) + " has no model");
    const CharacterModel& m = *act.model;
    if (!act.live.empty() && int(act.live.size()) != m.dof_count()) {
      throw Error("IK solve: actor " + std::to_string(a) + " live mask has " +
                  std::to_string(act.live.size()) + " entries, expected " +
                  std::to_string(m.dof_count()));
    }
    if (!is_finite(act.pose.root))
      throw Error("IK solve: actor " + std::to_string(a) + " pose is not finite");
    for (int b = 0; b < m.bodypart_count(); ++b) {
      if (!is_finite(act.pose.rotations[b]))
        throw Error("IK solve: actor " + std::to_string(a) + " pose is not finite");
    }
    w.models[a] = &m;
  }
  bool same = int(w.kin.size()) == na;
  for (int a = 0; same && a < na; ++a) same = &w.kin[a].model() == w.models[a];
  if (!same) {
    w.kin.clear();
    for (int a = 0; a < na; ++a) w.kin.emplace_back(*w.models[a]);
  }
  w.kin_ptr.resize(na);
  w.dofs.resize(na);
  w.ref.resize(na);
  w.cols.resize(na);
  w.col_ptr.resize(na);
  w.col_actor.clear();
  w.col_dof.clear();
  for (int a = 0; a < na; ++a) {
    const CharacterModel& m = *w.models[a];
    w.kin_ptr[a] = &w.kin[a];
    w.dofs[a].resize(m.dof_count());
    pose_to_dofs(m, actors[a].pose, w.dofs[a]);
    clamp_dofs(m, w.dofs[a]);
    if (actors[a].reference) {
      w.ref[a].resize(m.dof_count());
      pose_to_dofs(m, *actors[a].reference, w.ref[a]);
    } else {
      w.ref[a].clear();
    }
    w.cols[a].assign(m.dof_count(), -1);
    for (int d = 0; d < m.dof_count(); ++d) {
      if (!actors[a].live.empty() && !actors[a].live[d]) continue;
      w.cols[a][d] = int(w.col_actor.size());
      w.col_actor.push_back(a);
      w.col_dof.push_back(d);
    }
    w.col_ptr[a] = w.cols[a].data();
  }
  const int n = int(w.col_actor.size());
  bool any_reference = false;
  for (int a = 0; a < na; ++a) any_reference |= !w.ref[a].empty();
  const int nc = int(constraints.size());
  // Subtree moments for the constraints that read them at every evaluation; the mass matrix
  // needs them only when another sub-problem follows.
  bool moments = false;
  w.order.resize(nc);
  for (int i = 0; i < nc; ++i) {
    if (!constraints[i]) throw Error("IK solve: constraint " + std::to_string(i) + " is null");
    constraints[i]->validate(w.models);
    moments |= constraints[i]->needs_moments();
    w.order[i] = i;
  }
  std::stable_sort(w.order.begin(), w.order.end(), [&](int x, int y) {
    return constraints[x]->priority() < constraints[y]->priority();
  });
  w.first_row.assign(nc + 1, 0);
  w.level_start.clear();
  int k = 0;
  for (int i = 0; i < nc; ++i) {
    const Constraint& con = *constraints[w.order[i]];
    if (i == 0 || con.priority() != constraints[w.order[i - 1]]->priority())
      w.level_start.push_back(k);
    w.first_row[i] = k;
    k += con.rows();
  }
  w.first_row[nc] = k;
  w.level_start.push_back(k);
  w.jac.assign(size_t(k) * std::max(n, 1), 0.0);
  w.c.assign(k, 0.0);
  w.tol.assign(k, 0.0);
  for (int i = 0; i < nc; ++i) {
    const Constraint& con = *constraints[w.order[i]];
    const double t = con.tolerance(o.position_tolerance, o.angle_tolerance);
    for (int r = w.first_row[i]; r < w.first_row[i + 1]; ++r) w.tol[r] = t;
  }
  w.mass.assign(n, 0.0);
  w.qref.assign(n, 0.0);
  w.qdot.assign(n, 0.0);
  w.q0dot.assign(n, 0.0);
  w.fixed.assign(n, 0);
  w.colnz.assign(n, 0);
  w.tangent_of.assign(n, -1);
  w.sub.reserve(k, n);
  w.levels.reserve(k, n, int(w.level_start.size()));
  w.y.resize(n);
  w.y_top.resize(n);
  if (o.mass_matrix == MassMatrixKind::kFull && w.mfull.rows() != n) w.mfull.resize(n, n);

  const EvalContext ctx{w.kin_ptr, w.col_ptr, time};
  IkResult result;
  result.residuals.assign(nc, 0.0);
  result.satisfied.assign(nc, 0);

  // Evaluates every constraint at the current state (FK first); returns the scaled squared
  // residual. The Jacobian is built separately, only for a state that is stepped from.
  auto evaluate = [&]() {
    for (int a = 0; a < na; ++a) w.kin[a].update(w.dofs[a], moments);
    double rho = 0.0;
    bool all = true;
    for (int i = 0; i < nc; ++i) {
      const int r0 = w.first_row[i], rows = w.first_row[i + 1] - r0;
      constraints[w.order[i]]->evaluate(ctx, std::span<double>(w.c.data() + r0, rows),
                                        JacobianRows{});
      double worst = 0.0;
      for (int r = r0; r < r0 + rows; ++r) {
        worst = std::max(worst, std::fabs(w.c[r]));
        rho += (w.c[r] / w.tol[r]) * (w.c[r] / w.tol[r]);
      }
      result.residuals[w.order[i]] = worst;
      const bool ok = worst <= w.tol[r0];
      result.satisfied[w.order[i]] = ok;
      all &= ok;
    }
    result.solved = all;
    return rho;
  };
  // The Jacobian at the state of the last evaluate() (whose residuals it rewrites unchanged).
  auto evaluate_jacobian = [&]() {
    std::fill(w.jac.begin(), w.jac.end(), 0.0);
    for (int i = 0; i < nc; ++i) {
      const int r0 = w.first_row[i], rows = w.first_row[i + 1] - r0;
      constraints[w.order[i]]->evaluate(ctx, std::span<double>(w.c.data() + r0, rows),
                                        JacobianRows{w.jac.data() + size_t(r0) * n, n});
    }
  };

  double best = HUGE_VAL;
  int stall = 0;
  double pull = 1.0;  // weight of the reference pose's pull
  bool straightened = false, polishing = false;
  int polished = 0;
  auto top_satisfied = [&] {
    const int top_rows = w.level_start.size() > 1 ? w.level_start[1] : k;
    for (int r = 0; r < top_rows; ++r)
      if (std::fabs(w.c[r]) > w.tol[r]) return false;
    return true;
  };
  // Adaptive trust region for the goal levels: grows while the linear model predicts the
  // goals' progress well, shrinks when it does not.
  double radius = o.trust_radius, goal_before = 0.0, goal_predicted = 0.0;
  const int goal_row = w.level_start.size() > 2 ? w.level_start[1] : k;
  auto goal_norm2 = [&] {
    double g = 0.0;
    for (int r = goal_row; r < k; ++r) g += w.c[r] * w.c[r];
    return g;
  };
  for (;;) {
    const double rho = evaluate();
    if (result.iterations > 0 && goal_before > goal_predicted) {
      const double agreement = (goal_before - goal_norm2()) / (goal_before - goal_predicted);
      if (agreement > 0.75)
        radius = std::min(4.0 * radius, 1e3);
      else if (agreement < 0.25)
        radius = std::max(0.25 * radius, 1e-4);
    }
    if (!std::isfinite(rho)) throw Error("IK solve: constraint residual is not finite");
    if (result.solved || n == 0) break;
    if (!polishing) {
      bool stop = result.iterations >= o.max_iterations;
      if (!stop && rho < best * (1.0 - 1e-3)) {
        best = rho;
        stall = 0;
      } else if (!stop && any_reference && pull > 1e-3) {
        // The pull towards the reference is undoing the constraints' progress (its null
        // space is only locally null): weaken it before giving up.
        pull *= 0.25;
      } else if (!stop && ++stall >= o.stall_iterations) {
        stop = true;
      }
      if (stop) {
        // The goals have gone as far as they can; if linearisation error left the top level
        // (planted feet) off, a few steps for it alone put it back exactly.
        if (w.level_start.size() <= 2 || top_satisfied()) break;
        polishing = true;
      }
    }
    if (polishing && (polished++ >= o.polish_iterations || top_satisfied())) break;
    // Only a pose that needs solving leaves its straight limbs: a satisfied start pose (the
    // constraint engine's warped frames) comes back unchanged.
    if (result.iterations == 0 && !straightened) {
      straightened = true;
      bool moved = false;
      for (int a = 0; a < na; ++a)
        moved |=
            leave_straight_limbs(*w.models[a], actors[a].live, o.straight_limb_margin, w.dofs[a]);
      if (moved) continue;
    }
    ++result.iterations;
    evaluate_jacobian();
    // Per column: bit 2 if a top-level row depends on it, bit 1 if a lower level does.
    std::fill(w.colnz.begin(), w.colnz.end(), 0);
    for (int r = 0; r < k; ++r) {
      const double* row = w.jac.data() + size_t(r) * n;
      const char mark = r < (w.level_start.size() > 1 ? w.level_start[1] : k) ? 2 : 1;
      char* __restrict nz = w.colnz.data();
      for (int c = 0; c < n; ++c) nz[c] |= char(mark & -char(row[c] != 0.0));
    }

    // ---- Objective: mass matrix and centre q̇_ref.
    if (!moments)
      for (int a = 0; a < na; ++a) w.kin[a].update_moments();
    for (int a = 0; a < na; ++a) {
      const CharacterModel& m = *w.models[a];
      double diag[kMaxActorDofs];
      diagonal_mass_matrix(w.kin[a], std::span<double>(diag, m.dof_count()));
      const bool refd = !w.ref[a].empty();
      if (refd) nearest_root_branch(m, w.dofs[a], w.ref[a]);
      for (int d = 0; d < m.dof_count(); ++d) {
        const int c = w.cols[a][d];
        if (c < 0) continue;
        w.mass[c] = diag[d] + o.restitution;
        w.qref[c] = refd ? -(w.dofs[a][d] - w.ref[a][d]) / o.step : 0.0;
      }
    }
    if (o.mass_matrix == MassMatrixKind::kFull) {
      w.mfull.setZero();
      for (int a = 0; a < na; ++a) {
        const CharacterModel& m = *w.models[a];
        Eigen::MatrixXd ma(m.dof_count(), m.dof_count());
        full_mass_matrix(w.kin[a], ma);
        for (int d = 0; d < m.dof_count(); ++d) {
          const int c = w.cols[a][d];
          if (c < 0) continue;
          for (int e = 0; e < m.dof_count(); ++e) {
            const int ce = w.cols[a][e];
            if (ce >= 0) w.mfull(c, ce) = ma(d, e);
          }
          w.mfull(c, c) += o.restitution;
        }
      }
    }

    if (o.mass_matrix == MassMatrixKind::kDiagonal) w.sub.set_mass(w.mass, w.qref);

    // ---- Active-set rounds of the sub-problem (4.3.6.5).
    const int top_rows = w.level_start.size() > 1 ? w.level_start[1] : k;
    const Eigen::MatrixXd* full = o.mass_matrix == MassMatrixKind::kFull ? &w.mfull : nullptr;
    std::fill(w.fixed.begin(), w.fixed.end(), 0);
    std::fill(w.tangent_of.begin(), w.tangent_of.end(), -1);
    std::fill(w.q0dot.begin(), w.q0dot.end(), 0.0);
    w.tangents.clear();
    w.active.clear();
    for (int round = 0;; ++round) {
      ++result.solves;
      const SubproblemInput in{w.jac.data(),
                               k,
                               n,
                               top_rows,
                               w.c,
                               o.alpha,
                               w.colnz,
                               any_reference,
                               w.fixed,
                               w.tangent_of,
                               w.tangents,
                               w.q0dot,
                               w.mass,
                               full,
                               w.qref};
      w.sub.build(in);
      const int mv = w.sub.variables();
      auto y = w.y.head(mv);
      const PrioritizedOptions po{o.relax_ratio, o.damping, o.trust_radius > 0.0 ? radius : 0.0,
                                  any_reference};
      result.relaxed |= w.levels.solve(w.sub.a(), w.sub.rhs(), w.level_start, mv,
                                       w.sub.top_variables(), po, y, w.y_top.head(mv));
      if (any_reference) {
        // Minimal deviation (4.4.1): the pull towards the reference pose acts in the null space
        // of every constraint, i.e. argmin |y − y_ref| subject to the levels' equations.
        auto yr = w.sub.yref().head(mv);
        w.levels.project(std::span<double>(yr.data(), mv));
        // Within the goals' trust region too: the linear null space is only locally null.
        const double nr = yr.norm();
        yr *= (nr > radius ? radius / nr : 1.0) * pull;
        y += yr;
      }

      // ---- q̇ = base + T ξ, from the top level alone and from every level.
      w.sub.to_qdot(w.y_top.head(mv), w.qtop);
      if (polishing)
        w.qdot = w.qtop;
      else
        w.sub.to_qdot(y, w.qdot);
      // Bounded joint velocities: the lower levels' share of the step shrinks first, so the
      // top level (planted feet) is still met exactly; only a top-level step beyond the bound
      // scales everything.
      double s = 1.0, over = 1.0;
      for (int c = 0; c < n; ++c) {
        const bool tr = w.kin[w.col_actor[c]].axis(w.col_dof[c]).translation;
        const double lim = tr ? o.max_translation_step : o.max_rotation_step;
        const double top = w.qtop[c], rest = w.qdot[c] - top;
        if (std::fabs(top) >= lim) {
          over = std::max(over, std::fabs(top) / lim);
          s = 0.0;
        } else if (std::fabs(top + rest) > lim) {
          s = std::min(s, ((rest > 0.0 ? lim : -lim) - top) / rest);
        }
      }
      for (int c = 0; c < n; ++c) w.qdot[c] = (w.qtop[c] + s * (w.qdot[c] - w.qtop[c])) / over;
      for (double v : w.qdot)
        if (!std::isfinite(v)) throw Error("IK solve: the step is not finite");

      // ---- Trial integration: does the step carry a joint past a limit?
      if (round >= o.max_active_set_rounds) break;
      bool added = false;
      for (int a = 0; a < na; ++a) {
        LimitActivation act{w.cols[a].data(), w.dofs[a].data(), &w.qdot,   &w.q0dot, &w.fixed,
                            &w.tangent_of,    &w.tangents,      &w.active, a};
        added |= activate_limits(*w.models[a], act);
      }
      if (!added) break;
    }
    // The limits that bind the goals' last sub-problem (polishing steps only restore the top
    // level).
    if (!polishing) result.active_limits = w.active;
    result.max_step = std::max(result.max_step, [&] {
      double mx = 0.0;
      for (double v : w.qdot) mx = std::max(mx, std::fabs(v));
      return mx;
    }());

    goal_before = goal_norm2();
    goal_predicted = 0.0;
    for (int r = goal_row; r < k; ++r) {
      const double* row = w.jac.data() + size_t(r) * n;
      double v = w.c[r];
      for (int c = 0; c < n; ++c) v += row[c] * w.qdot[c];
      goal_predicted += v * v;
    }

    // ---- Integrate (eq. 4.4) and stay inside the limits.
    for (int c = 0; c < n; ++c) w.dofs[w.col_actor[c]][w.col_dof[c]] += w.qdot[c];
    for (int a = 0; a < na; ++a) clamp_dofs(*w.models[a], w.dofs[a]);
  }

  for (int a = 0; a < na; ++a) dofs_to_pose(*w.models[a], w.dofs[a], actors[a].pose);
  return result;
}

}  // namespace shaker::ik
