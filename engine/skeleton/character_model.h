// A generic character model (thesis 4.1.1): a transformation hierarchy of bodyparts, each with a
// joint, a fixed offset from its parent, a solid shape and a mass; bodypart-groups, a lateral
// mirror map and named handles. Immutable once built: the constructor validates everything.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "skeleton/joint.h"
#include "skeleton/pose.h"
#include "skeleton/shape.h"

namespace shaker {

struct Bodypart {
  std::string name;
  int parent = -1;  // index of the parent bodypart; -1 for the root
  int group = 0;    // index of its bodypart-group
  Joint joint;
  Vec3 offset{0.0};  // joint centre in the parent's frame at rest (root: world position)
  double mass = 0.0;
  Shape shape;
  int mirror = 0;  // index of the lateral counterpart (itself on the mid-line)
};

// A point fixed in a bodypart's frame, e.g. "R_Hand.palm" (thesis 4.1.1.2, IK handles).
struct Handle {
  std::string name;
  int bodypart = 0;
  Vec3 point{0.0};
};

class CharacterModel {
 public:
  // Validates: a single root first with a rigid6 joint, parents before children, unique names,
  // groups in range and at most kMaxGroups, at most kMaxBodyparts, positive masses, an
  // involutive mirror map, limits with min <= max. Throws shaker::Error otherwise.
  CharacterModel(std::string class_name, std::vector<Bodypart> bodyparts,
                 std::vector<std::string> group_names, std::vector<Handle> handles);

  const std::string& class_name() const { return class_name_; }
  int bodypart_count() const { return int(bodyparts_.size()); }
  const Bodypart& bodypart(int i) const { return bodyparts_[i]; }
  const std::vector<Bodypart>& bodyparts() const { return bodyparts_; }
  // -1 when absent.
  int find_bodypart(std::string_view name) const;
  // Throws "unknown bodypart 'X', did you mean 'Y'?" when absent.
  int bodypart_index(std::string_view name) const;
  std::vector<std::string> bodypart_names() const;

  int group_count() const { return int(group_names_.size()); }
  const std::string& group_name(int g) const { return group_names_[g]; }
  const std::vector<std::string>& group_names() const { return group_names_; }
  int find_group(std::string_view name) const;
  int group_index(std::string_view name) const;
  GroupSet all_groups() const { return all_groups_; }
  // Bodyparts of group g, in hierarchy order.
  const std::vector<int>& group_members(int g) const { return group_members_[g]; }
  // The group holding the parent of the group's first bodypart (-1 for the root's group).
  int parent_group(int g) const { return parent_group_[g]; }

  const std::vector<Handle>& handles() const { return handles_; }
  int find_handle(std::string_view name) const;
  const Handle& handle(std::string_view name) const;

  // Total number of native DOFs (root's 6 included) and the first DOF of each bodypart.
  int dof_count() const { return dof_count_; }
  int first_dof(int bodypart) const { return first_dof_[bodypart]; }

  double total_mass() const { return total_mass_; }
  // Every joint at identity, the root at its rest offset.
  Pose rest_pose() const;

 private:
  std::string class_name_;
  std::vector<Bodypart> bodyparts_;
  std::vector<std::string> group_names_;
  std::vector<Handle> handles_;
  std::vector<std::vector<int>> group_members_;
  std::vector<int> parent_group_;
  std::vector<int> first_dof_;
  GroupSet all_groups_ = 0;
  int dof_count_ = 0;
  double total_mass_ = 0.0;
};

}  // namespace shaker
