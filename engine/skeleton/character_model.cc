#include "skeleton/character_model.h"

#include <cmath>
#include <set>

#include "core/error.h"

namespace shaker {

namespace {

[[noreturn]] void fail(const std::string& cls, const std::string& what) {
  throw Error("character model " + describe_token(cls) + ": " + what);
}

}  // namespace

CharacterModel::CharacterModel(std::string class_name, std::vector<Bodypart> bodyparts,
                               std::vector<std::string> group_names, std::vector<Handle> handles)
    : class_name_(std::move(class_name)),
      bodyparts_(std::move(bodyparts)),
      group_names_(std::move(group_names)),
      handles_(std::move(handles)) {
  const int n = int(bodyparts_.size());
  if (n == 0) fail(class_name_, "has no bodyparts");
  if (n > kMaxBodyparts)
    fail(class_name_, "has more than " + std::to_string(kMaxBodyparts) + " bodyparts");
  if (group_names_.empty() || int(group_names_.size()) > kMaxGroups)
    fail(class_name_, "needs 1 to " + std::to_string(kMaxGroups) + " bodypart-groups");
  std::set<std::string> names;
  for (int i = 0; i < n; ++i) {
    const Bodypart& b = bodyparts_[i];
    if (!names.insert(b.name).second)
      fail(class_name_, "duplicate bodypart " + describe_token(b.name));
    if (i == 0) {
      if (b.parent != -1 || b.joint.type != JointType::kRigidBody)
        fail(class_name_, "the first bodypart must be the root with a rigid6 joint");
    } else if (b.parent < 0 || b.parent >= i) {
      fail(class_name_, "bodypart " + describe_token(b.name) + " must come after its parent");
    } else if (b.joint.type == JointType::kRigidBody) {
      fail(class_name_, "only the root may have a rigid6 joint (" + describe_token(b.name) + ")");
    }
    if (b.group < 0 || b.group >= int(group_names_.size()))
      fail(class_name_, "bodypart " + describe_token(b.name) + " has no valid group");
    if (!(b.mass > 0.0) || !std::isfinite(b.mass))
      fail(class_name_, "bodypart " + describe_token(b.name) + " needs a positive mass");
    if (b.mirror < 0 || b.mirror >= n)
      fail(class_name_, "bodypart " + describe_token(b.name) + " has no valid mirror");
    for (const Range& r : b.joint.limits) {
      if (!(r.min <= r.max))
        fail(class_name_, "bodypart " + describe_token(b.name) + " has a limit with min > max");
    }
    if ((b.joint.type == JointType::kPivot || b.joint.type == JointType::kElbow) &&
        b.joint.axes[0] == b.joint.axes[1])
      fail(class_name_, "bodypart " + describe_token(b.name) + " has a pivot with two equal axes");
  }
  for (int i = 0; i < n; ++i) {
    if (bodyparts_[bodyparts_[i].mirror].mirror != i)
      fail(class_name_, "mirror map is not symmetric at " + describe_token(bodyparts_[i].name));
  }
  group_members_.resize(group_names_.size());
  for (int i = 0; i < n; ++i) group_members_[bodyparts_[i].group].push_back(i);
  parent_group_.assign(group_names_.size(), -1);
  for (size_t g = 0; g < group_names_.size(); ++g) {
    if (group_members_[g].empty())
      fail(class_name_, "group " + describe_token(group_names_[g]) + " is empty");
    const int first = group_members_[g][0];
    const int p = bodyparts_[first].parent;
    parent_group_[g] = p < 0 ? -1 : bodyparts_[p].group;
    all_groups_ |= group_bit(int(g));
  }
  first_dof_.resize(n);
  for (int i = 0; i < n; ++i) {
    first_dof_[i] = dof_count_;
    dof_count_ += shaker::dof_count(bodyparts_[i].joint.type);
    total_mass_ += bodyparts_[i].mass;
  }
  std::set<std::string> hnames;
  for (const Handle& h : handles_) {
    if (!hnames.insert(h.name).second)
      fail(class_name_, "duplicate handle " + describe_token(h.name));
    if (h.bodypart < 0 || h.bodypart >= n)
      fail(class_name_, "handle " + describe_token(h.name) + " has no bodypart");
  }
}

int CharacterModel::find_bodypart(std::string_view name) const {
  for (int i = 0; i < bodypart_count(); ++i) {
    if (bodyparts_[i].name == name) return i;
  }
  return -1;
}

int CharacterModel::bodypart_index(std::string_view name) const {
  const int i = find_bodypart(name);
  if (i < 0)
    throw Error("unknown bodypart " + describe_token(name) + did_you_mean(name, bodypart_names()));
  return i;
}

std::vector<std::string> CharacterModel::bodypart_names() const {
  std::vector<std::string> v;
  for (const auto& b : bodyparts_) v.push_back(b.name);
  return v;
}

int CharacterModel::find_group(std::string_view name) const {
  for (int g = 0; g < group_count(); ++g) {
    if (group_names_[g] == name) return g;
  }
  return -1;
}

int CharacterModel::group_index(std::string_view name) const {
  const int g = find_group(name);
  if (g < 0)
    throw Error("unknown bodypart-group " + describe_token(name) +
                did_you_mean(name, group_names_));
  return g;
}

int CharacterModel::find_handle(std::string_view name) const {
  for (size_t i = 0; i < handles_.size(); ++i) {
    if (handles_[i].name == name) return int(i);
  }
  return -1;
}

const Handle& CharacterModel::handle(std::string_view name) const {
  const int i = find_handle(name);
  if (i < 0) {
    std::vector<std::string> names;
    for (const auto& h : handles_) names.push_back(h.name);
    throw Error("unknown handle " + describe_token(name) + did_you_mean(name, names));
  }
  return handles_[i];
}

Pose CharacterModel::rest_pose() const {
  Pose p;
  p.root = bodyparts_[0].offset;
  return p;
}

}  // namespace shaker
