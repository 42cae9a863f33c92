// Helpers shared by the ik tests: random poses inside the limits, numeric Jacobians.
#pragma once

#include <random>
#include <vector>

#include "ik/constraint.h"
#include "ik/kinematics.h"
#include "skeleton/character_model.h"

namespace shaker::ik::testing {

// Native DOFs of a random pose within every joint's limits (the root near its rest height).
inline std::vector<double> random_dofs(const CharacterModel& m, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> d(m.dof_count(), 0.0);
  for (int b = 0; b < m.bodypart_count(); ++b) {
    const Joint& j = m.bodypart(b).joint;
    double* p = d.data() + m.first_dof(b);
    if (j.type == JointType::kRigidBody) {
      p[0] = 0.1 * u(rng);
      p[1] = 1.0 + 0.1 * u(rng);
      p[2] = 0.1 * u(rng);
      for (int i = 3; i < 6; ++i) p[i] = 0.5 * scale * u(rng);
      continue;
    }
    for (int i = 0; i < dof_count(j.type); ++i) {
      const Range& r = j.limits[i];
      p[i] = 0.5 * (r.min + r.max) + 0.5 * scale * (r.max - r.min) * 0.5 * u(rng);
    }
    joint_clamp(j, std::span<double>(p, dof_count(j.type)));
  }
  return d;
}

// Evaluates one constraint of a single-actor solve with every DOF live.
struct SingleActor {
  const CharacterModel& model;
  Kinematics kin;
  std::vector<int> cols;
  const Kinematics* kp[1];
  const int* cp[1];
  explicit SingleActor(const CharacterModel& m) : model(m), kin(m), cols(m.dof_count()) {
    for (int i = 0; i < m.dof_count(); ++i) cols[i] = i;
    kp[0] = &kin;
    cp[0] = cols.data();
  }
  EvalContext ctx(double t = 0.0) const { return {kp, cp, t}; }
  void eval(const Constraint& c, const std::vector<double>& dofs, std::vector<double>& val,
            std::vector<double>* jac) {
    kin.update(dofs, true);
    val.assign(c.rows(), 0.0);
    std::vector<double> dummy;
    std::vector<double>& j = jac ? *jac : dummy;
    j.assign(size_t(c.rows()) * model.dof_count(), 0.0);
    c.evaluate(ctx(), val, JacobianRows{j.data(), model.dof_count()});
  }
};

}  // namespace shaker::ik::testing
