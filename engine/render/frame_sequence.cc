#include "render/frame_sequence.h"

#include <cmath>

#include "core/error.h"

namespace shaker::render {

void validate(const FrameSequence& seq) {
  if (seq.frame_count < 1) {
    throw Error("a frame sequence needs at least one frame, found " +
                std::to_string(seq.frame_count));
  }
  if (!(seq.fps > 0.0 && seq.fps <= 1000.0)) {
    throw Error("frame rate must lie in (0, 1000] frames per second, found " +
                std::to_string(seq.fps));
  }
  if (!seq.frame) throw Error("a frame sequence needs a frame function");
}

DrawList frame_at(const FrameSequence& seq, int i) {
  DrawList d = seq.frame(i);
  if (d.frame_number == 0 && d.time == 0.0) {
    d.frame_number = i;
    d.time = i / seq.fps;
  }
  return d;
}

SequenceFraming::SequenceFraming(const FrameSequence& seq, const Camera& camera) : camera_(camera) {
  if (camera.mode == CameraMode::kFixed) return;
  for (int i = 0; i < seq.frame_count; ++i) {
    const Bounds b = camera_framing(camera, frame_at(seq, i));
    all_.add(b);
    radius_ = std::max(radius_, b.radius());
  }
}

Bounds SequenceFraming::framing(const DrawList& list) const {
  if (camera_.mode == CameraMode::kFrameAll) return all_;
  if (camera_.mode == CameraMode::kFrameActor) {
    const Bounds b = camera_framing(camera_, list);
    if (b.empty()) return b;
    // A box whose bounding sphere has the sequence's largest radius, about this frame's centre.
    const double half = radius_ / std::sqrt(3.0);
    Bounds out;
    out.add(b.centre(), half);
    return out;
  }
  return camera_framing(camera_, list);
}

}  // namespace shaker::render
