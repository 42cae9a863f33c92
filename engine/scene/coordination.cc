#include "scene/coordination.h"

#include <algorithm>

namespace shaker::scene {

namespace {

struct Node {
  int script = 0, action = 0;
};

std::string node_name(const SceneModel& scene, Node n) {
  const ActorScript& s = scene.scripts[size_t(n.script)];
  return scene.name_of(s.actor) + "." + s.actions[size_t(n.action)].id;
}

// Depth-first over the waits: an action depends on its predecessor and on its after's action.
class CycleSearch {
 public:
  explicit CycleSearch(const SceneModel& scene) : scene_(scene) {
    for (const ActorScript& s : scene.scripts) colour_.emplace_back(s.actions.size(), 0);
  }
  void visit(Node n) {
    char& c = colour_[size_t(n.script)][size_t(n.action)];
    if (c == 2) return;
    if (c == 1) fail(n);
    c = 1;
    path_.push_back(n);
    const SceneAction& a = scene_.scripts[size_t(n.script)].actions[size_t(n.action)];
    if (a.after) visit({a.after->actor_script, a.after->action_index});
    if (n.action > 0) visit({n.script, n.action - 1});
    path_.pop_back();
    c = 2;
  }

 private:
  [[noreturn]] void fail(Node back) const {
    std::string waits;
    size_t from = 0;
    while (path_[from].script != back.script || path_[from].action != back.action) ++from;
    for (size_t i = from; i < path_.size(); ++i) {
      const Node n = path_[i];
      const SceneAction& a = scene_.scripts[size_t(n.script)].actions[size_t(n.action)];
      const Node next = i + 1 < path_.size() ? path_[i + 1] : back;
      const bool by_after =
          a.after && a.after->actor_script == next.script && a.after->action_index == next.action;
      waits += (waits.empty() ? "" : ", ") + node_name(scene_, n) +
               (by_after ? " after " : " follows ") + node_name(scene_, next);
    }
    const SceneAction& first = scene_.scripts[size_t(back.script)].actions[size_t(back.action)];
    throw Error(first.after ? first.after->where : first.where,
                "the actions wait for each other in a cycle: " + waits);
  }

  const SceneModel& scene_;
  std::vector<std::vector<char>> colour_;
  std::vector<Node> path_;
};

}  // namespace

void check_no_cycle(const SceneModel& scene) {
  CycleSearch search(scene);
  for (size_t s = 0; s < scene.scripts.size(); ++s)
    for (size_t a = 0; a < scene.scripts[s].actions.size(); ++a) search.visit({int(s), int(a)});
}

std::vector<int> referenced_actors(const SceneModel& scene, int s) {
  std::vector<int> out;
  for (const script::ScriptAction& a : scene.scripts[size_t(s)].script.actions) {
    for (const motion::ParameterSetting& p : a.action.settings) {
      if (p.value.target.kind != motion::TargetRef::Kind::kActorHandle) continue;
      const Entity e = scene.find(p.value.target.entity);
      if (e == kNoEntity || !scene.registry.has<ActorComponent>(e)) continue;
      const int other = scene.registry.get<ActorComponent>(e).script;
      if (other != s && std::find(out.begin(), out.end(), other) == out.end()) out.push_back(other);
    }
  }
  return out;
}

std::vector<int> actor_order(const SceneModel& scene) {
  const int n = int(scene.scripts.size());
  std::vector<std::vector<int>> needs(static_cast<size_t>(n));
  for (int s = 0; s < n; ++s) {
    needs[size_t(s)] = referenced_actors(scene, s);
    for (const SceneAction& a : scene.scripts[size_t(s)].actions)
      if (a.after) needs[size_t(s)].push_back(a.after->actor_script);
  }
  std::vector<int> order;
  std::vector<char> done(size_t(n), 0);
  while (int(order.size()) < n) {
    int pick = -1;
    for (int s = 0; s < n && pick < 0; ++s) {
      if (done[size_t(s)]) continue;
      bool ready = true;
      for (const int d : needs[size_t(s)]) ready = ready && done[size_t(d)];
      if (ready) pick = s;
    }
    for (int s = 0; s < n && pick < 0; ++s)  // a loop of references: the file's order
      if (!done[size_t(s)]) pick = s;
    done[size_t(pick)] = 1;
    order.push_back(pick);
  }
  return order;
}

}  // namespace shaker::scene
