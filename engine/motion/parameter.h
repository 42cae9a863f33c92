// Motion-model parameters (thesis 5.1.2, 5.2.1): typed, declared with their legal range and the
// policy for a value outside it, set explicitly or left free. Values are kept in the units a
// file or command line writes them (metres, degrees, seconds) so that what a user set is what
// the action reports back.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
#include "skeleton/character_model.h"
#include "style/style.h"

namespace shaker::motion {

enum class ParameterType {
  kPosition,     // a point, metres, in the actor's frame at the action's start
  kDirection,    // a unit vector in the actor's frame
  kScalar,       // a number with a unit
  kBoolean,      // true / false
  kEnumeration,  // one of the declared choices
  kHandle,       // a point on one of the actor's bodyparts
  kTarget,       // a point, another actor's handle or a rigid body, read through the world view
  kDuration,     // seconds
  kPath,         // a polyline of floor points X,Z;X,Z;... in the actor's frame (path_parameter.h)
};

// What a value outside the legal range gets (thesis 5.2.1.2).
enum class RangePolicy {
  kClamp,   // moved to the nearest legal value, and the change reported
  kAllow,   // kept (the motion model extrapolates), and reported
  kRefuse,  // an error stating the legal range
};

// Where a target parameter points: a fixed point, a handle of another actor, or a rigid body.
struct TargetRef {
  enum class Kind { kPoint, kActorHandle, kRigidBody };
  Kind kind = Kind::kPoint;
  Vec3 point{0.0};     // kPoint: metres in the actor's frame at the action's start
  std::string entity;  // kActorHandle: the actor; kRigidBody: the body
  std::string handle;  // kActorHandle: the handle ("R_Hand.palm")
  bool operator==(const TargetRef&) const = default;
};

// One value; the declaration's type says which field holds it.
struct ParameterValue {
  double number = 0.0;     // kScalar (declared unit), kDuration (s)
  Vec3 vector{0.0};        // kPosition (m), kDirection (unit)
  bool flag = false;       // kBoolean
  std::string word;        // kEnumeration
  BodyPoint handle;        // kHandle
  TargetRef target;        // kTarget
  std::vector<Vec3> path;  // kPath: floor points (y = 0), metres in the actor's frame
  bool operator==(const ParameterValue&) const = default;
};

struct ParameterDecl {
  std::string name;
  ParameterType type = ParameterType::kScalar;
  std::string unit;  // "m", "deg", "s", "" (as written)
  std::string summary;
  // Legal range: kScalar and kDuration in [min, max]; kPosition and a kTarget point in the box
  // [min_point, max_point] of the actor's frame; kPath every point in that box (x and z) and
  // the polyline at most `max` metres long.
  double min = 0.0;
  double max = 0.0;
  Vec3 min_point{0.0};
  Vec3 max_point{0.0};
  std::vector<std::string> choices;  // kEnumeration
  RangePolicy policy = RangePolicy::kClamp;
};

// A declaration with its name, type, unit and summary; the range and choices are set after.
ParameterDecl declare(std::string name, ParameterType type, std::string unit, std::string summary);

const char* parameter_type_name(ParameterType type);
const char* range_policy_name(RangePolicy policy);

// The legal range as messages and `shaker describe` print it ("0.2..3 s", "x -0.6..0.6,
// y 0.05..2.1, z 0.2..0.8 m", "left|right"); "" for types without one.
std::string describe_range(const ParameterDecl& decl);
// A value as a command line writes it ("0.35,1.1,0.45", "left", "1.2").
std::string format_value(const ParameterDecl& decl, const ParameterValue& value);

// Reads a value as `shaker act` and scene files write it: numbers (`1.2`), three numbers
// (`0.35,1.1,0.45`), `true|false`, a choice, a handle name or `BODYPART:x,y,z`, and for targets
// a point, `ACTOR:HANDLE` or `body:NAME`. Throws shaker::Error naming the parameter and what
// was expected.
ParameterValue parse_value(const ParameterDecl& decl, std::string_view text,
                           const CharacterModel& model);

// A value from a style's `defaults` line; throws when its shape does not fit the declaration.
ParameterValue value_from_default(const ParameterDecl& decl, const ParameterDefault& d);

// The result of applying a declaration's range and policy to a value.
struct RangeCheck {
  ParameterValue value;
  std::optional<std::string> report;  // set when the value was clamped or allowed outside
};
// Throws shaker::Error (kRefuse) or returns the clamped/allowed value with its report.
RangeCheck apply_range(const ParameterDecl& decl, const ParameterValue& value);

// The declaration named `name`, or nullptr.
const ParameterDecl* find_decl(const std::vector<ParameterDecl>& decls, std::string_view name);

}  // namespace shaker::motion
