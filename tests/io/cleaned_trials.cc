#include "cleaned_trials.h"

#include "edited_trials.h"
#include "skeleton/humanoid.h"

namespace shaker::test {

std::optional<CleanedCapture> cleaned_shared_trial(const std::string& trial, double fps) {
  if (!shared_trials_present()) return std::nullopt;
  const CharacterModel& h = humanoid();
  ImportOptions o;
  o.fps = fps;
  o.source_fps = shared_trial_fps(trial);
  CleanedCapture out{import_bvh(shared_trial(trial), h, o), {}};
  out.cleaned = clean_plants(h, out.imported.frames, out.imported.footsteps, 2);
  return out;
}

}  // namespace shaker::test
