#include "scene/loop_events.h"

#include <algorithm>

#include "core/json_text.h"
#include "physics/event_log.h"
#include "scene/scene_connections.h"

namespace shaker::scene {

namespace {

std::string vec3(const Vec3& v) {
  return "[" + physics::event_number(v.x) + ", " + physics::event_number(v.y) + ", " +
         physics::event_number(v.z) + "]";
}

std::string key(const char* name, const std::string& json) {
  return ", " + json_string(name) + ": " + json;
}

// One action of a fired trigger as the log writes it: its kind and what it names.
std::string action_object(const TriggerAction& a) {
  std::string o = "{\"kind\": " + json_string(trigger_action_kind_name(a.kind));
  switch (a.kind) {
    case TriggerActionKind::kStartAction:
      o += key("actor", json_string(a.actor)) + key("action", json_string(a.start_id)) +
           key("model", json_string(a.start.action.motion_model)) +
           key("mode", json_string(start_mode_name(a.mode)));
      break;
    case TriggerActionKind::kSetParameter:
      o += key("actor", json_string(a.actor)) + key("action", json_string(a.action)) +
           key("parameter", json_string(a.parameter)) + key("value", json_string(a.value));
      break;
    case TriggerActionKind::kGrasp:
      o += key("actor", json_string(a.actor)) + key("hand", json_string(a.hand)) +
           key("body", json_string(a.body));
      break;
    case TriggerActionKind::kRelease:
      o += key("actor", json_string(a.actor)) + key("hand", json_string(a.hand));
      break;
    case TriggerActionKind::kSetVelocity:
      o += key("body", json_string(a.body)) + key("velocity", vec3(a.velocity)) +
           key("angular-velocity", vec3(a.angular_velocity));
      break;
    case TriggerActionKind::kApplyImpulse:
      o += key("body", json_string(a.body)) + key("impulse", vec3(a.impulse));
      if (a.point) o += key("point", vec3(*a.point));
      break;
    case TriggerActionKind::kMoveProp: {
      std::string path;
      for (const Vec3& p : a.path) path += (path.empty() ? "" : ", ") + vec3(p);
      o += key("body", json_string(a.body)) + key("path", "[" + path + "]") +
           (a.duration ? key("duration", physics::event_number(*a.duration))
                       : key("speed", physics::event_number(a.speed)));
      break;
    }
  }
  return o + "}";
}

// A line of the log and where it sorts: by time, then by `rank` (the order causes come in).
struct Line {
  double t = 0.0;
  int rank = 0;
  std::string text;
};
enum Rank { kConnection, kContact, kFailure, kTrigger, kResynthesis };

}  // namespace

std::string trigger_line(const FiredRecord& fired) {
  std::string actions;
  for (const TriggerAction& a : fired.actions)
    actions += (actions.empty() ? "" : ", ") + action_object(a);
  return "{\"t\": " + physics::event_number(fired.t) + ", \"type\": \"trigger\"" +
         key("name", json_string(fired.name)) + ", \"actions\": [" + actions + "]}";
}

std::string resynthesis_line(const ResynthesisRecord& r) {
  return "{\"t\": " + physics::event_number(r.t) + ", \"type\": \"resynthesis\"" +
         key("actor", json_string(r.actor)) + key("from", physics::event_number(r.from)) + "}";
}

std::string failure_line(const FailureRecord& f, const std::string& actor) {
  return "{\"t\": " + physics::event_number(f.t) + ", \"type\": \"action-failed\"" +
         key("actor", json_string(actor)) + key("action", json_string(f.action)) +
         key("message", json_string(f.message)) + "}";
}

std::string events_jsonl(const SceneModel& scene, const SceneBodies& bodies) {
  std::vector<Line> lines;
  for (const physics::Connection& c : bodies.connections)
    lines.push_back({c.t, kConnection, connection_line(c, bodies.connections)});
  for (const physics::ContactEvent& e : bodies.events)
    lines.push_back({e.t, kContact, physics::event_line(e) + "\n"});
  for (const FailureRecord& f : bodies.failures)
    lines.push_back({f.t, kFailure,
                     failure_line(f, scene.name_of(scene.scripts[size_t(f.actor)].actor)) + "\n"});
  for (const FiredRecord& f : bodies.fired)
    lines.push_back({f.t, kTrigger, trigger_line(f) + "\n"});
  for (const ResynthesisRecord& r : bodies.resyntheses)
    lines.push_back({r.t, kResynthesis, resynthesis_line(r) + "\n"});
  std::stable_sort(lines.begin(), lines.end(), [](const Line& a, const Line& b) {
    return a.t != b.t ? a.t < b.t : a.rank < b.rank;
  });
  std::string out;
  for (const Line& l : lines) out += l.text;
  return out;
}

}  // namespace shaker::scene
