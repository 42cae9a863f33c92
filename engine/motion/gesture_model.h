// A table-driven gesture model (thesis appendix B, 8.1.2: "a simple gestural motion model in
// about an hour"): one base motion per style, performed as motion/gesture.h performs it —
// mirrored to the action's side, retimed, placed in the actor's frame and fitted to its stance —
// with at most one timing parameter, which either stretches a hold between two key-times or
// repeats the cycle the base motion performs between them (motion/gesture_repeat.h). A gesture
// is one row: its name and summary, key-time names, achieve- and release-goal, whether it is
// performed with a hand or a foot (the other side mirrors the base motion), its timing parameter
// and its goals. Each goal is a handle at a key-time where the style's base motion puts it — a
// point of the world (a stomping foot's strike) or of the actor's own body (the palms on the
// hips) — so every style declares the same goals and the metrics check them.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "motion/motion_model.h"

namespace shaker::motion {

enum class GestureSide {
  kNone,  // both sides together (a shrug): no side parameter, never mirrored
  kHand,  // a `hand` parameter, left|right
  kFoot,  // a `foot` parameter, left|right
};

enum class GestureTiming {
  kNone,
  kHold,    // a duration (seconds) between two key-times; shorter than authored is steadied
  kRepeat,  // a whole number of cycles between two key-times
  kCycles,  // a duration (seconds) filled with whole cycles, each stretched to fit (a sway)
};

struct GestureTimingDecl {
  GestureTiming kind = GestureTiming::kNone;
  std::string parameter{};  // "hold-duration", "repetitions"
  std::string summary{};
  std::string from{}, to{};  // key-time names
  double max = 10.0;         // seconds or cycles (at least 0 s, 1 cycle)
};

struct GestureGoalDecl {
  std::string name{};
  std::string handle{};     // a handle; for a sided gesture as performed on the right
  std::string on{};         // "": a world point; else a bodypart (right side) the handle is on
  std::string key_time{};   // when it is achieved
  double tolerance = 0.01;  // metres
  bool floor = false;       // a world point at the handle's rest height (on the floor)
  std::string summary{};
};

struct GestureMotion;

// What a row adds of its own (fist-shake's aim at a target): parameters with their defaults, the
// goals they promise, and a step that deforms the performed gesture and adds those goals.
struct GestureSpecial {
  std::vector<ParameterDecl> parameters{};
  std::vector<GoalDecl> goals{};
  ParameterValue (*model_default)(const ParameterDecl&, const ActionInputs&) = nullptr;
  void (*finish)(const ActionInputs&, std::span<const BoundParameter>, GestureMotion&,
                 MotionModelOutput&) = nullptr;
};

struct GestureRow {
  std::string name{};
  std::string summary{};
  std::vector<std::string> key_times{};
  std::string achieve_goal{}, release_goal{};
  GestureSide side = GestureSide::kNone;
  std::string side_summary{};
  GestureTimingDecl timing{};
  std::vector<GestureGoalDecl> goals{};
  GestureSpecial special{};
};

// The registry entry of a gesture: its declarations from the row, `factory` its own.
MotionModelEntry gesture_entry(const GestureRow& row, std::unique_ptr<MotionModel> (*factory)());

// A model performing `row`; `entry` is the model's registry function (entry() is its result).
std::unique_ptr<MotionModel> make_gesture_model(const GestureRow& row, MotionModelEntry (*entry)());

}  // namespace shaker::motion
