#include "ik/solver.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "ik/joint_limits.h"
#include "ik/mass_matrix.h"
#include "skeleton/dofs.h"

namespace shaker::ik {

namespace {

// In-place Cholesky of the leading k×k block (lower triangle used); returns the smallest and
// largest pivot (the squared diagonal of L). A non-positive pivot stops the factorisation.
bool cholesky(Eigen::Ref<Eigen::MatrixXd> g, int k, double& min_pivot, double& max_pivot) {
  min_pivot = HUGE_VAL;
  max_pivot = 0.0;
  for (int j = 0; j < k; ++j) {
    double d = g(j, j);
    for (int p = 0; p < j; ++p) d -= g(j, p) * g(j, p);
    min_pivot = std::min(min_pivot, d);
    max_pivot = std::max(max_pivot, d);
    if (!(d > 0.0)) return false;
    const double l = std::sqrt(d);
    g(j, j) = l;
    for (int i = j + 1; i < k; ++i) {
      double s = g(i, j);
      for (int p = 0; p < j; ++p) s -= g(i, p) * g(j, p);
      g(i, j) = s / l;
    }
  }
  return true;
}

void cholesky_solve(const Eigen::Ref<const Eigen::MatrixXd>& l, int k,
                    Eigen::Ref<Eigen::VectorXd> b) {
  for (int i = 0; i < k; ++i) {
    double s = b(i);
    for (int p = 0; p < i; ++p) s -= l(i, p) * b(p);
    b(i) = s / l(i, i);
  }
  for (int i = k - 1; i >= 0; --i) {
    double s = b(i);
    for (int p = i + 1; p < k; ++p) s -= l(p, i) * b(p);
    b(i) = s / l(i, i);
  }
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// A free variable of the reduced sub-problem: q̇[c0] += u0 ξ, q̇[c1] += u1 ξ (a single DOF has
// c1 = c0 and u1 = 0).
struct FreeVar {
  int c0 = 0, c1 = -1;
  double u0 = 1.0, u1 = 0.0;
};

// Moves live hinges and elbow bends that sit on a limit `margin` inside it (or to mid-range
// for a narrower range); returns true if any moved.
bool leave_straight_limbs(const CharacterModel& m, const std::vector<char>& live, double margin,
                          std::vector<double>& dofs) {
  bool moved = false;
  if (!(margin > 0.0)) return moved;
  for (int b = 1; b < m.bodypart_count(); ++b) {
    const Joint& j = m.bodypart(b).joint;
    if (j.type != JointType::kHinge && j.type != JointType::kElbow) continue;
    const int d = m.first_dof(b);
    if (!live.empty() && !live[d]) continue;
    const Range& r = j.limits[0];
    const double inset = std::min(margin, 0.5 * (r.max - r.min));
    if (dofs[d] <= r.min) {
      dofs[d] = r.min + inset;
      moved = true;
    } else if (dofs[d] >= r.max) {
      dofs[d] = r.max - inset;
      moved = true;
    }
  }
  return moved;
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
  std::vector<double> mass, qref, qdot, qtop, q0dot, xi_c, isw, trial;
  std::vector<char> fixed;
  std::vector<int> tangent_of;  // per column: index into tangents, or -1
  std::vector<int> trial_nz;    // columns where the base step is non-zero
  std::vector<Tangent> tangents;
  std::vector<FreeVar> vars;
  std::vector<int> vc0, vc1;
  std::vector<double> vu0, vu1;
  std::vector<char> colnz;  // per column: some constraint row depends on it
  std::vector<ActiveLimit> active;
  // A and its projections are row-major: every product below is a dot product of rows.
  RowMatrix a, p, aq, qrows;
  Eigen::MatrixXd g, gsave, proj, mfull, h, t;
  std::vector<std::pair<int, int>> done;
  std::vector<int> width;
  Eigen::VectorXd rhs, y, y_top, yref, res, res2, z;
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
  bool moments = true;  // the mass matrix always needs them
  w.order.resize(nc);
  for (int i = 0; i < nc; ++i) {
    if (!constraints[i]) throw Error("IK solve: constraint " + std::to_string(i) + " is null");
    constraints[i]->validate(w.models);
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
    w.done.resize(w.level_start.size());
    w.width.resize(w.level_start.size());
    w.first_row[i] = k;
    k += con.rows();
  }
  w.first_row[nc] = k;
  w.level_start.push_back(k);
  w.done.resize(w.level_start.size());
  w.width.resize(w.level_start.size());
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
  w.vc0.resize(n);
  w.vc1.resize(n);
  w.vu0.resize(n);
  w.vu1.resize(n);
  w.tangent_of.assign(n, -1);
  if (w.a.rows() != k || w.a.cols() != n) {
    w.a.resize(k, n);
    w.p.resize(k, n);
    w.qrows.resize(k, n);
    w.g.resize(k, k);
    w.gsave.resize(k, k);
    w.res2.resize(k);
    w.y_top.resize(n);
    w.yref.resize(n);
    w.proj.resize(k, k);
    w.aq.resize(std::max(k, 1), k);
    w.rhs.resize(k);
    w.res.resize(k);
    w.z.resize(k);
    w.y.resize(n);
  }
  if (o.mass_matrix == MassMatrixKind::kFull && w.mfull.rows() != n) {
    w.mfull.resize(n, n);
    w.h.resize(n, n);
    w.t.resize(n, n);
  }

  const EvalContext ctx{w.kin_ptr, w.col_ptr, time};
  IkResult result;
  result.residuals.assign(nc, 0.0);
  result.satisfied.assign(nc, 0);

  // Evaluates every constraint at the current state; returns the scaled squared residual.
  auto evaluate = [&]() {
    for (int a = 0; a < na; ++a) w.kin[a].update(w.dofs[a], moments);
    std::fill(w.jac.begin(), w.jac.end(), 0.0);
    double rho = 0.0;
    bool all = true;
    for (int i = 0; i < nc; ++i) {
      const int r0 = w.first_row[i], rows = w.first_row[i + 1] - r0;
      constraints[w.order[i]]->evaluate(ctx, std::span<double>(w.c.data() + r0, rows),
                                        JacobianRows{w.jac.data() + size_t(r0) * n, n});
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
    // Per column: 2 if a top-level row depends on it, 1 if only lower levels do, 0 if none.
    std::fill(w.colnz.begin(), w.colnz.end(), 0);
    for (int r = 0; r < k; ++r) {
      const double* row = w.jac.data() + size_t(r) * n;
      const char mark = r < (w.level_start.size() > 1 ? w.level_start[1] : k) ? 2 : 1;
      for (int c = 0; c < n; ++c)
        if (row[c] != 0.0) w.colnz[c] = std::max(w.colnz[c], mark);
    }

    // ---- Objective: mass matrix and centre q̇_ref.
    for (int a = 0; a < na; ++a) {
      const CharacterModel& m = *w.models[a];
      double diag[kMaxActorDofs];
      diagonal_mass_matrix(w.kin[a], std::span<double>(diag, m.dof_count()));
      const bool refd = !w.ref[a].empty();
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

    // ---- Active-set rounds of the sub-problem (4.3.6.5).
    std::fill(w.fixed.begin(), w.fixed.end(), 0);
    std::fill(w.tangent_of.begin(), w.tangent_of.end(), -1);
    std::fill(w.q0dot.begin(), w.q0dot.end(), 0.0);
    w.tangents.clear();
    w.active.clear();
    for (int round = 0;; ++round) {
      ++result.solves;
      // Free variables.
      w.vars.clear();
      // A DOF no constraint moves stays put (its minimum-norm velocity is zero) unless a
      // reference pose pulls it; leaving it out keeps the dense solve small.
      // The variables the top level depends on come first, so that its rows (and the
      // projections onto their null space) only span the leading m_top columns.
      int m_top = 0;
      for (int pass = 0; pass < 2; ++pass) {
        for (int c = 0; c < n; ++c) {
          if (w.fixed[c] || w.tangent_of[c] >= 0 || (!any_reference && !w.colnz[c])) continue;
          if ((w.colnz[c] == 2) == (pass == 0)) w.vars.push_back({c, c, 1.0, 0.0});
        }
        for (const Tangent& t : w.tangents) {
          if ((w.colnz[t.c0] == 2 || w.colnz[t.c1] == 2) == (pass == 0))
            w.vars.push_back({t.c0, t.c1, t.u0, t.u1});
        }
        if (pass == 0) m_top = int(w.vars.size());
      }
      const int mv = int(w.vars.size());
      w.xi_c.assign(mv, 0.0);
      w.isw.assign(mv, 0.0);
      // base = q̇0 + T ξ_c: the objective's unconstrained optimum within the active set.
      w.trial.assign(w.q0dot.begin(), w.q0dot.end());
      auto jt = [&](int r, const FreeVar& v) {
        const double* row = w.jac.data() + size_t(r) * n;
        return row[v.c0] * v.u0 + row[v.c1] * v.u1;
      };
      if (o.mass_matrix == MassMatrixKind::kDiagonal) {
        for (int j = 0; j < mv; ++j) {
          const FreeVar& v = w.vars[j];
          double wj = v.u0 * v.u0 * w.mass[v.c0], g = -v.u0 * w.mass[v.c0] * w.q0dot[v.c0];
          double gr = v.u0 * w.mass[v.c0] * w.qref[v.c0];
          if (v.c1 >= 0) {
            wj += v.u1 * v.u1 * w.mass[v.c1];
            g -= v.u1 * w.mass[v.c1] * w.q0dot[v.c1];
            gr += v.u1 * w.mass[v.c1] * w.qref[v.c1];
          }
          w.xi_c[j] = g / wj;
          w.isw[j] = 1.0 / std::sqrt(wj);
          w.yref(j) = gr * w.isw[j];
          w.trial[v.c0] += v.u0 * w.xi_c[j];
          if (v.c1 >= 0) w.trial[v.c1] += v.u1 * w.xi_c[j];
        }
        for (int j = 0; j < mv; ++j) {
          w.vc0[j] = w.vars[j].c0;
          w.vc1[j] = w.vars[j].c1;
          w.vu0[j] = w.vars[j].u0 * w.isw[j];
          w.vu1[j] = w.vars[j].u1 * w.isw[j];
        }
        for (int r = 0; r < k; ++r) {
          const double* row = w.jac.data() + size_t(r) * n;
          double* ar = &w.a(r, 0);
          for (int j = 0; j < mv; ++j) ar[j] = row[w.vc0[j]] * w.vu0[j] + row[w.vc1[j]] * w.vu1[j];
        }
      } else {
        // Full: H = T^T M T = L L^T, ξ = ξ_c + L^-T y, A = J T L^-T.
        auto tm = w.t.topLeftCorner(n, mv);
        tm.setZero();
        for (int j = 0; j < mv; ++j) {
          tm(w.vars[j].c0, j) = w.vars[j].u0;
          tm(w.vars[j].c1, j) += w.vars[j].u1;
        }
        auto hm = w.h.topLeftCorner(mv, mv);
        hm.noalias() = tm.transpose() * w.mfull * tm;
        Eigen::VectorXd e(n);
        for (int c = 0; c < n; ++c) e(c) = -w.q0dot[c];
        const Eigen::VectorXd gv = tm.transpose() * (w.mfull * e);
        for (int c = 0; c < n; ++c) e(c) = w.qref[c];
        w.yref.head(mv) = tm.transpose() * (w.mfull * e);
        double mn, mx;
        if (!cholesky(hm, mv, mn, mx))
          throw Error("IK solve: mass matrix is not positive definite");
        Eigen::VectorXd xc = gv;
        cholesky_solve(hm, mv, xc);
        for (int i = 0; i < mv; ++i) {  // y_ref = L^-1 T^T M q̇_ref
          double acc = w.yref(i);
          for (int p = 0; p < i; ++p) acc -= hm(i, p) * w.yref(p);
          w.yref(i) = acc / hm(i, i);
        }
        for (int j = 0; j < mv; ++j) {
          w.xi_c[j] = xc(j);
          w.trial[w.vars[j].c0] += w.vars[j].u0 * xc(j);
          if (w.vars[j].c1 >= 0) w.trial[w.vars[j].c1] += w.vars[j].u1 * xc(j);
        }
        for (int r = 0; r < k; ++r) {
          // Row r of J T, then solve x L^T = row, i.e. L x^T = row^T (forward substitution).
          for (int j = 0; j < mv; ++j) {
            double s = jt(r, w.vars[j]);
            for (int p = 0; p < j; ++p) s -= hm(j, p) * w.a(r, p);
            w.a(r, j) = s / hm(j, j);
          }
        }
      }
      // The base step is zero but for the columns the active limits touch.
      w.trial_nz.clear();
      for (int c = 0; c < n; ++c)
        if (w.trial[c] != 0.0) w.trial_nz.push_back(c);
      for (int r = 0; r < k; ++r) {
        const double* row = w.jac.data() + size_t(r) * n;
        double s = 0.0;
        for (int c : w.trial_nz) s += row[c] * w.trial[c];
        w.rhs(r) = -o.alpha * w.c[r] - s;
      }

      // ---- Prioritised minimum-norm solve of A y = rhs, level by level. Level l's rows are
      // projected onto the null space of the levels above: P_l = A_l − Σ_j (A_l P_j^T) G_j^-1 P_j
      // with G_j = P_j P_j^T (the P_j are mutually orthogonal), each G_j kept as its Cholesky
      // factor (lightly regularised so a rank-deficient level still projects).
      auto y = w.y.head(mv);
      y.setZero();
      int done = 0;  // levels projected so far, as (first row, rows) in w.done
      auto project = [&](Eigen::Ref<RowMatrix> x, int rows) {
        for (int d = 0; d < done; ++d) {
          const int q0 = w.done[d].first, kq = w.done[d].second, wq = w.width[d];
          const auto qd = w.qrows.block(q0, 0, kq, wq);  // orthonormal rows
          auto t = w.aq.topLeftCorner(rows, kq);
          t.noalias() = x.leftCols(wq).lazyProduct(qd.transpose());
          x.leftCols(wq).noalias() -= t.lazyProduct(qd);
        }
      };
      for (size_t lv = 0; lv + 1 < w.level_start.size(); ++lv) {
        const int r0 = w.level_start[lv], kl = w.level_start[lv + 1] - r0;
        if (lv == 1) w.y_top.head(mv) = y;
        if (kl == 0 || mv == 0) continue;
        const auto al = w.a.block(r0, 0, kl, mv);
        auto res = w.res.head(kl);
        res.noalias() = w.rhs.segment(r0, kl) - al.lazyProduct(y);
        const int width = lv == 0 ? m_top : mv;
        auto pfull = w.p.block(r0, 0, kl, mv);
        pfull = al;
        project(pfull, kl);
        const auto pl = w.p.block(r0, 0, kl, width);
        auto gs = w.gsave.topLeftCorner(kl, kl);
        gs.noalias() = pl.lazyProduct(pl.transpose());
        const double scale = gs.diagonal().maxCoeff();
        if (!(scale > 0.0)) continue;  // nothing this level can move
        auto gl = w.g.topLeftCorner(kl, kl);
        gl = gs;
        double mn, mx;
        const bool ok = cholesky(gl, kl, mn, mx);
        const double ratio = ok ? mn / mx : 0.0;
        // The projector's factor: G itself when well-conditioned.
        auto lp = w.proj.block(r0, r0, kl, kl);
        if (ok && ratio > 1e-10) {
          lp = gl;
        } else {
          lp = gs;
          lp.diagonal().array() += 1e-10 * scale;
          cholesky(lp, kl, mn, mx);
        }
        // Orthonormal rows spanning this level: Q = L^-1 P (Q Q^T = I).
        for (int i = 0; i < kl; ++i) {
          auto qi = w.qrows.row(r0 + i).head(width);
          qi = pl.row(i);
          for (int p = 0; p < i; ++p) qi -= lp(i, p) * w.qrows.row(r0 + p).head(width);
          qi /= lp(i, i);
        }
        w.width[done] = width;
        w.done[done++] = {r0, kl};
        double mu = 0.0;
        if (ratio < o.relax_ratio) {
          // Near-singular (the pivot ratio bounds the condition number from below): damp this
          // level only.
          mu = o.damping * scale * (1.0 - ratio / o.relax_ratio);
          result.relaxed = true;
        }
        auto z = w.z.head(kl);
        auto solve_damped = [&](double m2) {
          gl = gs;
          gl.diagonal().array() += m2;
          double a, b;
          cholesky(gl, kl, a, b);
          z = res;
          cholesky_solve(gl, kl, z);
        };
        if (mu > 0.0 || !ok) {
          solve_damped(mu);
        } else {
          z = res;
          cholesky_solve(gl, kl, z);
        }
        if (lv > 0 && o.trust_radius > 0.0) {
          // Goals move at most `radius` in the mass-weighted metric (|y| = |q̇|_M) per
          // sub-problem: find the damping mu with |y(mu)| = radius by Newton's method on
          // 1/|y| (Moré & Sorensen), so a goal that is far, or nearly singular, is approached
          // along a well-conditioned path instead of a huge thrashing step.
          auto ynorm = [&] { return std::sqrt(std::max(0.0, z.dot(gs * z))); };
          double yn = ynorm();
          if (yn > radius) {
            result.relaxed = true;
            for (int it = 0; it < 8 && std::fabs(yn - radius) > 0.05 * radius; ++it) {
              auto wv = w.res2.head(kl);
              wv = z;
              cholesky_solve(gl, kl, wv);
              const double dphi = z.dot(gs * wv) / (yn * yn * yn);
              if (!(dphi > 0.0)) break;
              mu = std::max(0.0, mu - (1.0 / yn - 1.0 / radius) / dphi);
              solve_damped(mu);
              yn = ynorm();
            }
          }
        }
        y.head(width).noalias() += pl.transpose().lazyProduct(z);
      }

      if (w.level_start.size() <= 2) w.y_top.head(mv) = y;
      if (any_reference) {
        // Minimal deviation (4.4.1): the pull towards the reference pose acts in the null space
        // of every constraint, i.e. argmin |y − y_ref| subject to the levels' equations.
        auto yr = w.yref.head(mv);
        Eigen::Map<RowMatrix> yrow(yr.data(), 1, mv);
        project(yrow, 1);
        // Within the goals' trust region too: the linear null space is only locally null.
        const double nr = yr.norm();
        yr *= (nr > radius ? radius / nr : 1.0) * pull;
        y += yr;
      }

      // ---- q̇ = base + T ξ, from the top level alone and from every level.
      auto to_qdot = [&](const Eigen::Ref<const Eigen::VectorXd>& yv, std::vector<double>& out) {
        out.assign(w.trial.begin(), w.trial.end());
        if (o.mass_matrix == MassMatrixKind::kDiagonal) {
          for (int j = 0; j < mv; ++j) {
            const FreeVar& v = w.vars[j];
            const double dx = yv(j) * w.isw[j];
            out[v.c0] += v.u0 * dx;
            if (v.c1 >= 0) out[v.c1] += v.u1 * dx;
          }
          return;
        }
        // ξ − ξ_c = L^-T y by back substitution.
        Eigen::VectorXd x = yv;
        const auto hm = w.h.topLeftCorner(mv, mv);
        for (int i = mv - 1; i >= 0; --i) {
          double acc = x(i);
          for (int p = i + 1; p < mv; ++p) acc -= hm(p, i) * x(p);
          x(i) = acc / hm(i, i);
        }
        for (int j = 0; j < mv; ++j) {
          out[w.vars[j].c0] += w.vars[j].u0 * x(j);
          if (w.vars[j].c1 >= 0) out[w.vars[j].c1] += w.vars[j].u1 * x(j);
        }
      };
      to_qdot(w.y_top.head(mv), w.qtop);
      if (polishing)
        w.qdot = w.qtop;
      else
        to_qdot(y, w.qdot);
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
