#include "scene/sandbox_loop.h"

#include <cmath>

#include "physics/body_trajectory.h"
#include "scene/coordination.h"
#include "scene/loop_body_actions.h"
#include "scene/run_scene.h"
#include "scene/scene_connections.h"
#include "scene/scene_physics.h"
#include "scene/scene_triggers.h"
#include "scene/scene_world.h"
#include "scene/trigger_loop.h"
#include "script/action_failure.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::scene {

namespace {

constexpr int kLeadAttempts = 4;  // direct, lead, and give back the leads that failed
constexpr double kUnled = -1.0;   // earliest: led once and failed so; left to begin when it may

int script_of(const SceneModel& scene, const std::string& actor) {
  for (size_t s = 0; s < scene.scripts.size(); ++s)
    if (scene.name_of(scene.scripts[s].actor) == actor) return int(s);
  throw Error("no actor '" + actor + "'");
}

bool has_bodies(const SceneModel& scene) { return scene.registry.count<RigidBodyComponent>() > 0; }

// The failed action replaced by holding still (its not_before kept), the director to start anew.
void stand_in(const script::ActionFailure& f, const SceneModel& scene, SceneState& state,
              std::vector<FailureRecord>& failures) {
  if (failures.size() >= size_t(kMaxFailures)) throw f;
  const int s = script_of(scene, f.actor());
  ActorRun& run = state.actors[size_t(s)];
  run.script.actions.at(size_t(f.action())).action = script::Action{kFailedStandIn, "default", {}};
  run.director = {};
  failures.push_back({0.0, s, run.action_ids.at(size_t(f.action())), f.what()});
}

int action_of(const ActorRun& run, const std::string& id) {
  for (size_t i = 0; i < run.action_ids.size(); ++i)
    if (run.action_ids[i] == id) return int(i);
  return -1;
}

// A failure is heard when its stand-in begins (on a frame).
void time_failures(const SceneModel& scene, const SceneState& state,
                   std::vector<FailureRecord>& failures) {
  for (FailureRecord& f : failures) {
    const ActorRun& run = state.actors[size_t(f.actor)];
    const int i = action_of(run, f.action);
    const double start = run.director.performance.actions.at(size_t(i)).window.start;
    f.t = std::round(start * scene.fps) / scene.fps;
  }
}

// Whether the actor's direction reads a body's flight: an action that grasps a body at a key-time
// (a catch), or one that failed.
bool reads_flights(const SceneState& state, int s, const std::vector<FailureRecord>& failures) {
  for (const FailureRecord& f : failures)
    if (f.actor == s) return true;
  for (const script::PerformedAction* a :
       script::all_actions(state.actors[size_t(s)].director.performance))
    if (a->output.grasp && !a->output.grasp->object.empty()) return true;
  return false;
}

bool same_cut(const std::shared_ptr<const SampledPrimitive>& a,
              const std::shared_ptr<const SampledPrimitive>& b) {
  if (!a || !b) return a == b;
  const SampledFrames &x = a->frames(), &y = b->frames();
  return x.start == y.start && x.frame_count == y.frame_count && x.root == y.root &&
         x.rotations == y.rotations;
}

using ClipRef = std::shared_ptr<const SampledPrimitive>;

std::vector<ClipRef> final_cuts(const SceneState& state) {
  std::vector<ClipRef> out;
  for (const ActorRun& run : state.actors)
    out.push_back(run.director.final_cut ? run.director.final_cut->clip : nullptr);
  return out;
}

bool same_cuts(const std::vector<ClipRef>& a, const std::vector<ClipRef>& b) {
  for (size_t s = 0; s < a.size(); ++s)
    if (!same_cut(a[s], b[s])) return false;
  return true;
}

// The actor directed afresh (the director's cache does not see the bodies' new future), its
// waits resolved, each failed action replaced by a stand-in.
void direct_fresh(const SceneModel& scene, int s, motion::StyleLibrary& styles, SceneState& state,
                  const script::DirectorOptions& options, std::vector<FailureRecord>& failures) {
  ActorRun& run = state.actors[size_t(s)];
  resolve_waits(scene, s, state);
  for (;;) {
    run.director = {};
    try {
      direct_actor(scene, s, styles, state, options);
      return;
    } catch (const script::ActionFailure& f) {
      stand_in(f, scene, state, failures);
    }
  }
}

// Each catch after the first action that begins more than kCatchLead before its grasp made to
// wait until then (its predecessor holds): a reach at its own pace, not one slowed to span the
// whole wait for the body. True when a wait changed.
bool lead_catches(const SceneModel& scene, int s, SceneState& state) {
  ActorRun& run = state.actors[size_t(s)];
  const std::vector<script::PerformedAction>& actions = run.director.performance.actions;
  bool changed = false;
  for (size_t i = 1; i < actions.size() && i < run.action_ids.size(); ++i) {
    const std::optional<motion::GraspPlan>& g = actions[i].output.grasp;
    if (!g || g->object.empty()) continue;
    const double lead = std::round((g->time - kCatchLead) * scene.fps) / scene.fps;
    const auto known = run.earliest.find(run.action_ids[i]);
    if (known != run.earliest.end() && known->second == kUnled) continue;
    if (lead <= actions[i].start.time + 0.5 / scene.fps) continue;
    run.earliest[run.action_ids[i]] = lead;
    changed = true;
  }
  return changed;
}

bool has_failed(const std::vector<FailureRecord>& failures, int s, const std::string& action) {
  for (const FailureRecord& f : failures)
    if (f.actor == s && f.action == action) return true;
  return false;
}

// The actor's failed actions given back their own model.
void restore_failed(const SceneModel& scene, int s, SceneState& state,
                    std::vector<FailureRecord>& failures) {
  ActorRun& run = state.actors[size_t(s)];
  std::erase_if(failures, [&](const FailureRecord& f) {
    if (f.actor != s) return false;
    const int i = action_of(run, f.action);
    run.script.actions[size_t(i)].action =
        scene.scripts[size_t(s)].script.actions[size_t(i)].action;
    return true;
  });
}

// The catcher directed afresh against the prediction in state.bodies, its failed actions given
// back their own model first, then again with its catches led in (lead_catches) — a catch that
// fails so is given back its whole wait.
void redirect_catcher(const SceneModel& scene, int s, motion::StyleLibrary& styles,
                      SceneState& state, const script::DirectorOptions& options,
                      std::vector<FailureRecord>& failures) {
  ActorRun& run = state.actors[size_t(s)];
  for (int attempt = 0; attempt < kLeadAttempts; ++attempt) {
    restore_failed(scene, s, state, failures);
    direct_fresh(scene, s, styles, state, options, failures);
    bool unled = false;
    for (auto& [id, t] : run.earliest) {
      if (t < 0.0 || !has_failed(failures, s, id)) continue;
      t = kUnled;
      unled = true;
    }
    if (!unled && !lead_catches(scene, s, state)) break;
  }
}

// The frame's contacts that began and ended, as the triggers name them.
void add_contacts(const std::vector<physics::ContactEvent>& events, FrameFacts& facts) {
  for (const physics::ContactEvent& e : events) {
    if (e.phase == physics::ContactPhase::kBegin) facts.began.push_back({e.a, e.b});
    if (e.phase == physics::ContactPhase::kEnd) facts.ended.push_back({e.a, e.b});
  }
}

// Every body's state now as frame f of its trajectory (the prediction's frames after it kept:
// a re-synthesis reads the bodies' future from them).
void write_frame(const physics::PhysicsState& world, int f,
                 std::vector<physics::BodyTrajectory>& trajectories) {
  for (int b = 0; b < physics::body_count(world); ++b) {
    std::vector<physics::BodyState>& frames = trajectories[size_t(b)].frames;
    if (frames.size() <= size_t(f)) frames.resize(size_t(f) + 1);
    frames[size_t(f)] = physics::body_state(world, b);
  }
}

// The connections of `schedule` made over the steps [from, to) (advance_frame's rule).
void note_made(std::span<const physics::Connection> schedule, long from, long to, double dt,
               std::vector<physics::Connection>& made) {
  for (const physics::Connection& c : schedule) {
    if (c.t < -0.5 * dt) continue;
    const long k = std::llround(c.t / dt);
    if (k >= from && k < to) made.push_back(c);
  }
}

// Whether the hand of a planned grasp can take its body: one at rest anywhere (picked up), one
// in flight only within kPlannedGraspReach of the palm at the grasp's time — a throw planned
// after a catch that failed does not snatch the ball out of the air.
bool within_reach(const SceneModel& scene, const SceneState& state,
                  const physics::PhysicsState& world, const physics::Connection& c, int s) {
  const CharacterModel& m =
      *scene.registry.get<ActorComponent>(scene.scripts[size_t(s)].actor).character;
  const Vec3 at = c.grasp.offset ? c.grasp.offset->translation : Vec3(0.0);
  const Vec3 palm =
      world_point(m, actor_pose(scene, state, s, c.t), m.find_bodypart(c.grasp.bodypart), at);
  const int body = physics::body_index(world, c.grasp.body);
  // A body at rest is picked up where it lies (a throw's object, held from its start).
  if (glm::length(physics::body_state(world, body).velocity) < kFlyingSpeed) return true;
  return physics::surface_distance(world, body, palm) <= kPlannedGraspReach;
}

// The schedule without the grasps of bodies their hand holds already (a trigger's grasp before
// the throw that plans one at its start), held by another, or out of the hand's reach, and the
// releases of bodies not held.
std::vector<physics::Connection> makeable(const SceneModel& scene, const SceneState& state,
                                          const physics::PhysicsState& world,
                                          const std::vector<physics::Connection>& schedule,
                                          double from, double to) {
  std::vector<physics::Connection> out;
  for (const physics::Connection& c : schedule) {
    if (c.kind == physics::ConnectionKind::kGrasp && c.t > from - 1e-9 && c.t < to + 1e-9) {
      if (physics::holder(world, physics::body_index(world, c.grasp.body))) continue;
      if (!within_reach(scene, state, world, c, script_of(scene, c.grasp.actor))) continue;
    }
    // A release of what the hand never took (its grasp was not made) lets go of nothing.
    if (c.kind == physics::ConnectionKind::kRelease && c.t > from - 1e-9 && c.t < to + 1e-9 &&
        !physics::holder(world, physics::body_index(world, c.grasp.body)))
      continue;
    out.push_back(c);
  }
  return out;
}

// A planned grasp up to kEarlyGrasp ahead whose body has just struck the grasping hand (a catch
// whose hand waits where the ball will be, met on the ball's way there) is made now, at the
// frame: the hand takes what touches it rather than batting it away.
void grasp_on_touch(const std::vector<physics::ContactEvent>& events, double t,
                    physics::PhysicsState& world, const std::vector<physics::Connection>& schedule,
                    std::vector<physics::Connection>& made) {
  for (const physics::Connection& c : schedule) {
    if (c.kind != physics::ConnectionKind::kGrasp || c.t <= t || c.t > t + kEarlyGrasp) continue;
    const std::string hand = c.grasp.actor + "." + c.grasp.bodypart;
    for (const physics::ContactEvent& e : events) {
      if (e.phase != physics::ContactPhase::kBegin) continue;
      if (!((e.a == c.grasp.body && e.b == hand) || (e.b == c.grasp.body && e.a == hand))) continue;
      if (physics::holder(world, physics::body_index(world, c.grasp.body))) break;
      physics::Connection now = c;
      now.t = t;
      physics::grasp(world, now.grasp);
      made.push_back(now);
      break;
    }
  }
}

int last_frame(const SceneModel& scene, const SceneState& state) {
  return int(std::floor(scene_end(scene, state) * scene.fps + 1e-9));
}

// What the fired triggers do at frame time t: the body actions on the world, then the script
// edits with their re-syntheses, logged.
void carry_out(const SceneModel& scene, std::span<const FiredTrigger> fired, double t,
               motion::StyleLibrary& styles, SceneState& state,
               const script::DirectorOptions& options, physics::PhysicsState& world,
               std::vector<physics::Connection>& schedule) {
  SceneBodies& b = *state.bodies;
  for (const FiredTrigger& f : fired) b.fired.push_back({t, f.name, f.actions});
  apply_body_actions(scene, state, fired, t, world, b.connections);
  const std::vector<ScriptEditRecord> edits =
      apply_trigger_actions(scene, fired, t, styles, state, options);
  for (const ScriptEditRecord& e : edits) {
    b.resyntheses.push_back({t, scene.name_of(scene.scripts[size_t(e.actor)].actor), e.from});
    b.failures.insert(b.failures.end(), e.failures.begin(), e.failures.end());
  }
  // The final-cuts before t are as they were, so the drive (which reads the state) goes on
  // smoothly; the connections still to come are the edited plan's.
  if (!edits.empty()) schedule = planned_connections(scene, state);
}

}  // namespace

void direct_tolerant(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                     const script::DirectorOptions& options, std::vector<FailureRecord>& failures) {
  for (;;) {
    try {
      run_scene(scene, styles, state, options);
      return;
    } catch (const script::ActionFailure& f) {
      stand_in(f, scene, state, failures);
    }
  }
}

void predict_flights(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                     const script::DirectorOptions& options, std::vector<FailureRecord>& failures) {
  if (!has_bodies(scene)) return;
  for (int pass = 0; pass < kMaxPredictionPasses; ++pass) {
    std::vector<int> catchers;
    for (const int s : actor_order(scene))
      if (reads_flights(state, s, failures)) catchers.push_back(s);
    if (catchers.empty()) return;
    const std::vector<ClipRef> simulated = final_cuts(state);
    simulate_loop(scene, styles, state, options, failures, false);  // the prediction
    for (const int s : catchers) redirect_catcher(scene, s, styles, state, options, failures);
    direct_tolerant(scene, styles, state, options, failures);  // those that wait on them
    // Stable when every final-cut is the one the prediction simulated: a catch that moved a
    // later throw by a frame (its grasp a frame earlier) is directed against that throw anew.
    if (same_cuts(simulated, final_cuts(state))) return;
  }
}

void run_loop(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
              const script::DirectorOptions& options, std::vector<FailureRecord> failures) {
  simulate_loop(scene, styles, state, options, std::move(failures), true);
}

void simulate_loop(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                   const script::DirectorOptions& options, std::vector<FailureRecord> failures,
                   bool triggered) {
  time_failures(scene, state, failures);
  physics::PhysicsState world =
      physics::build_world(physics_model(scene), final_cut_drive(scene, state));
  const double step = 1.0 / physics::model(world).step_hz;
  SceneBodies run;
  run.trajectories = physics::start_trajectories(world, scene.fps);
  if (state.bodies && state.bodies->trajectories.size() == run.trajectories.size())
    for (size_t b = 0; b < run.trajectories.size(); ++b)
      run.trajectories[b].frames = state.bodies->trajectories[b].frames;
  write_frame(world, 0, run.trajectories);
  run.failures = std::move(failures);
  state.bodies = std::move(run);  // read (SceneWorld, the facts) as it is made
  SceneBodies& b = *state.bodies;
  TriggerState triggers = prepare_triggers(scene.triggers);
  std::vector<physics::Connection> schedule = planned_connections(scene, state);
  const double dt = 1.0 / scene.fps;
  int f = 0;
  for (;; ++f) {
    const double t = f * dt;
    std::vector<physics::ContactEvent> events;
    if (f > 0) {
      const long from = physics::step_count(world);
      const std::vector<physics::Connection> due =
          makeable(scene, state, world, schedule, t - dt, t);
      events = physics::advance_frame(world, t, due);
      note_made(due, from, physics::step_count(world), step, b.connections);
      write_frame(world, f, b.trajectories);
      b.events.insert(b.events.end(), events.begin(), events.end());
      grasp_on_touch(events, t, world, schedule, b.connections);
    }
    if (triggered && !scene.triggers.empty()) {
      FrameFacts facts = kinematic_facts(scene, state, t, dt);
      add_contacts(events, facts);
      for (const FailureRecord& x : b.failures)
        if (x.t > t - 0.5 * dt && x.t <= t + 0.5 * dt)
          facts.failed.push_back({scene.name_of(scene.scripts[size_t(x.actor)].actor), x.action});
      const std::vector<FiredTrigger> fired = evaluate_triggers(scene.triggers, facts, triggers);
      if (!fired.empty()) carry_out(scene, fired, t, styles, state, options, world, schedule);
    }
    // A prediction flies on past the scene's end, so a catch finds the whole of a long flight.
    const int extra = triggered ? 0 : int(std::ceil(kPredictionBeyond * scene.fps));
    if (f >= last_frame(scene, state) + extra) break;
  }
  for (physics::BodyTrajectory& tr : b.trajectories) tr.frames.resize(size_t(f) + 1);
  b.steps = physics::step_count(world);
  b.frames = f;
}

void run_sandbox(const SceneModel& scene, motion::StyleLibrary& styles, SceneState& state,
                 const script::DirectorOptions& options) {
  std::vector<FailureRecord> failures;
  direct_tolerant(scene, styles, state, options, failures);
  if (!has_bodies(scene) && scene.triggers.empty()) return;
  predict_flights(scene, styles, state, options, failures);
  run_loop(scene, styles, state, options, std::move(failures));
}

}  // namespace shaker::scene
