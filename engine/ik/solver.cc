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

// A free variable of the reduced sub-problem: q̇[c0] += u0 ξ, q̇[c1] += u1 ξ (c1 < 0: none).
struct FreeVar {
  int c0 = 0, c1 = -1;
  double u0 = 1.0, u1 = 0.0;
};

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
  std::vector<double> mass, qref, qdot, q0dot, xi_c, isw, trial;
  std::vector<char> fixed;
  std::vector<int> tangent_of;  // per column: index into tangents, or -1
  std::vector<Tangent> tangents;
  std::vector<FreeVar> vars;
  std::vector<ActiveLimit> active;
  Eigen::MatrixXd a, p, q, aq, g, mfull, h, t;
  Eigen::VectorXd rhs, y, res, z;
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
  w.tangent_of.assign(n, -1);
  if (w.a.rows() != k || w.a.cols() != n) {
    w.a.resize(k, n);
    w.p.resize(k, n);
    w.aq.resize(k, n);
    w.g.resize(k, k);
    w.q.resize(n, n);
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
  for (;;) {
    const double rho = evaluate();
    if (!std::isfinite(rho)) throw Error("IK solve: constraint residual is not finite");
    if (result.solved || result.iterations >= o.max_iterations || n == 0) break;
    if (rho < best * (1.0 - 1e-3)) {
      best = rho;
      stall = 0;
    } else if (++stall >= o.stall_iterations) {
      break;
    }
    ++result.iterations;

    // ---- Objective: mass matrix and centre q̇_ref.
    for (int a = 0; a < na; ++a) {
      const CharacterModel& m = *w.models[a];
      double diag[kMaxActorDofs];
      diagonal_mass_matrix(w.kin[a], std::span<double>(diag, m.dof_count()));
      const bool refd = !w.ref[a].empty();
      for (int d = 0; d < m.dof_count(); ++d) {
        const int c = w.cols[a][d];
        if (c < 0) continue;
        w.mass[c] = diag[d] + (refd ? o.restitution : 0.0);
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
          if (!w.ref[a].empty()) w.mfull(c, c) += o.restitution;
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
      for (int c = 0; c < n; ++c)
        if (!w.fixed[c] && w.tangent_of[c] < 0) w.vars.push_back({c, -1, 1.0, 0.0});
      for (const Tangent& t : w.tangents) w.vars.push_back({t.c0, t.c1, t.u0, t.u1});
      const int mv = int(w.vars.size());
      w.xi_c.assign(mv, 0.0);
      w.isw.assign(mv, 0.0);
      // base = q̇0 + T ξ_c: the objective's unconstrained optimum within the active set.
      w.trial.assign(w.q0dot.begin(), w.q0dot.end());
      auto jt = [&](int r, const FreeVar& v) {
        const double* row = w.jac.data() + size_t(r) * n;
        return row[v.c0] * v.u0 + (v.c1 >= 0 ? row[v.c1] * v.u1 : 0.0);
      };
      if (o.mass_matrix == MassMatrixKind::kDiagonal) {
        for (int j = 0; j < mv; ++j) {
          const FreeVar& v = w.vars[j];
          double wj = v.u0 * v.u0 * w.mass[v.c0],
                 g = v.u0 * w.mass[v.c0] * (w.qref[v.c0] - w.q0dot[v.c0]);
          if (v.c1 >= 0) {
            wj += v.u1 * v.u1 * w.mass[v.c1];
            g += v.u1 * w.mass[v.c1] * (w.qref[v.c1] - w.q0dot[v.c1]);
          }
          w.xi_c[j] = g / wj;
          w.isw[j] = 1.0 / std::sqrt(wj);
          w.trial[v.c0] += v.u0 * w.xi_c[j];
          if (v.c1 >= 0) w.trial[v.c1] += v.u1 * w.xi_c[j];
        }
        for (int r = 0; r < k; ++r)
          for (int j = 0; j < mv; ++j) w.a(r, j) = jt(r, w.vars[j]) * w.isw[j];
      } else {
        // Full: H = T^T M T = L L^T, ξ = ξ_c + L^-T y, A = J T L^-T.
        auto tm = w.t.topLeftCorner(n, mv);
        tm.setZero();
        for (int j = 0; j < mv; ++j) {
          tm(w.vars[j].c0, j) = w.vars[j].u0;
          if (w.vars[j].c1 >= 0) tm(w.vars[j].c1, j) = w.vars[j].u1;
        }
        auto hm = w.h.topLeftCorner(mv, mv);
        hm.noalias() = tm.transpose() * w.mfull * tm;
        Eigen::VectorXd e(n);
        for (int c = 0; c < n; ++c) e(c) = w.qref[c] - w.q0dot[c];
        const Eigen::VectorXd gv = tm.transpose() * (w.mfull * e);
        double mn, mx;
        if (!cholesky(hm, mv, mn, mx))
          throw Error("IK solve: mass matrix is not positive definite");
        Eigen::VectorXd xc = gv;
        cholesky_solve(hm, mv, xc);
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
      for (int r = 0; r < k; ++r) {
        const double* row = w.jac.data() + size_t(r) * n;
        double s = 0.0;
        for (int c = 0; c < n; ++c) s += row[c] * w.trial[c];
        w.rhs(r) = -o.alpha * w.c[r] - s;
      }

      // ---- Prioritised minimum-norm solve of A y = rhs, level by level.
      auto y = w.y.head(mv);
      y.setZero();
      int rank = 0;
      for (size_t lv = 0; lv + 1 < w.level_start.size(); ++lv) {
        const int r0 = w.level_start[lv], kl = w.level_start[lv + 1] - r0;
        if (kl == 0 || mv == 0) continue;
        const auto al = w.a.block(r0, 0, kl, mv);
        auto res = w.res.head(kl);
        res.noalias() = w.rhs.segment(r0, kl) - al * y;
        auto pl = w.p.topLeftCorner(kl, mv);
        pl = al;
        if (rank > 0) {
          const auto qb = w.q.topLeftCorner(mv, rank);
          auto aq = w.aq.topLeftCorner(kl, rank);
          aq.noalias() = al * qb;
          pl.noalias() -= aq * qb.transpose();
        }
        auto gl = w.g.topLeftCorner(kl, kl);
        gl.noalias() = pl * pl.transpose();
        const double scale = gl.diagonal().maxCoeff();
        if (!(scale > 0.0)) continue;  // nothing this level can move
        Eigen::MatrixXd gsave = gl;    // small (kl × kl)
        double mn, mx;
        const bool ok = cholesky(gl, kl, mn, mx);
        const double ratio = ok ? mn / mx : 0.0;
        if (ratio < o.relax_ratio) {
          // Near-singular: damp this level only.
          const double lambda2 = o.damping * scale * (1.0 - ratio / o.relax_ratio);
          gl = gsave;
          gl.diagonal().array() += lambda2;
          cholesky(gl, kl, mn, mx);
          result.relaxed = true;
        }
        auto z = w.z.head(kl);
        z = res;
        cholesky_solve(gl, kl, z);
        y.noalias() += pl.transpose() * z;
        // Extend the orthonormal basis of the constrained directions (modified Gram-Schmidt).
        for (int i = 0; i < kl && rank < mv; ++i) {
          auto v = w.q.col(rank).head(mv);
          v = pl.row(i).transpose();
          for (int pass = 0; pass < 2; ++pass)
            for (int j = 0; j < rank; ++j) v -= w.q.col(j).head(mv).dot(v) * w.q.col(j).head(mv);
          const double nv = v.norm();
          if (nv > 1e-7 * std::sqrt(scale)) {
            v /= nv;
            ++rank;
          }
        }
      }

      // ---- q̇ = base + T (y scaled back), bounded per DOF.
      std::copy(w.trial.begin(), w.trial.end(), w.qdot.begin());
      for (int j = 0; j < mv; ++j) {
        const FreeVar& v = w.vars[j];
        double dx;
        if (o.mass_matrix == MassMatrixKind::kDiagonal) {
          dx = y(j) * w.isw[j];
        } else {
          // ξ − ξ_c = L^-T y: back substitution, done once for all j below.
          dx = 0.0;
        }
        w.qdot[v.c0] += v.u0 * dx;
        if (v.c1 >= 0) w.qdot[v.c1] += v.u1 * dx;
      }
      if (o.mass_matrix == MassMatrixKind::kFull) {
        Eigen::VectorXd x = y;
        const auto hm = w.h.topLeftCorner(mv, mv);
        for (int i = mv - 1; i >= 0; --i) {
          double s = x(i);
          for (int p = i + 1; p < mv; ++p) s -= hm(p, i) * x(p);
          x(i) = s / hm(i, i);
        }
        for (int j = 0; j < mv; ++j) {
          w.qdot[w.vars[j].c0] += w.vars[j].u0 * x(j);
          if (w.vars[j].c1 >= 0) w.qdot[w.vars[j].c1] += w.vars[j].u1 * x(j);
        }
      }
      double rot = 0.0, tra = 0.0;
      for (int c = 0; c < n; ++c) {
        const DofAxis& ax = w.kin[w.col_actor[c]].axis(w.col_dof[c]);
        (ax.translation ? tra : rot) = std::max(ax.translation ? tra : rot, std::fabs(w.qdot[c]));
      }
      double s = 1.0;
      if (rot > o.max_rotation_step) s = std::min(s, o.max_rotation_step / rot);
      if (tra > o.max_translation_step) s = std::min(s, o.max_translation_step / tra);
      if (s < 1.0)
        for (double& v : w.qdot) v *= s;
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
    result.max_step = std::max(result.max_step, [&] {
      double mx = 0.0;
      for (double v : w.qdot) mx = std::max(mx, std::fabs(v));
      return mx;
    }());

    // ---- Integrate (eq. 4.4) and stay inside the limits.
    for (int c = 0; c < n; ++c) w.dofs[w.col_actor[c]][w.col_dof[c]] += w.qdot[c];
    for (int a = 0; a < na; ++a) clamp_dofs(*w.models[a], w.dofs[a]);
  }

  for (int a = 0; a < na; ++a) dofs_to_pose(*w.models[a], w.dofs[a], actors[a].pose);
  result.active_limits = w.active;
  return result;
}

}  // namespace shaker::ik
