// The iteration stages of an IK solve (ik/solver_stages.h).
#include "ik/solver_stages.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "ik/joint_limits.h"
#include "ik/mass_matrix.h"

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

bool top_satisfied(const SolverWorkspace& w, const SolveState& s) {
  for (int r = 0; r < s.top_rows; ++r)
    if (std::fabs(w.c[r]) > w.tol[r]) return false;
  return true;
}

double goal_norm2(const SolverWorkspace& w, const SolveState& s) {
  double g = 0.0;
  for (int r = s.goal_row; r < s.rows; ++r) g += w.c[r] * w.c[r];
  return g;
}

// y from the levels' equations, plus the reference pose's pull in their null space.
void solve_levels(const SolverOptions& o, SolverWorkspace& w, const SolveState& s,
                  const Eigen::MatrixXd* full, IkResult& result) {
  const SubproblemInput in{
      w.jac.data(),    s.rows,  s.columns,    s.top_rows, w.c,     o.alpha, w.colnz, w.rownz,
      s.any_reference, w.fixed, w.tangent_of, w.tangents, w.q0dot, w.mass,  full,    w.qref};
  w.sub.build(in);
  const int mv = w.sub.variables();
  auto y = w.y.head(mv);
  const PrioritizedOptions po{o.relax_ratio, o.damping, o.trust_radius > 0.0 ? s.radius : 0.0,
                              s.any_reference};
  result.relaxed |= w.levels.solve(w.sub.a(), w.sub.rhs(), w.level_start, mv, w.sub.top_variables(),
                                   po, y, w.y_top.head(mv));
  if (s.any_reference) {
    // Minimal deviation (4.4.1): the pull towards the reference pose acts in the null space
    // of every constraint, i.e. argmin |y − y_ref| subject to the levels' equations.
    auto yr = w.sub.yref().head(mv);
    w.levels.project(std::span<double>(yr.data(), mv));
    // Within the goals' trust region too: the linear null space is only locally null.
    const double nr = yr.norm();
    yr *= (nr > s.radius ? s.radius / nr : 1.0) * s.pull;
    y += yr;
  }
}

// q̇ = base + T ξ, from the top level alone and from every level, within the per-DOF bounds:
// the lower levels' share of the step shrinks first, so the top level (planted feet) is still
// met exactly; only a top-level step beyond the bound scales everything.
void bounded_step(const SolverOptions& o, SolverWorkspace& w, const SolveState& s) {
  const int mv = w.sub.variables(), n = s.columns;
  w.sub.to_qdot(w.y_top.head(mv), w.qtop);
  if (s.polishing)
    w.qdot = w.qtop;
  else
    w.sub.to_qdot(w.y.head(mv), w.qdot);
  double scale = 1.0, over = 1.0;
  for (int c = 0; c < n; ++c) {
    const bool tr = w.kin[w.col_actor[c]].axis(w.col_dof[c]).translation;
    const double lim = tr ? o.max_translation_step : o.max_rotation_step;
    const double top = w.qtop[c], rest = w.qdot[c] - top;
    if (std::fabs(top) >= lim) {
      over = std::max(over, std::fabs(top) / lim);
      scale = 0.0;
    } else if (std::fabs(top + rest) > lim) {
      scale = std::min(scale, ((rest > 0.0 ? lim : -lim) - top) / rest);
    }
  }
  for (int c = 0; c < n; ++c) w.qdot[c] = (w.qtop[c] + scale * (w.qdot[c] - w.qtop[c])) / over;
  for (double v : w.qdot)
    if (!std::isfinite(v)) throw Error("IK solve: the step is not finite");
}

}  // namespace

double evaluate_constraints(std::span<const ConstraintPtr> constraints, const EvalContext& ctx,
                            SolverWorkspace& w, const SolveState& s, IkResult& result) {
  for (int a = 0; a < s.actors; ++a) w.kin[a].update(w.dofs[a], s.moments);
  double rho = 0.0;
  bool all = true;
  for (int i = 0; i < s.constraints; ++i) {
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
}

void adapt_trust_region(const SolverWorkspace& w, SolveState& s, int iterations) {
  if (iterations == 0 || !(s.goal_before > s.goal_predicted)) return;
  const double agreement = (s.goal_before - goal_norm2(w, s)) / (s.goal_before - s.goal_predicted);
  if (agreement > 0.75)
    s.radius = std::min(4.0 * s.radius, 1e3);
  else if (agreement < 0.25)
    s.radius = std::max(0.25 * s.radius, 1e-4);
}

bool should_stop(const SolverOptions& o, const SolverWorkspace& w, SolveState& s, double rho,
                 int iterations) {
  if (!s.polishing) {
    bool stop = iterations >= o.max_iterations;
    if (!stop && rho < s.best * (1.0 - 1e-3)) {
      s.best = rho;
      s.stall = 0;
    } else if (!stop && s.any_reference && s.pull > 1e-3) {
      // The pull towards the reference is undoing the constraints' progress (its null space is
      // only locally null): weaken it before giving up.
      s.pull *= 0.25;
    } else if (!stop && ++s.stall >= o.stall_iterations) {
      stop = true;
    }
    if (stop) {
      // The goals have gone as far as they can; if linearisation error left the top level
      // (planted feet) off, a few steps for it alone put it back exactly.
      if (w.level_start.size() <= 2 || top_satisfied(w, s)) return true;
      s.polishing = true;
    }
  }
  return s.polishing && (s.polished++ >= o.polish_iterations || top_satisfied(w, s));
}

bool leave_straight_limbs_once(std::span<const IkActor> actors, const SolverOptions& o,
                               SolverWorkspace& w, SolveState& s, int iterations) {
  // Only a pose that needs solving leaves its straight limbs: a satisfied start pose (the
  // constraint engine's warped frames) comes back unchanged.
  if (iterations != 0 || s.straightened) return false;
  s.straightened = true;
  bool moved = false;
  for (int a = 0; a < s.actors; ++a)
    moved |= leave_straight_limbs(*w.models[a], actors[a].live, o.straight_limb_margin, w.dofs[a]);
  return moved;
}

namespace {

// Per column: bit 2 if a top-level row depends on it, bit 1 if a lower level does. Per row:
// whether it is nonzero (a floor corner above its margin is not), and the span of its entries
// that are not +0 (-0 included, so that zeroing the span restores J exactly).
void mark_nonzeros(SolverWorkspace& w, const SolveState& s) {
  const int n = s.columns;
  auto written = [](double v) { return std::bit_cast<uint64_t>(v) != 0; };
  std::fill(w.colnz.begin(), w.colnz.end(), 0);
  for (int r = 0; r < s.rows; ++r) {
    const double* row = w.jac.data() + size_t(r) * n;
    int first = int(std::find_if(row, row + n, written) - row), end = n;
    if (first == n) first = end = 0;
    while (end > first && !written(row[end - 1])) --end;
    w.row_span[r] = {first, end};
    const char mark = r < s.top_rows ? 2 : 1;
    char* __restrict nz = w.colnz.data();
    char any = 0;
    for (int c = first; c < end; ++c) {
      const char m = char(mark & -char(row[c] != 0.0));
      nz[c] |= m;
      any |= m;
    }
    w.rownz[r] = any != 0;
  }
}

}  // namespace

void linearise(std::span<const ConstraintPtr> constraints, const EvalContext& ctx,
               SolverWorkspace& w, const SolveState& s) {
  const int n = s.columns;
  // J back to zero: only each row's written span can hold anything else.
  for (int r = 0; r < s.rows; ++r) {
    double* row = w.jac.data() + size_t(r) * n;
    std::fill(row + w.row_span[r].first, row + w.row_span[r].second, 0.0);
  }
  // The residuals of the last evaluate_constraints are rewritten unchanged.
  for (int i = 0; i < s.constraints; ++i) {
    const int r0 = w.first_row[i], rows = w.first_row[i + 1] - r0;
    constraints[w.order[i]]->evaluate(ctx, std::span<double>(w.c.data() + r0, rows),
                                      JacobianRows{w.jac.data() + size_t(r0) * n, n});
  }
  mark_nonzeros(w, s);
}

void build_objective(const SolverOptions& o, SolverWorkspace& w, const SolveState& s) {
  if (!s.moments)
    for (int a = 0; a < s.actors; ++a) w.kin[a].update_moments();
  for (int a = 0; a < s.actors; ++a) {
    const CharacterModel& m = *w.models[a];
    double diag[kMaxActorDofs];
    diagonal_mass_matrix(w.kin[a], std::span<double>(diag, m.dof_count()), w.cols[a]);
    const bool refd = !w.ref[a].empty();
    if (refd) nearest_root_branch(m, w.dofs[a], w.ref[a]);
    for (int d = 0; d < m.dof_count(); ++d) {
      const int c = w.cols[a][d];
      if (c < 0) continue;
      w.mass[c] = diag[d] + o.restitution;
      w.qref[c] = refd ? -(w.dofs[a][d] - w.ref[a][d]) / o.step : 0.0;
    }
  }
  if (o.mass_matrix == MassMatrixKind::kDiagonal) {
    w.sub.set_mass(w.mass, w.qref);
    return;
  }
  w.mfull.setZero();
  for (int a = 0; a < s.actors; ++a) {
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

void solve_within_limits(const SolverOptions& o, SolverWorkspace& w, const SolveState& s,
                         IkResult& result) {
  const Eigen::MatrixXd* full = o.mass_matrix == MassMatrixKind::kFull ? &w.mfull : nullptr;
  std::fill(w.fixed.begin(), w.fixed.end(), 0);
  std::fill(w.tangent_of.begin(), w.tangent_of.end(), -1);
  std::fill(w.q0dot.begin(), w.q0dot.end(), 0.0);
  w.tangents.clear();
  w.active.clear();
  for (int round = 0;; ++round) {
    ++result.solves;
    solve_levels(o, w, s, full, result);
    bounded_step(o, w, s);
    // Trial integration: does the step carry a joint past a limit? Then it is held on the
    // limit's boundary and the sub-problem solved again.
    if (round >= o.max_active_set_rounds) break;
    bool added = false;
    for (int a = 0; a < s.actors; ++a) {
      LimitActivation act{w.cols[a].data(), w.dofs[a].data(), &w.qdot,   &w.q0dot, &w.fixed,
                          &w.tangent_of,    &w.tangents,      &w.active, a};
      added |= activate_limits(*w.models[a], act);
    }
    if (!added) break;
  }
}

void record_step(const SolverWorkspace& w, const SolveState& s, IkResult& result) {
  // The limits that bind the goals' last sub-problem (polishing steps only restore the top
  // level).
  if (!s.polishing) result.active_limits = w.active;
  double mx = 0.0;
  for (double v : w.qdot) mx = std::max(mx, std::fabs(v));
  result.max_step = std::max(result.max_step, mx);
}

void predict_goal_progress(const SolverWorkspace& w, SolveState& s) {
  const int n = s.columns;
  s.goal_before = goal_norm2(w, s);
  s.goal_predicted = 0.0;
  for (int r = s.goal_row; r < s.rows; ++r) {
    const double* row = w.jac.data() + size_t(r) * n;
    double v = w.c[r];
    for (int c = 0; c < n; ++c) v += row[c] * w.qdot[c];
    s.goal_predicted += v * v;
  }
}

void integrate(SolverWorkspace& w, const SolveState& s) {
  for (int c = 0; c < s.columns; ++c) w.dofs[w.col_actor[c]][w.col_dof[c]] += w.qdot[c];
  for (int a = 0; a < s.actors; ++a) {
    const CharacterModel& m = *w.models[a];
    std::vector<char>& state = w.settled[a];
    for (int b = 0; b < m.bodypart_count(); ++b) {
      if (state[b] == kSettled) continue;
      const bool moved = clamp_bodypart_dofs(m, b, w.dofs[a]);
      if (state[b] == kHeld && !moved) state[b] = kSettled;
    }
  }
}

}  // namespace shaker::ik
