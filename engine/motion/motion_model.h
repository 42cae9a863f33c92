// The motion-model API (thesis 5.3.1): a stateless generator for one kind of action. Each model
// is one file under motion/models/ and one row of the table in motion/registry.cc (its factory,
// its style requirements, its parameter declarations, its goals with their tolerances, its
// achieve-goal and release-goal key-times) — adding a model touches no other model.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "motion/action.h"
#include "style/style_validator.h"

namespace shaker::motion {

// A goal as the model declares it, for `shaker describe` and the tests.
struct GoalDecl {
  std::string name;
  GoalKind kind = GoalKind::kPosition;
  std::string summary;
  std::string key_time;    // when it is achieved
  double tolerance = 0.0;  // metres or radians
};

class MotionModel;

struct MotionModelEntry {
  std::string name;
  std::string summary;
  MotionModelRequirements requirements;  // what every style of the model has
  std::vector<ParameterDecl> parameters;
  std::vector<GoalDecl> goals;
  std::string achieve_goal;  // key-time names (thesis 5.1.1.2, used by transitions)
  std::string release_goal;
  std::string align_key_time;  // where base motions are aligned (motion/prepared_style.h)
  // How transitions into the model are timed and shaped unless its style or the script says
  // otherwise (thesis 6.1.3.2, 6.1.4.3: best and warp-named are what its models use).
  TransitionDuration transition_duration = TransitionDuration::kProportional;
  TransitionGeometry transition_geometry = TransitionGeometry::kBest;
  TransitionResolve transition_resolve = TransitionResolve::kMean;
  std::unique_ptr<MotionModel> (*factory)() = nullptr;
};

class MotionModel {
 public:
  virtual ~MotionModel() = default;
  virtual const MotionModelEntry& entry() const = 0;

  // Every finding before any work is done: the generic ones (missing inputs, a style of
  // another model, unknown parameter names with the closest valid one, values outside a
  // refusing range, clamps as notes) and then the model's own.
  std::vector<Finding> validate(const ActionInputs& in) const;
  // Validates, throws shaker::Error with every error finding, then runs the model.
  MotionModelOutput execute(const ActionInputs& in) const;

  // The value of every parameter: explicit, else the style's default, else the model's.
  std::vector<BoundParameter> bind(const ActionInputs& in) const;

 protected:
  // The model's default for a parameter the style leaves free, from the base motions.
  virtual ParameterValue model_default(const ParameterDecl& decl, const ActionInputs& in) const = 0;
  virtual void validate_model(const ActionInputs& in, std::vector<Finding>& findings) const;
  virtual MotionModelOutput run(const ActionInputs& in,
                                std::vector<BoundParameter> parameters) const = 0;
};

// The registered models, in table order.
std::span<const MotionModelEntry> motion_models();
// nullptr when absent.
const MotionModelEntry* find_motion_model(std::string_view name);
// Throws "unknown motion model 'X', did you mean 'Y'?" when absent.
const MotionModelEntry& motion_model_entry(std::string_view name);
// Registers every model's style requirements with the style validator (idempotent).
void register_style_requirements();

// A bound parameter by name; throws when absent (a model asking for what it did not declare).
const BoundParameter& bound(std::span<const BoundParameter> parameters, std::string_view name);

}  // namespace shaker::motion
