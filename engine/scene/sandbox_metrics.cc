#include "scene/sandbox_metrics.h"

#include <cmath>
#include <map>

#include "core/error.h"
#include "core/json_text.h"
#include "physics/event_log.h"

namespace shaker::scene {

namespace {

constexpr double kLandingWait = 1.0;
constexpr double kOwnThrow = 0.5;
constexpr double kOneImpact =
    0.25;  // s: a body's touches this close together are one hit  // s after a release its body's
           // touches are not hits  // s past the planned flight a throw's first touch is sought

bool is_part_of(const std::string& object, const std::string& actor) {
  return object.size() > actor.size() && object.compare(0, actor.size(), actor) == 0 &&
         object[actor.size()] == '.';
}

bool is_body(const SceneModel& scene, const std::string& name) {
  const Entity e = scene.find(name);
  return e != kNoEntity && scene.registry.has<RigidBodyComponent>(e);
}

// Where the thrown body first touched anything but its thrower after the release, else its
// closest approach to the target over the flight.
std::optional<double> throw_error(const SceneBodies& b, const motion::ReleasePlan& r,
                                  double release, const std::string& thrower) {
  const double until = release + r.flight_time + kLandingWait;
  for (const physics::ContactEvent& e : b.events) {
    if (e.phase != physics::ContactPhase::kBegin || e.t <= release || e.t > until) continue;
    const std::string& other = e.a == r.object ? e.b : e.b == r.object ? e.a : "";
    if (other.empty() || is_part_of(other, thrower)) continue;
    return 1000.0 * glm::length(e.contact.point - r.target);
  }
  for (const physics::BodyTrajectory& tr : b.trajectories) {
    if (tr.name != r.object) continue;
    std::optional<double> best;
    for (double t = release; t <= until; t += 1.0 / tr.fps) {
      const double d = 1000.0 * glm::length(tr.at(t).position - r.target);
      best = std::min(best.value_or(d), d);
    }
    return best;
  }
  return std::nullopt;
}

// Whether the actor let the body go within kOwnThrow before t: its own throw leaving the hand.
bool just_released(const SceneBodies& b, const std::string& body, const std::string& actor,
                   double t) {
  const physics::Grasp* by = nullptr;
  for (const physics::Connection& c : b.connections) {
    if (c.t > t || c.grasp.body != body) continue;
    if (c.kind == physics::ConnectionKind::kGrasp) by = &c.grasp;
    if (c.kind == physics::ConnectionKind::kRelease && by && by->actor == actor &&
        t - c.t <= kOwnThrow)
      return true;
  }
  return false;
}

// Whether the body itself came at kHitSpeed or more (a frame before the touch): a hand reaching
// a resting ball touches it, the ball does not hit the hand.
bool flying_at(const SceneBodies& b, const std::string& body, double t) {
  for (const physics::BodyTrajectory& tr : b.trajectories)
    if (tr.name == body) return glm::length(tr.at(t - 1.0 / tr.fps).velocity) >= kHitSpeed;
  return false;
}

double release_time(const script::PerformedAction& a) {
  for (const KeyTime& k : a.output.key_times)
    if (k.name == a.output.release->key_time) return k.seconds;
  return a.output.release->time;
}

}  // namespace

SandboxFigures sandbox_figures(const SceneModel& scene, const SceneState& state, int actor) {
  if (!state.bodies) throw Error("sandbox figures: the scene was not simulated");
  const SceneBodies& b = *state.bodies;
  const std::string name = scene.name_of(scene.scripts[size_t(actor)].actor);
  SandboxFigures f;
  std::map<std::string, double> last_hit;  // per body, its last touch counted toward a hit
  for (const physics::ContactEvent& e : b.events) {
    if (e.phase != physics::ContactPhase::kBegin) continue;
    const bool a_part = is_part_of(e.a, name), b_part = is_part_of(e.b, name);
    if (!a_part && !b_part) continue;
    ++f.contacts;
    const std::string& other = a_part ? e.b : e.a;
    if (!is_body(scene, other) || !flying_at(b, other, e.t) || just_released(b, other, name, e.t))
      continue;
    // One impact touches several bodyparts (head, neck, chest) within moments: one hit.
    const auto last = last_hit.find(other);
    if (last == last_hit.end() || e.t - last->second > kOneImpact) ++f.hits;
    last_hit[other] = e.t;
  }
  for (const physics::Connection& c : b.connections)
    if (c.kind == physics::ConnectionKind::kGrasp && c.grasp.actor == name) ++f.grasps;
  const ActorRun& run = state.actors[size_t(actor)];
  const std::vector<script::PerformedAction>& done = run.director.performance.actions;
  for (size_t i = 0; i < done.size(); ++i) {
    const std::optional<motion::ReleasePlan>& r = done[i].output.release;
    if (!r || r->object.empty()) continue;
    const std::string id = i < run.action_ids.size() ? run.action_ids[i] : "";
    f.throws.push_back({id, throw_error(b, *r, release_time(done[i]), name)});
  }
  return f;
}

std::string sandbox_json(const SandboxFigures& f) {
  std::string throws;
  for (const ThrowFigures& t : f.throws) {
    throws +=
        (throws.empty() ? "" : ", ") + std::string("{\"id\": ") + json_string(t.id) +
        ", \"target_error_mm\": " +
        (t.target_error_mm ? physics::event_number(*t.target_error_mm) : std::string("null")) + "}";
  }
  return "\"contacts\": " + std::to_string(f.contacts) +
         ", \"grasps\": " + std::to_string(f.grasps) + ", \"throws\": [" + throws +
         "], \"hits\": " + std::to_string(f.hits);
}

}  // namespace shaker::scene
