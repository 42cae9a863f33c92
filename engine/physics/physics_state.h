// The changing state of a physics world (MuJoCo's mjData): the Bullet world behind a pimpl, the
// time, the proxies' transforms, the holds and what touched at the last substep. Stages:
// build_world, drive_proxies, step (drive, world step, collect contacts), advance_frame; grasp
// and release are calls the loop makes at a substep (thesis 7.2.2). One thread, a fixed step,
// objects added in a stable order: the same model and drive give bit-identical states.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "physics/contact.h"
#include "physics/physics_model.h"

namespace shaker::physics {

// Per actor (model.actors' order), the world transform of every bodypart's frame at time t.
using ActorTransforms = std::vector<std::vector<Transform>>;
// The caller's final-cut: fills out[actor][bodypart] (already sized) at any time t.
using ProxyDrive = std::function<void(double t, ActorTransforms& out)>;

struct BodyState {
  Vec3 position{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  Vec3 velocity{0.0};
  Vec3 angular_velocity{0.0};
};

class PhysicsState {
 public:
  struct Impl;
  explicit PhysicsState(std::unique_ptr<Impl> impl);
  PhysicsState(PhysicsState&&) noexcept;
  PhysicsState& operator=(PhysicsState&&) noexcept;
  ~PhysicsState();

  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// Validates the model and builds the world at t = 0, the proxies where `drive` puts them (no
// drive: the model has no actors).
PhysicsState build_world(const PhysicsModel& model, ProxyDrive drive = {});

// A new drive from the current time on (a re-synthesis): the proxies' velocities over the next
// step come from the new drive alone, so a changed future gives no velocity spike.
void set_proxy_drive(PhysicsState& state, ProxyDrive drive);

// Stages of one step: the proxies and held bodies moved to their transforms at t (the step's
// end), Bullet's velocities from their last transforms.
void drive_proxies(PhysicsState& state, double t);
// One fixed step (drive_proxies, world step, collect_contacts, release clearances).
void step(PhysicsState& state);
struct Connection;
// Steps until the time reaches frame_t (to within half a step) and merges the frame's contacts.
// Each connection of `schedule` is made before the step that starts at its time rounded to the
// step (so one at a frame's time opens the next frame), in the schedule's order.
std::vector<ContactEvent> advance_frame(PhysicsState& state, double frame_t,
                                        std::span<const Connection> schedule = {});

double time(const PhysicsState& state);
long step_count(const PhysicsState& state);
const PhysicsModel& model(const PhysicsState& state);
int body_count(const PhysicsState& state);
int body_index(const PhysicsState& state, std::string_view name);  // throws when unknown
BodyState body_state(const PhysicsState& state, int body);
// What touched at the last substep (sorted by pair).
const std::vector<Contact>& touching(const PhysicsState& state);
// Every object's name, by object id (contact.h's numbering).
const std::vector<std::string>& object_names(const PhysicsState& state);

// Sticky hands (thesis 7.2.2): the body follows the bodypart exactly, `offset` (the body's pose
// in the bodypart's frame; absent: where it is now) from it, its collisions with the holder off.
struct Grasp {
  std::string body;
  std::string actor;
  std::string bodypart;
  std::optional<Transform> offset;
};
void grasp(PhysicsState& state, const Grasp& g);
// The held body leaves with the bodypart's linear and angular velocity at this instant (the
// drive's, central-differenced), and ignores the releasing actor until its bounding box, widened
// by kReleaseClearance, is clear of the releasing bodypart's (a follow-through never touches it).
inline constexpr double kReleaseClearance = 0.05;  // m
void release(PhysicsState& state, std::string_view body);
// A grasp or release the loop makes at time t (a hand-over: a release, then a grasp at one t).
enum class ConnectionKind { kGrasp, kRelease };
struct Connection {
  double t = 0.0;
  ConnectionKind kind = ConnectionKind::kGrasp;
  Grasp grasp;  // kRelease reads only its body
};

// The holder of a body, if held: (actor, bodypart).
std::optional<std::pair<int, int>> holder(const PhysicsState& state, int body);

// What triggers do to a free (not held) body; each wakes it. Velocities in m/s and rad/s; the
// impulse in N s at a world point.
void set_body_velocity(PhysicsState& state, int body, const Vec3& linear, const Vec3& angular);
void apply_impulse(PhysicsState& state, int body, const Vec3& impulse, const Vec3& point);
// A free body moved kinematically from where it is now through `points` (world) at `speed`
// m/s, its orientation kept: each substep it is placed on the polyline at the step's end with
// the velocity that takes it there (so it pushes what it meets as a moving body would), gravity
// and contacts moving it not at all; at the last point it is dynamic again, at rest.
void move_body(PhysicsState& state, int body, std::span<const Vec3> points, double speed);
// Metres from a world point to the body's surface, negative inside (a grasp's tolerance test:
// the palm within a few centimetres of the body).
double surface_distance(const PhysicsState& state, int body, const Vec3& point);

}  // namespace shaker::physics
