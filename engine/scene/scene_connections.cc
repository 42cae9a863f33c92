#include "scene/scene_connections.h"

#include <algorithm>
#include <map>

#include "core/error.h"
#include "core/json_text.h"
#include "physics/event_log.h"
#include "skeleton/character_model.h"

namespace shaker::scene {

namespace {

// The animation time of the key-time `name` of a placed action.
double key_seconds(const script::PerformedAction& a, const std::string& name) {
  for (const KeyTime& k : a.output.key_times)
    if (k.name == name) return k.seconds;
  throw Error("action '" + a.action.motion_model + "' has no key-time '" + name + "'");
}

// The grasp of `object` by the handle `hand` ("R_Hand.palm") of actor `actor`: the body sits at
// the handle, in the hand's frame.
physics::Connection grasp_at(const SceneModel& scene, int actor, const std::string& object,
                             const std::string& hand, double t) {
  const Entity e = scene.scripts[size_t(actor)].actor;
  const CharacterModel& m = *scene.registry.get<ActorComponent>(e).character;
  const Handle& h = m.handle(hand);
  physics::Connection c;
  c.t = t;
  c.kind = physics::ConnectionKind::kGrasp;
  c.grasp = {object, scene.name_of(e), m.bodypart(h.bodypart).name,
             Transform{h.point, Quat(1.0, 0.0, 0.0, 0.0)}};
  return c;
}

void add_action(const SceneModel& scene, int actor, const script::PerformedAction& a,
                std::vector<physics::Connection>& out) {
  if (a.output.release && !a.output.release->object.empty()) {
    const motion::ReleasePlan& r = *a.output.release;
    out.push_back(grasp_at(scene, actor, r.object, r.hand, a.interval.start));
    physics::Connection let_go;
    let_go.t = key_seconds(a, r.key_time);
    let_go.kind = physics::ConnectionKind::kRelease;
    let_go.grasp.body = r.object;
    out.push_back(let_go);
  }
  if (a.output.grasp && !a.output.grasp->object.empty()) {
    const motion::GraspPlan& g = *a.output.grasp;
    out.push_back(grasp_at(scene, actor, g.object, g.hand, key_seconds(a, g.key_time)));
  }
}

// A throw after a catch of the same body by the same hand holds it already: its grasp at the
// throw's start is not made again (the world refuses a grasp of a held body).
std::vector<physics::Connection> without_regrasps(const std::vector<physics::Connection>& in) {
  std::vector<physics::Connection> out;
  std::map<std::string, const physics::Grasp*> held;
  for (const physics::Connection& c : in) {
    if (c.kind == physics::ConnectionKind::kRelease) {
      held.erase(c.grasp.body);
    } else {
      const auto it = held.find(c.grasp.body);
      if (it != held.end() && it->second->actor == c.grasp.actor &&
          it->second->bodypart == c.grasp.bodypart)
        continue;
      held[c.grasp.body] = &c.grasp;
    }
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::string connection_line(const physics::Connection& c,
                            const std::vector<physics::Connection>& all) {
  const bool grasp = c.kind == physics::ConnectionKind::kGrasp;
  // A release names the holder: the grasp of the same body before it.
  const physics::Grasp* by = &c.grasp;
  if (!grasp) {
    for (const physics::Connection& g : all) {
      if (&g == &c) break;  // a hand-over's grasp at the same time comes after its release
      if (g.kind == physics::ConnectionKind::kGrasp && g.grasp.body == c.grasp.body && g.t <= c.t)
        by = &g.grasp;
    }
  }
  return "{\"t\": " + physics::event_number(c.t) +
         ", \"type\": " + json_string(grasp ? "grasp" : "release") +
         ", \"body\": " + json_string(c.grasp.body) + ", \"actor\": " + json_string(by->actor) +
         ", \"bodypart\": " + json_string(by->bodypart) + "}\n";
}

std::vector<physics::Connection> planned_connections(const SceneModel& scene,
                                                     const SceneState& state) {
  std::vector<physics::Connection> out;
  for (size_t s = 0; s < state.actors.size(); ++s) {
    for (const script::PerformedAction* a :
         script::all_actions(state.actors[s].director.performance))
      add_action(scene, int(s), *a, out);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const physics::Connection& a, const physics::Connection& b) {
                     if (a.t != b.t) return a.t < b.t;
                     return a.kind == physics::ConnectionKind::kRelease && b.kind != a.kind;
                   });
  return without_regrasps(out);
}

std::optional<double> last_landing(const SceneState& state) {
  std::optional<double> end;
  for (const ActorRun& run : state.actors) {
    for (const script::PerformedAction* a : script::all_actions(run.director.performance)) {
      if (!a->output.release) continue;
      const double land =
          key_seconds(*a, a->output.release->key_time) + a->output.release->flight_time;
      end = std::max(end.value_or(land), land);
    }
  }
  return end;
}

}  // namespace shaker::scene
