#include "scene/scene_triggers_file.h"

#include "scene/after.h"
#include "scene/scene_script_file.h"
#include "script/script_edits.h"

namespace shaker::scene {

namespace {

constexpr const char* kTriggerKeys[] = {"name", "max-count", "when", "do"};
constexpr const char* kGroupKeys[] = {"condition"};
constexpr int kMaxCount = 1000000;

struct EdgeName {
  const char* name;
  Edge edge;
};
constexpr EdgeName kEdges[] = {{"rising", Edge::kRising},
                               {"falling", Edge::kFalling},
                               {"rising-or-falling", Edge::kRisingOrFalling},
                               {"none", Edge::kNone}};

// Each kind's own keys beside kind, edge and delay, and its edge when none is written: the
// instants (contacts, key-times, failures) are true for one frame already, the states rise.
struct ConditionKindName {
  const char* name;
  ConditionKind kind;
  std::vector<const char*> keys;
  Edge edge;
};
const ConditionKindName kConditionKinds[] = {
    {"time", ConditionKind::kTime, {"at"}, Edge::kRising},
    {"contact-begin", ConditionKind::kContactBegin, {"a", "b"}, Edge::kNone},
    {"contact-end", ConditionKind::kContactEnd, {"a", "b"}, Edge::kNone},
    {"enter-region", ConditionKind::kEnterRegion, {"entity", "min", "max"}, Edge::kRising},
    {"leave-region", ConditionKind::kLeaveRegion, {"entity", "min", "max"}, Edge::kRising},
    {"at-rest", ConditionKind::kAtRest, {"entity", "speed", "duration"}, Edge::kRising},
    {"key-time", ConditionKind::kKeyTime, {"key-time"}, Edge::kNone},
    {"action-failed", ConditionKind::kActionFailed, {"action"}, Edge::kNone},
};

struct ActionKindName {
  const char* name;
  TriggerActionKind kind;
  std::vector<const char*> keys;  // beside kind
};
const ActionKindName kActionKinds[] = {
    {"start-action", TriggerActionKind::kStartAction, {"actor", "mode", "action"}},
    {"set-parameter", TriggerActionKind::kSetParameter, {"actor", "action", "parameter", "value"}},
    {"grasp", TriggerActionKind::kGrasp, {"actor", "hand", "body"}},
    {"release", TriggerActionKind::kRelease, {"actor", "hand"}},
    {"set-velocity", TriggerActionKind::kSetVelocity, {"body", "velocity", "angular-velocity"}},
    {"apply-impulse", TriggerActionKind::kApplyImpulse, {"body", "impulse", "point"}},
    {"move-prop", TriggerActionKind::kMoveProp, {"body", "path", "speed", "duration"}},
};

struct ModeName {
  const char* name;
  StartMode mode;
};
constexpr ModeName kModes[] = {{"after-current", StartMode::kAfterCurrent},
                               {"interrupt", StartMode::kInterrupt}};
struct HandName {
  const char* name;
};
constexpr HandName kHands[] = {{"left"}, {"right"}};

// The scripts as the triggers extend them: the file's actions, then every start-action's, so
// that ids stay unique per actor and conditions may name actions a trigger starts.
using Scripts = std::vector<ActorScript>;

void check_kind_keys(const TomlReader& r, const toml::table& t, std::vector<const char*> keys,
                     std::string_view what) {
  keys.insert(keys.begin(), "kind");
  r.check_keys(t, keys, what);
}

std::vector<std::string> actor_names(const SceneModel& scene) {
  std::vector<std::string> out;
  for (const ActorScript& s : scene.scripts) out.push_back(scene.name_of(s.actor));
  return out;
}

int actor_script(const TomlReader& r, const toml::node& n, std::string_view key,
                 const std::string& name, const SceneModel& scene) {
  const Entity e = scene.find(name);
  if (e == kNoEntity || !scene.registry.has<ActorComponent>(e))
    r.fail(n, "'" + std::string(key) + "': no actor " + describe_token(name) +
                  did_you_mean(name, actor_names(scene)));
  return scene.registry.get<ActorComponent>(e).script;
}

int action_index(const TomlReader& r, const toml::node& n, std::string_view key,
                 const ActorScript& s, const std::string& actor, const std::string& id) {
  std::vector<std::string> ids;
  for (size_t i = 0; i < s.actions.size(); ++i) {
    if (s.actions[i].id == id) return int(i);
    ids.push_back(s.actions[i].id);
  }
  r.fail(n, "'" + std::string(key) + "': actor '" + actor + "' has no action " +
                describe_token(id) + did_you_mean(id, ids));
}

// The physics world's floor, which a contact's `b` may name (docs/events.md).
constexpr const char* kFloorName = "floor";

// NAME or NAME.PART, PART one of an actor's bodyparts; bodies and props have no parts.
std::string entity_ref(const TomlReader& r, const toml::node& n, std::string_view key,
                       const SceneModel& scene) {
  const std::string& s = r.text(n, key);
  const size_t dot = s.find('.');
  const std::string head = s.substr(0, dot), part = dot == s.npos ? "" : s.substr(dot + 1);
  const Entity e = scene.find(head);
  const bool solid = e != kNoEntity && (scene.registry.has<ActorComponent>(e) ||
                                        scene.registry.has<PropComponent>(e) ||
                                        scene.registry.has<RigidBodyComponent>(e));
  if (!solid)
    r.fail(n, "'" + std::string(key) + "': no actor, body or prop named " + describe_token(head) +
                  did_you_mean(head, scene.names()));
  if (dot == s.npos) return s;
  if (!scene.registry.has<ActorComponent>(e))
    r.fail(n, "'" + std::string(key) + "': " + describe_token(head) +
                  " has no bodyparts; name it alone");
  const CharacterModel& m = *scene.registry.get<ActorComponent>(e).character;
  std::vector<std::string> parts;
  for (const Bodypart& b : m.bodyparts()) parts.push_back(b.name);
  if (m.find_bodypart(part) < 0)
    r.fail(n, "'" + std::string(key) + "': actor '" + head + "' has no bodypart " +
                  describe_token(part) + did_you_mean(part, parts));
  return s;
}

std::string body_ref(const TomlReader& r, const toml::node& n, const SceneModel& scene) {
  const std::string& s = r.text(n, "body");
  const Entity e = scene.find(s);
  if (e == kNoEntity ||
      !(scene.registry.has<RigidBodyComponent>(e) || scene.registry.has<PropComponent>(e))) {
    std::vector<std::string> bodies;
    for (const std::string& name : scene.names()) {
      const Entity b = scene.find(name);
      if (scene.registry.has<RigidBodyComponent>(b) || scene.registry.has<PropComponent>(b))
        bodies.push_back(name);
    }
    r.fail(n, "'body': no body or prop named " + describe_token(s) + did_you_mean(s, bodies));
  }
  return s;
}

// "ACTOR.ACTION" (and ".KEY-TIME" when `key_time`), each name resolved.
void read_action_ref(const TomlReader& r, const toml::node& n, std::string_view key, bool key_time,
                     const SceneModel& scene, const Scripts& scripts, Condition& c) {
  const std::string& s = r.text(n, key);
  const size_t d1 = s.find('.'), d2 = d1 == s.npos ? d1 : s.find('.', d1 + 1);
  const bool form = key_time ? d2 != s.npos && d2 + 1 < s.size() : d1 != s.npos && d2 == s.npos;
  if (!form || d1 == 0 || d2 == d1 + 1)
    r.fail(n, "'" + std::string(key) + "': expected " +
                  (key_time ? "ACTOR.ACTION.KEY-TIME" : "ACTOR.ACTION") + ", got " +
                  describe_token(s));
  c.actor = s.substr(0, d1);
  c.action = s.substr(d1 + 1, d2 == s.npos ? d2 : d2 - d1 - 1);
  const ActorScript& script = scripts[size_t(actor_script(r, n, key, c.actor, scene))];
  const int i = action_index(r, n, key, script, c.actor, c.action);
  if (!key_time) return;
  const motion::MotionModelEntry& e =
      motion::motion_model_entry(script.script.actions[size_t(i)].action.motion_model);
  c.key_time = model_key_time(e, c.actor + "." + c.action, s.substr(d2 + 1), r.at(n), key);
}

Vec3 box_corner(const TomlReader& r, const toml::table& t, std::string_view key) {
  return r.vec3(r.required(t, key, "a region condition"), key);
}

void read_condition_fields(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                           const Scripts& scripts, Condition& c) {
  switch (c.kind) {
    case ConditionKind::kTime:
      c.at = r.number_in(r.required(t, "at", "a time condition"), "at", 0.0, 3600.0, "s");
      break;
    case ConditionKind::kContactBegin:
    case ConditionKind::kContactEnd:
      c.a = entity_ref(r, r.required(t, "a", "a contact condition"), "a", scene);
      if (const toml::node* n = t.get("b"))
        c.b = r.text(*n, "b") == kFloorName ? kFloorName : entity_ref(r, *n, "b", scene);
      break;
    case ConditionKind::kEnterRegion:
    case ConditionKind::kLeaveRegion:
      c.entity = entity_ref(r, r.required(t, "entity", "a region condition"), "entity", scene);
      c.min = box_corner(r, t, "min");
      c.max = box_corner(r, t, "max");
      for (int i = 0; i < 3; ++i)
        if (!(c.min[i] < c.max[i]))
          r.fail(*t.get("max"), "'max': expected above 'min' in x, y and z");
      break;
    case ConditionKind::kAtRest:
      c.entity = entity_ref(r, r.required(t, "entity", "a rest condition"), "entity", scene);
      if (const toml::node* n = t.get("speed"))
        c.speed = r.number_in(*n, "speed", 1e-3, 100.0, "m/s");
      if (const toml::node* n = t.get("duration"))
        c.duration = r.number_in(*n, "duration", 0.0, 3600.0, "s");
      break;
    case ConditionKind::kKeyTime:
      read_action_ref(r, r.required(t, "key-time", "a key-time condition"), "key-time", true, scene,
                      scripts, c);
      break;
    case ConditionKind::kActionFailed:
      read_action_ref(r, r.required(t, "action", "an action-failed condition"), "action", false,
                      scene, scripts, c);
      break;
  }
}

Condition read_condition(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                         const Scripts& scripts) {
  const ConditionKindName& k =
      keyword(r, r.required(t, "kind", "a condition"), "kind", kConditionKinds);
  std::vector<const char*> keys = k.keys;
  keys.insert(keys.end(), {"edge", "delay"});
  check_kind_keys(r, t, keys, std::string("a ") + k.name + " condition");
  Condition c;
  c.kind = k.kind;
  c.edge = k.edge;
  c.where = r.at(t);
  if (const toml::node* n = t.get("edge")) c.edge = keyword(r, *n, "edge", kEdges).edge;
  if (const toml::node* n = t.get("delay")) c.delay = r.number_in(*n, "delay", 0.0, 3600.0, "s");
  read_condition_fields(r, t, scene, scripts, c);
  return c;
}

// A `[[trigger.when]]`: its `[[trigger.when.condition]]`s, or itself a one-condition group.
ConditionGroup read_group(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                          const Scripts& scripts) {
  ConditionGroup g;
  if (t.contains("kind")) {
    g.all.push_back(read_condition(r, t, scene, scripts));
    return g;
  }
  r.check_keys(t, kGroupKeys, "a condition group (or give it a 'kind': one condition)");
  for (const toml::table* c :
       r.tables(r.required(t, "condition", "a condition group"), "condition"))
    g.all.push_back(read_condition(r, *c, scene, scripts));
  if (g.all.empty()) r.fail(t, "a condition group needs at least one condition");
  return g;
}

void read_start_action(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                       const SceneLoadOptions& o, Scripts& scripts, TriggerAction& a) {
  if (const toml::node* n = t.get("mode")) a.mode = keyword(r, *n, "mode", kModes).mode;
  const toml::table& call = r.table(r.required(t, "action", "a start-action"), "action");
  if (const toml::node* n = call.get("after"))
    r.fail(*n, "'after': a trigger's action starts when the trigger fires; drop 'after'");
  ActorScript& s = scripts[size_t(a.actor_script)];
  read_action(r, call, scene, o, s);
  a.start = s.script.actions.back();
  a.start_id = s.actions.back().id;
}

// A change checked now as it will be made: on a copy of the action, at its place in the script.
void read_set_parameter(const TomlReader& r, const toml::table& t, const SceneModel& scene,
                        const Scripts& scripts, TriggerAction& a) {
  const ActorScript& s = scripts[size_t(a.actor_script)];
  const ActorScript& file = scene.scripts[size_t(a.actor_script)];
  const toml::node& id = r.required(t, "action", "a set-parameter");
  a.action = r.text(id, "action");
  a.action_index = action_index(r, id, "action", s, a.actor, a.action);
  if (a.action_index >= int(file.actions.size()))
    r.fail(id, "'action': a trigger's own action takes its parameters where it is started");
  const toml::node& p = r.required(t, "parameter", "a set-parameter");
  a.parameter = r.text(p, "parameter");
  const std::string& model = file.script.actions[size_t(a.action_index)].action.motion_model;
  const motion::MotionModelEntry& entry = motion::motion_model_entry(model);
  if (!script::is_reserved_parameter(a.parameter) &&
      !motion::find_decl(entry.parameters, a.parameter)) {
    std::vector<std::string> names(std::begin(script::kReservedParameters),
                                   std::end(script::kReservedParameters));
    for (const motion::ParameterDecl& d : entry.parameters) names.push_back(d.name);
    r.fail(p, "'parameter': motion model '" + model + "' has no parameter " +
                  describe_token(a.parameter) + did_you_mean(a.parameter, names));
  }
  const toml::node& v = r.required(t, "value", "a set-parameter");
  a.value = setting_text(r, v, a.parameter, model, scene);
  script::Script probe = file.script;
  try {
    script::set_action_parameter(probe, a.action_index, a.parameter, a.value);
  } catch (const Error& e) {
    r.fail(v, e.what());
  }
}

std::vector<Vec3> read_path(const TomlReader& r, const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a || a->empty())
    r.fail(n, "'path': expected an array of points [[x, y, z], ...], found " + TomlReader::kind(n));
  std::vector<Vec3> path;
  for (const toml::node& p : *a) path.push_back(r.vec3(p, "path"));
  return path;
}

void read_body_fields(const TomlReader& r, const toml::table& t, TriggerAction& a) {
  constexpr double kMaxSpeed = 1000.0;  // m/s: beyond any scene's and within what Bullet steps
  auto velocity = [&](std::string_view key) {
    const toml::node& n = *t.get(key);
    const Vec3 v = r.vec3(n, key);
    if (glm::length(v) > kMaxSpeed) r.fail(n, "'" + std::string(key) + "': expected at most 1000");
    return v;
  };
  switch (a.kind) {
    case TriggerActionKind::kSetVelocity:
      r.required(t, "velocity", "a set-velocity");
      a.velocity = velocity("velocity");
      if (t.contains("angular-velocity")) a.angular_velocity = velocity("angular-velocity");
      break;
    case TriggerActionKind::kApplyImpulse:
      r.required(t, "impulse", "an apply-impulse");
      a.impulse = velocity("impulse");
      if (const toml::node* n = t.get("point")) a.point = r.vec3(*n, "point");
      break;
    case TriggerActionKind::kMoveProp:
      a.path = read_path(r, r.required(t, "path", "a move-prop"));
      if (const toml::node* n = t.get("speed"))
        a.speed = r.number_in(*n, "speed", 1e-3, 100.0, "m/s");
      if (const toml::node* n = t.get("duration")) {
        if (t.contains("speed"))
          r.fail(*n, "'duration': a move-prop takes a speed or a duration, not both");
        a.duration = r.number_in(*n, "duration", 1e-3, 3600.0, "s");
      }
      break;
    default:
      break;
  }
}

TriggerAction read_trigger_action(const TomlReader& r, const toml::table& t,
                                  const SceneModel& scene, const SceneLoadOptions& o,
                                  Scripts& scripts) {
  const ActionKindName& k =
      keyword(r, r.required(t, "kind", "a trigger's action"), "kind", kActionKinds);
  check_kind_keys(r, t, k.keys, std::string("a ") + k.name);
  TriggerAction a;
  a.kind = k.kind;
  a.where = r.at(t);
  const bool by_actor = k.keys.front() == std::string_view("actor");
  if (by_actor) {
    const toml::node& n = r.required(t, "actor", std::string("a ") + k.name);
    a.actor = r.text(n, "actor");
    a.actor_script = actor_script(r, n, "actor", a.actor, scene);
  }
  if (const toml::node* n = t.get("hand")) a.hand = keyword(r, *n, "hand", kHands).name;
  if (const toml::node* n = t.get("body")) a.body = body_ref(r, *n, scene);
  if (!by_actor || a.kind == TriggerActionKind::kGrasp)
    r.required(t, "body", std::string("a ") + k.name);
  if (a.kind == TriggerActionKind::kMoveProp &&
      scene.registry.has<PropComponent>(scene.find(a.body)))
    r.fail(*t.get("body"), "'body': move-prop moves a [[body]] (kinematically while it moves); " +
                               describe_token(a.body) + " is a static prop");
  if (a.kind == TriggerActionKind::kStartAction) read_start_action(r, t, scene, o, scripts, a);
  if (a.kind == TriggerActionKind::kSetParameter) read_set_parameter(r, t, scene, scripts, a);
  read_body_fields(r, t, a);
  return a;
}

void check_trigger_name(const TomlReader& r, const toml::node& n, const SceneModel& scene) {
  const std::string& name = r.text(n, "name");
  if (name.empty() || name.size() > 64)
    r.fail(n, "'name': expected 1..64 bytes, got " + describe_token(name));
  for (const Trigger& t : scene.triggers)
    if (t.name == name) r.fail(n, "'name': a second trigger named " + describe_token(name));
}

}  // namespace

void read_triggers(const TomlReader& r, const toml::table& root, SceneModel& scene,
                   const SceneLoadOptions& options) {
  const toml::node* all = root.get("trigger");
  if (!all) return;
  Scripts scripts = scene.scripts;
  // Actions first, so that conditions may name an action a trigger starts.
  std::vector<const toml::table*> tables = r.tables(*all, "trigger");
  for (const toml::table* t : tables) {
    r.check_keys(*t, kTriggerKeys, "a trigger");
    Trigger trigger;
    trigger.where = r.at(*t);
    const toml::node& name = r.required(*t, "name", "a trigger");
    check_trigger_name(r, name, scene);
    trigger.name = r.text(name, "name");
    if (const toml::node* n = t->get("max-count")) {
      trigger.max_count = r.integer(*n, "max-count");
      if (trigger.max_count < 1 || trigger.max_count > kMaxCount)
        r.fail(*n, "'max-count': expected 1.." + std::to_string(kMaxCount));
    }
    const toml::node& actions = r.required(*t, "do", "a trigger");
    for (const toml::table* a : r.tables(actions, "do"))
      trigger.actions.push_back(read_trigger_action(r, *a, scene, options, scripts));
    if (trigger.actions.empty()) r.fail(actions, "a trigger needs at least one [[trigger.do]]");
    scene.triggers.push_back(std::move(trigger));
  }
  for (size_t i = 0; i < tables.size(); ++i) {
    const toml::node& when = r.required(*tables[i], "when", "a trigger");
    for (const toml::table* g : r.tables(when, "when"))
      scene.triggers[i].any.push_back(read_group(r, *g, scene, scripts));
    if (scene.triggers[i].any.empty())
      r.fail(when, "a trigger needs at least one [[trigger.when]]");
  }
}

const char* trigger_action_kind_name(TriggerActionKind kind) {
  for (const ActionKindName& k : kActionKinds)
    if (k.kind == kind) return k.name;
  return "?";
}

const char* start_mode_name(StartMode mode) {
  for (const ModeName& m : kModes)
    if (m.mode == mode) return m.name;
  return "?";
}

}  // namespace shaker::scene
