#include "io/frame_passes.h"

#include <algorithm>
#include <cmath>

namespace shaker {

void FramePass::place_at(int f, const SoleRaise& eased, SoleRaise& raised) {
  source.pose(f, needed, false);
  for (int s = 0; s < 2; ++s) {
    place.planted[s] = planted[s][f];
    place.ease_raise[s] = eased.ankle[s][f];
    place.ease_ball_raise[s] = eased.ball[s][f];
  }
  const size_t n = place.moved.size();
  out.frames.root[f] = place.place_frame(source, feet, out.frames.rotations.data() + f * n);
  std::copy(place.moved.begin(), place.moved.end(), placed.moved.begin() + f * n);
  for (size_t i = 0; i < leaves.size(); ++i) placed.wanted[i][f] = place.wanted[leaves[i]];
  placed.turn[f] = place.foot_turn;
  for (int s = 0; s < 2; ++s) {
    raised.ankle[s][f] = place.planted_raise[s];
    raised.ball[s][f] = place.planted_ball_raise[s];
    out.source_heel[s][f] = source.position[feet.heel[s]] + Vec3(0, shift.heel[s], 0);
    out.source_ball[s][f] = source.position[feet.ball[s]] + Vec3(0, shift.ball[s], 0);
  }
}

bool FramePass::same_as_first(int f, const SoleRaise& eased,
                              const std::vector<std::array<double, 2>>& first_turn) const {
  for (int s = 0; s < 2; ++s) {
    if (eased.ankle[s][f] != 0.0 || eased.ball[s][f] != 0.0) return false;
    if (f > 0 && place.foot_turn[s] != first_turn[f - 1][s]) return false;
  }
  return true;
}

void FramePass::place_all(int frames, double fps) {
  SoleRaise none;
  for (int s = 0; s < 2; ++s) none.ankle[s] = none.ball[s] = std::vector<double>(frames);
  SoleRaise first_raise = none;
  for (int f = 0; f < frames; ++f) place_at(f, none, first_raise);
  if (shift.plants.empty()) return;
  const int ease = std::max(1, int(std::lround(kSoleEase * fps)));
  SoleRaise eased, unused = none;
  for (int s = 0; s < 2; ++s) {
    eased.ankle[s] = eased_sole_raise(planted[s], first_raise.ankle[s], ease);
    eased.ball[s] = eased_sole_raise(planted[s], first_raise.ball[s], ease);
  }
  const std::vector<std::array<double, 2>> first_turn = placed.turn;
  place.foot_turn = {};
  for (int f = 0; f < frames; ++f) {
    if (same_as_first(f, eased, first_turn)) {
      place.foot_turn = first_turn[f];
      continue;
    }
    place_at(f, eased, unused);
  }
}

}  // namespace shaker
