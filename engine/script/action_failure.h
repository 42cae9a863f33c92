// An action of a script that failed its goal in the world (motion::ActionFailed, such as a catch
// out of reach), as the director reports it: which action of the script it was, so that the
// scene's loop can tell the triggers (`action-failed`) and carry on without it.
#pragma once

#include <string>

#include "core/error.h"

namespace shaker::script {

class ActionFailure : public Error {
 public:
  ActionFailure(std::string actor, int action, std::string model, const std::string& message)
      : Error(message), actor_(std::move(actor)), action_(action), model_(std::move(model)) {}
  const std::string& actor() const { return actor_; }  // the script's actor's name
  int action() const { return action_; }               // its index in the script's level 0
  const std::string& model() const { return model_; }

 private:
  std::string actor_;
  int action_;
  std::string model_;
};

}  // namespace shaker::script
