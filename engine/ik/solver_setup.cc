// The set-up stages of an IK solve (ik/solver_stages.h): state columns and constraint rows.
#include <algorithm>
#include <cstring>
#include <string>

#include "core/error.h"
#include "ik/joint_limits.h"
#include "ik/solver_stages.h"
#include "skeleton/dofs.h"

namespace shaker::ik {

void check_actors(std::span<const IkActor> actors, SolverWorkspace& w) {
  const int na = int(actors.size());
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
}

namespace {

// A reference that is the start pose itself (the constraint engine's frames start from their
// reference) has the same DOFs: bit for bit the same pose, converted once.
bool same_bytes(const CharacterModel& m, const Pose& a, const Pose& b) {
  return std::memcmp(&a.root, &b.root, sizeof(Vec3)) == 0 &&
         std::memcmp(a.rotations.data(), b.rotations.data(),
                     sizeof(Quat) * size_t(m.bodypart_count())) == 0;
}

}  // namespace

void set_up_columns(std::span<const IkActor> actors, SolverWorkspace& w, SolveState& s) {
  const int na = int(actors.size());
  s.actors = na;
  // The kinematics are kept while the actors' models stay the same.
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
  w.settled.resize(na);
  w.col_ptr.resize(na);
  w.col_actor.clear();
  w.col_dof.clear();
  for (int a = 0; a < na; ++a) {
    const CharacterModel& m = *w.models[a];
    w.kin_ptr[a] = &w.kin[a];
    w.dofs[a].resize(m.dof_count());
    pose_to_dofs(m, actors[a].pose, w.dofs[a]);
    if (const Pose* ref = actors[a].reference) {
      w.ref[a].resize(m.dof_count());
      if (same_bytes(m, *ref, actors[a].pose))
        std::copy(w.dofs[a].begin(), w.dofs[a].end(), w.ref[a].begin());
      else
        pose_to_dofs(m, *ref, w.ref[a]);
    } else {
      w.ref[a].clear();
    }
    clamp_dofs(m, w.dofs[a]);
    w.cols[a].assign(m.dof_count(), -1);
    for (int d = 0; d < m.dof_count(); ++d) {
      if (!actors[a].live.empty() && !actors[a].live[d]) continue;
      w.cols[a][d] = int(w.col_actor.size());
      w.col_actor.push_back(a);
      w.col_dof.push_back(d);
    }
    w.settled[a].assign(size_t(m.bodypart_count()), kHeld);
    for (int b = 0; b < m.bodypart_count(); ++b) {
      const int first = m.first_dof(b), count = dof_count(m.bodypart(b).joint.type);
      for (int d = first; d < first + count; ++d)
        if (w.cols[a][d] >= 0) w.settled[a][b] = kLive;
    }
    w.col_ptr[a] = w.cols[a].data();
  }
  s.columns = int(w.col_actor.size());
  s.any_reference = false;
  for (int a = 0; a < na; ++a) s.any_reference |= !w.ref[a].empty();
}

namespace {

// Priority order, each constraint's first row and the level boundaries (the last one the row
// count).
void order_rows(std::span<const ConstraintPtr> constraints, SolverWorkspace& w, SolveState& s) {
  const int nc = s.constraints;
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
  s.rows = k;
  s.top_rows = w.level_start.size() > 1 ? w.level_start[1] : k;
  s.goal_row = w.level_start.size() > 2 ? w.level_start[1] : k;
}

}  // namespace

void set_up_rows(std::span<const ConstraintPtr> constraints, const SolverOptions& o,
                 SolverWorkspace& w, SolveState& s) {
  const int nc = int(constraints.size()), n = s.columns;
  s.constraints = nc;
  // Subtree moments for the constraints that read them at every evaluation; the mass matrix
  // needs them only when another sub-problem follows.
  s.moments = false;
  w.order.resize(nc);
  for (int i = 0; i < nc; ++i) {
    if (!constraints[i]) throw Error("IK solve: constraint " + std::to_string(i) + " is null");
    constraints[i]->validate(w.models);
    s.moments |= constraints[i]->needs_moments();
    w.order[i] = i;
  }
  order_rows(constraints, w, s);
  const int k = s.rows;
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
  w.rownz.assign(k, 0);
  w.row_span.assign(k, {0, 0});  // J is all +0
  w.tangent_of.assign(n, -1);
  w.sub.reserve(k, n);
  w.levels.reserve(k, n, int(w.level_start.size()));
  w.y.resize(n);
  w.y_top.resize(n);
  if (o.mass_matrix == MassMatrixKind::kFull && w.mfull.rows() != n) w.mfull.resize(n, n);
}

void write_poses(std::span<IkActor> actors, const SolverWorkspace& w) {
  for (int a = 0; a < int(actors.size()); ++a)
    dofs_to_pose(*w.models[a], w.dofs[a], actors[a].pose);
}

}  // namespace shaker::ik
