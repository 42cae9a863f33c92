// Shared CMU trials imported and cleaned as `import-bvh --clean` does it, for the tests of the
// clean's stages that hold a case of a trial (tests/io/edited_trials.h reads them in place).
#pragma once

#include <optional>
#include <string>

#include "io/import_bvh.h"
#include "io/pin_plants.h"

namespace shaker::test {

struct CleanedCapture {
  ImportedMotion imported;  // the import at the rate asked for
  CleanedPlants cleaned;    // its clean on two threads
};

// TRIAL ("06_14") imported at `fps` and cleaned; nullopt when the shared set is absent.
std::optional<CleanedCapture> cleaned_shared_trial(const std::string& trial, double fps);

}  // namespace shaker::test
