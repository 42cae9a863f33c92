// One forward-kinematics pass of an actor in its native DOFs, with everything the IK
// Jacobians need (thesis 4.3.6.1): world frames, and for every DOF the world axis about which it
// turns and the point it turns about, so that a body point x moves by axis × (x − origin) per unit
// of the DOF (translation DOFs move every point by their axis). Subtree mass moments give the
// centre-of-mass Jacobian and the mass matrix (4.3.6.3) from the same pass.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "core/math.h"
#include "skeleton/character_model.h"

namespace shaker::ik {

inline constexpr int kMaxActorDofs = 6 * kMaxBodyparts;

struct DofAxis {
  Vec3 axis{0.0};    // world angular velocity (or linear velocity) per unit DOF velocity
  Vec3 origin{0.0};  // world point the rotation is about (unused for translations)
  bool translation = false;
};

// Second moments of a bodypart's subtree (itself and every descendant), about the world origin.
struct SubtreeMoments {
  double mass = 0.0;
  Vec3 first{0.0};   // sum of m * centre of mass
  Mat3 second{0.0};  // integral of rho x x^T
};

// The left Jacobian of the exponential map: R = exp(v), dR R^T = [J_l(v) dv]x.
Mat3 exp_map_left_jacobian(const Vec3& v);

class Kinematics {
 public:
  explicit Kinematics(const CharacterModel& model);

  // FK at `dofs` (the character's native DOF vector, skeleton/dofs.h layout). Subtree moments
  // are computed only when asked for (centre-of-mass constraints, mass matrix, pose distance).
  void update(std::span<const double> dofs, bool moments);
  // The subtree moments of the last update, when it was made without them.
  void update_moments();

  const CharacterModel& model() const { return *model_; }
  const Pose& pose() const { return pose_; }
  double dof(int i) const { return dofs_[i]; }
  const Transform& world(int bodypart) const { return world_[bodypart]; }
  const DofAxis& axis(int dof) const { return axes_[dof]; }
  // Valid after update(..., true).
  const SubtreeMoments& subtree(int bodypart) const { return subtree_[bodypart]; }
  Vec3 centre_of_mass() const { return subtree_[0].first / subtree_[0].mass; }

  Vec3 point(int bodypart, const Vec3& local) const { return world_[bodypart].apply(local); }

 private:
  const CharacterModel* model_;
  Pose pose_;
  std::array<Transform, kMaxBodyparts> world_;
  std::array<SubtreeMoments, kMaxBodyparts> subtree_;
  std::array<Mat3, kMaxBodyparts> tensor_;  // mass tensor about the joint centre (eq. 4.16)
  std::vector<DofAxis> axes_;
  std::vector<double> dofs_;
  // Per bodypart, its joint's DOF axes in the parent's frame (as the last update computed
  // them with its local rotation, pose_.rotations): a joint whose DOFs have the same bits as
  // at the last update reuses them, so only the joints an IK solve moves pay for their trig.
  std::array<std::array<Vec3, 3>, kMaxBodyparts> local_axes_;
  bool warm_ = false;
};

}  // namespace shaker::ik
