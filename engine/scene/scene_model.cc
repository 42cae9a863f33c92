#include "scene/scene_model.h"

namespace shaker::scene {

Entity SceneModel::find(std::string_view name) const {
  if (registry.destroyed() != index_destroyed_ || registry.count<Named>() < names_indexed_) {
    name_index_.clear();
    names_indexed_ = 0;
    index_destroyed_ = registry.destroyed();
  }
  // The last entity of a name wins, as a scan in order would find it.
  registry.each_from<Named>(
      names_indexed_, [&](Entity e, const Named& n) { name_index_.insert_or_assign(n.name, e); });
  names_indexed_ = registry.count<Named>();
  const auto it = name_index_.find(std::string(name));
  return it == name_index_.end() ? kNoEntity : it->second;
}

std::vector<std::string> SceneModel::names() const {
  std::vector<std::string> out;
  registry.each<Named>([&](Entity, const Named& n) { out.push_back(n.name); });
  return out;
}

}  // namespace shaker::scene
