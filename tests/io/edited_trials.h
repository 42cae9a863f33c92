// The shared CMU trials (SHAKER_SHARED_DIR/mocap/cmu, read in place, never copied) and edits of
// them made in memory, to reproduce the faults of trials outside the shared set: End Sites
// zeroed as a re-export writes them, a synthetic rest frame put in front, frames dropped.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/bvh.h"

namespace shaker::test {

std::filesystem::path shared_cmu_dir();
// Every .bvh file of the shared set, sorted; empty when the folder is absent.
std::vector<std::string> shared_trials();
bool shared_trials_present();
// Reads TRIAL.bvh of the shared set ("07_01").
BvhMotion shared_trial(const std::string& trial);
// The import options a shared trial needs (16_01's header says 30 fps; the capture is 120).
double shared_trial_fps(const std::string& trial);

// Every End Site offset set to zero.
void zero_end_sites(BvhMotion& motion);
// Frame `frame` removed.
void drop_frame(BvhMotion& motion, int frame);
// A frame put in front of frame 0: the root where frame 0 has it, turned by root_turn degrees
// about Y, every other rotation channel zero (a rest pose).
void prepend_rest_frame(BvhMotion& motion, double root_turn_degrees);

}  // namespace shaker::test
