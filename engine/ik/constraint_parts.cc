#include "ik/constraint_parts.h"

#include <algorithm>

namespace shaker::ik {

void split_parts(std::span<const TimedConstraint> constraints, std::span<const char> chosen,
                 std::vector<ConstraintPart>& parts) {
  parts.clear();
  std::vector<int> part_of(constraints.size(), -1);
  for (size_t i = 0; i < constraints.size(); ++i) {
    if (!chosen[i]) continue;
    int into = -1;
    for (int p = 0; p < int(parts.size()); ++p) {
      if (!(parts[size_t(p)].groups & constraints[i].groups)) continue;
      if (into < 0) {
        into = p;
        continue;
      }
      // Constraint i joins two parts: the later one's members move into the earlier.
      for (size_t j = 0; j < i; ++j)
        if (part_of[j] == p) part_of[j] = into;
      parts[size_t(into)].groups |= parts[size_t(p)].groups;
      parts[size_t(p)].groups = kNoGroups;
    }
    if (into < 0) {
      into = int(parts.size());
      parts.emplace_back();
    }
    part_of[i] = into;
    parts[size_t(into)].groups |= constraints[i].groups;
  }
  for (size_t i = 0; i < constraints.size(); ++i) {
    if (part_of[i] >= 0) parts[size_t(part_of[i])].constraints.push_back(constraints[i].constraint);
  }
  std::erase_if(parts, [](const ConstraintPart& p) { return p.constraints.empty(); });
}

}  // namespace shaker::ik
