// Pose distance (thesis 4.4, eq. 4.17): the mass displacement between two poses, per bodypart
// its mass times the RMS displacement of its points (m · sqrt(E_dm / m), E_dm the integral of
// rho |x − x̄|² computed from the mass tensor), summed over bodyparts. Per bodypart-group, the
// "own muscles" variant of 6.1.3.4 measures each group's bodyparts in the frame of the group's
// parent bodypart, so motion induced by the groups above it does not count. Units: kg·m
// (a rigid translation of the whole 75 kg humanoid by d metres is 75·d).
#pragma once

#include <span>

#include "skeleton/character_model.h"

namespace shaker::ik {

// Whole-body distance between poses a and b (symmetric, zero for equal poses). Both throw
// shaker::Error for a pose with non-finite values.
double pose_distance(const CharacterModel& model, const Pose& a, const Pose& b);

// Per-group own-muscles distances; out must hold model.group_count() values.
void group_pose_distances(const CharacterModel& model, const Pose& a, const Pose& b,
                          std::span<double> out);

// Mass displacement of one bodypart between two placements of its frame (the core of both).
double bodypart_displacement(const Bodypart& bodypart, const Transform& a, const Transform& b);

}  // namespace shaker::ik
