#include "scene/scene_model.h"

namespace shaker::scene {

Entity SceneModel::find(std::string_view name) const {
  Entity found = kNoEntity;
  registry.each<Named>([&](Entity e, const Named& n) {
    if (n.name == name) found = e;
  });
  return found;
}

std::vector<std::string> SceneModel::names() const {
  std::vector<std::string> out;
  registry.each<Named>([&](Entity, const Named& n) { out.push_back(n.name); });
  return out;
}

}  // namespace shaker::scene
