// The passes retarget() places the frames in (io/retarget.h): the floor pass's shifts of each
// foot's recorded points, then every frame placed in order, once with each planted frame's sole
// corrected and again with the corrections eased in and out around the plants.
#pragma once

#include <array>
#include <vector>

#include "io/footsteps.h"
#include "io/frame_placement.h"
#include "io/retarget.h"
#include "io/source_pose.h"

namespace shaker {

// How far each foot's recorded points are moved so that both feet's floors are one, per foot,
// and the source's plants.
struct FloorPass {
  std::array<double, 2> heel{}, ball{};
  std::vector<FootPlant> plants;
};

// Per foot and frame, how far a sole is raised: its ankle's and its ball goal's.
struct SoleRaise {
  std::array<std::vector<double>, 2> ankle, ball;
};

// What the placement kept of each frame leaves for after the passes: how far the limits moved
// each bodypart, the wanted rotation of each calibrated leaf, and each foot's pitch
// (FramePlacement::foot_turn) after it.
struct PlacedFrames {
  PlacedFrames(int frames, int n, size_t leaves)
      : bodyparts(n),
        moved(size_t(frames) * n),
        wanted(leaves, std::vector<Quat>(frames)),
        turn(frames) {}
  const double* moved_at(int f) const { return moved.data() + size_t(f) * bodyparts; }

  int bodyparts;
  std::vector<double> moved;                // frame-major
  std::vector<std::vector<Quat>> wanted;    // per calibrated leaf, per frame
  std::vector<std::array<double, 2>> turn;  // per frame, per foot
};

// A pass placing frames in order, each with given sole raises, into out and placed.
struct FramePass {
  const std::array<std::vector<char>, 2>& planted;
  const SourceFeet& feet;
  const FloorPass& shift;
  const std::vector<int>& needed;
  const std::vector<int>& leaves;
  SourcePoser& source;
  FramePlacement& place;
  PlacedFrames& placed;
  Retargeted& out;

  // Places frame f (after f - 1) with the raises eased; each planted foot's own goes to raised.
  void place_at(int f, const SoleRaise& eased, SoleRaise& raised);

  // Would frame f be placed as the first pass placed it: no raise eased there, and the feet
  // pitched (in the frame before) as the first pass had them?
  bool same_as_first(int f, const SoleRaise& eased,
                     const std::vector<std::array<double, 2>>& first_turn) const;

  // Every one of `frames` frames at `fps`, twice: once for each planted frame's sole
  // correction, then with the corrections eased in and out around the plants (only this
  // placement is kept; without plants the first is). The second places again only the frames
  // the eases reach, and those after them until the feet's pitch is the first pass's again: the
  // rest it would place as the first did.
  void place_all(int frames, double fps);
};

}  // namespace shaker
