#include "scene/trigger_eval.h"

#include <cmath>

namespace shaker::scene {

namespace {

// A delay's due time within this of the frame's time is due (frame times are sums of 1/fps).
constexpr double kDueSlack = 1e-9;

// `ref` names `name`: the same, or `ref` an entity and `name` one of its parts.
bool names(const std::string& ref, const std::string& name) {
  if (ref.empty()) return true;
  return name == ref || (ref.find('.') == std::string::npos && name.size() > ref.size() &&
                         name.compare(0, ref.size(), ref) == 0 && name[ref.size()] == '.');
}

bool any_contact(const Condition& c, const std::vector<ContactFact>& pairs) {
  for (const ContactFact& p : pairs)
    if ((names(c.a, p.a) && names(c.b, p.b)) || (names(c.a, p.b) && names(c.b, p.a))) return true;
  return false;
}

const EntityFact& entity(const Condition& c, const FrameFacts& facts) {
  for (const EntityFact& e : facts.entities)
    if (e.name == c.entity) return e;
  throw Error(c.where, "the frame at " + format_number(facts.time) + " s has no entity " +
                           describe_token(c.entity) + " for this condition");
}

bool inside(const Condition& c, const FrameFacts& facts) {
  const Vec3 p = entity(c, facts).position;
  for (int i = 0; i < 3; ++i)
    if (p[i] < c.min[i] || p[i] > c.max[i]) return false;
  return true;
}

bool reached(const Condition& c, const FrameFacts& facts) {
  for (const KeyTimeFact& k : facts.key_times)
    if (k.actor == c.actor && k.action == c.action && k.key_time == c.key_time) return true;
  return false;
}

bool failed(const Condition& c, const FrameFacts& facts) {
  for (const FailedActionFact& f : facts.failed)
    if (f.actor == c.actor && f.action == c.action) return true;
  return false;
}

// The condition's value this frame, before edge and delay.
bool value(const Condition& c, const FrameFacts& facts, ConditionState& s) {
  switch (c.kind) {
    case ConditionKind::kTime:
      return facts.time >= c.at - kDueSlack;
    case ConditionKind::kContactBegin:
      return any_contact(c, facts.began);
    case ConditionKind::kContactEnd:
      return any_contact(c, facts.ended);
    case ConditionKind::kEnterRegion:
      return inside(c, facts);
    case ConditionKind::kLeaveRegion:
      return !inside(c, facts);
    case ConditionKind::kAtRest: {
      if (!(entity(c, facts).speed < c.speed)) {
        s.still_since.reset();
        return false;
      }
      if (!s.still_since) s.still_since = facts.time;
      return facts.time - *s.still_since >= c.duration - kDueSlack;
    }
    case ConditionKind::kKeyTime:
      return reached(c, facts);
    case ConditionKind::kActionFailed:
      return failed(c, facts);
  }
  return false;
}

bool edged(Edge edge, std::optional<bool> previous, bool now) {
  switch (edge) {
    case Edge::kNone:
      return now;
    case Edge::kRising:
      return previous && !*previous && now;
    case Edge::kFalling:
      return previous && *previous && !now;
    case Edge::kRisingOrFalling:
      return previous && *previous != now;
  }
  return false;
}

// Whether the condition reports true this frame: an edge seen now is due `delay` later.
bool report(const Condition& c, const FrameFacts& facts, ConditionState& s) {
  const bool now = value(c, facts, s);
  if (edged(c.edge, s.previous, now)) s.pending.push_back(facts.time + c.delay);
  s.previous = now;
  bool due = false;
  while (!s.pending.empty() && s.pending.front() <= facts.time + kDueSlack) {
    s.pending.pop_front();
    due = true;
  }
  return due;
}

void check(std::span<const Trigger> triggers, const FrameFacts& facts, const TriggerState& s) {
  if (s.triggers.size() != triggers.size())
    throw Error("the trigger state holds " + std::to_string(s.triggers.size()) +
                " triggers, the model " + std::to_string(triggers.size()));
  for (size_t i = 0; i < triggers.size(); ++i) {
    size_t n = 0;
    for (const ConditionGroup& g : triggers[i].any) n += g.all.size();
    if (s.triggers[i].conditions.size() != n)
      throw Error("the trigger state of '" + triggers[i].name + "' is not made for it");
  }
  if (!std::isfinite(facts.time)) throw Error("frame facts: the time is not finite");
  if (s.last_time && facts.time < *s.last_time)
    throw Error("frame facts at " + format_number(facts.time) + " s come after a frame at " +
                format_number(*s.last_time) + " s");
  for (const EntityFact& e : facts.entities)
    if (!std::isfinite(e.speed) || !std::isfinite(glm::dot(e.position, e.position)))
      throw Error("frame facts at " + format_number(facts.time) + " s: entity " +
                  describe_token(e.name) + " is not finite");
}

}  // namespace

TriggerState prepare_triggers(std::span<const Trigger> triggers) {
  TriggerState s;
  for (const Trigger& t : triggers) {
    TriggerRun run;
    for (const ConditionGroup& g : t.any)
      run.conditions.resize(run.conditions.size() + g.all.size());
    s.triggers.push_back(std::move(run));
  }
  return s;
}

std::vector<FiredTrigger> evaluate_triggers(std::span<const Trigger> triggers,
                                            const FrameFacts& facts, TriggerState& state) {
  check(triggers, facts, state);
  TriggerState next = state;  // committed only when every condition evaluated
  std::vector<FiredTrigger> fired;
  for (size_t i = 0; i < triggers.size(); ++i) {
    const Trigger& t = triggers[i];
    TriggerRun& run = next.triggers[i];
    if (run.fired >= t.max_count) continue;
    bool fire = false;
    size_t k = 0;
    for (const ConditionGroup& g : t.any) {
      bool all = true;
      for (const Condition& c : g.all) all = report(c, facts, run.conditions[k++]) && all;
      fire = fire || all;
    }
    if (!fire) continue;
    ++run.fired;
    fired.push_back({int(i), t.name, facts.time, t.actions});
  }
  next.last_time = facts.time;
  state = std::move(next);
  return fired;
}

}  // namespace shaker::scene
