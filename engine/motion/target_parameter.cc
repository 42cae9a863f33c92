#include "motion/target_parameter.h"

#include "core/error.h"

namespace shaker::motion {

std::optional<Vec3> target_world(const TargetRef& t, const ActionInputs& in, double time) {
  switch (t.kind) {
    case TargetRef::Kind::kPoint:
      return in.start.frame.to_world(t.point);
    case TargetRef::Kind::kActorHandle:
      return in.world->actor_handle(t.entity, t.handle, time);
    case TargetRef::Kind::kRigidBody:
      return in.world->rigid_body(t.entity, time);
  }
  return std::nullopt;
}

std::optional<Finding> missing_target(const ParameterSetting& s, const ActionInputs& in) {
  if (target_world(s.value.target, in, in.start.time)) return std::nullopt;
  const bool actor = s.value.target.kind == TargetRef::Kind::kActorHandle;
  const std::vector<std::string> names =
      actor ? in.world->actor_names() : in.world->rigid_body_names();
  const std::string what =
      actor ? "actor handle '" + s.value.target.entity + ":" + s.value.target.handle + "'"
            : "rigid body '" + s.value.target.entity + "'";
  return Finding{s.name,
                 "parameter '" + s.name + "': no " + what + " in the world" +
                     did_you_mean(s.value.target.entity, names),
                 true};
}

}  // namespace shaker::motion
