// The failure of an action that is well formed but cannot meet its goal in the world as it
// stands (a catch whose body never comes within reach in time): not bad input, so the director
// can treat it as the scene's `action-failed` event and take a trigger's alternative, where an
// ordinary shaker::Error stops the run.
#pragma once

#include <string>

#include "core/error.h"

namespace shaker::motion {

class ActionFailed : public Error {
 public:
  ActionFailed(std::string model, const std::string& message)
      : Error(model + ": " + message), model_(std::move(model)) {}
  const std::string& model() const { return model_; }

 private:
  std::string model_;
};

}  // namespace shaker::motion
