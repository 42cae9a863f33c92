// Running a scene: actors directed in coordination order, `after` waits, references read from
// the other actors' final-cuts.
#include "scene/run_scene.h"

#include <gtest/gtest.h>

#include "scene/scene_file.h"
#include "skeleton/humanoid.h"

namespace shaker::scene {
namespace {}  // namespace
}  // namespace shaker::scene
