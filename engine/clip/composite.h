// Clip-composite (thesis 4.3.5, 7.1.2, A.8): the timeline into which every motion of one actor
// is spliced, its rough-cut. Per bodypart-group an array of layers (level 0 the base); each
// layer a time-ordered sequence of non-overlapping segments. A segment is part of an operand
// clip placed on the composite's timeline, supplying a set of groups at one level. Segues go on
// their predecessor's level; a layer goes above what it covers (next_free_level); transitions
// and resumptions are segments of their own (a clip-transition reading its neighbours), so
// segments of one level may abut.
//
// Evaluation at t, per requested group g: the highest level (below below->level[g] when given;
// -1 means no limit) with a segment on g whose placement contains t. Placements are closed
// intervals; where two segments of a level abut, the later one plays at the shared instant. A
// layer shows only while it plays; then the levels beneath come through again. The base level
// holds: once g has a base segment it is defined at every t — in a gap between base segments it
// holds the earlier one's end, before the first base segment that segment's start, after the
// last its end (the thesis' timeline has no gaps once motion exists; the actor stands in its
// first action's starting pose until it begins). A group with no base segment is defined only
// while a layer on it plays; a group with no segment, never.
//
// Immutable like every clip. A composite is built from a list of segments (make_composite),
// and with_segment returns a new composite that shares every operand with the old one (copying
// only the list: pointers and a few numbers per segment), which is how a director adds one
// action after another to each actor's rough-cut. Why a value list and no mutable timeline:
// a clip that changed under the expressions holding it would break the immutability the
// constraint engine and the cheap rebuilding of motion models rely on (architecture.md).
//
// Layering a blend or differential (thesis 7.1.2, 10.8): a layered clip-mix reads the whole
// rough-cut beneath it. A clip cannot contain itself, so the mix reads the composite as it stood
// before the layer went in, with below_first = that composite's top_levels(); the new composite
// adds the mix on a level at or above those levels. Evaluating the new composite reaches the mix,
// which reads the old composite — a finite chain, never a cycle. Since the thesis adds every
// motion beneath a layer before the layer (7.1.2, practice 1), the old composite holds all of
// it, and its top levels bound the read exactly as the thesis' self-reference did.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "clip/clip.h"

namespace shaker {

// Layer levels a composite accepts, per group: far more than any script stacks.
inline constexpr int kMaxCompositeLevels = 64;

struct CompositeSegment {
  CompositeSegment() = default;
  CompositeSegment(ClipPtr clip, GroupSet groups, int level = 0,
                   std::optional<TimeInterval> source = std::nullopt,
                   std::optional<double> start = std::nullopt)
      : clip(std::move(clip)), groups(groups), level(level), source(source), start(start) {}

  ClipPtr clip;                 // the operand
  GroupSet groups = kNoGroups;  // the bodypart-groups this segment supplies
  int level = 0;                // 0: the base (segues); above: layers
  // The part of the operand used, in the operand's own time; unset: its whole interval(). It
  // may reach past the operand's interval, where the operand holds its nearest end.
  std::optional<TimeInterval> source;
  // Where source->start lands on the composite's timeline; unset: at source->start (the
  // operand's times are the composite's).
  std::optional<double> start;

  // On the composite's timeline (source and start resolved).
  TimeInterval placement() const;
};

class ClipComposite final : public Clip {
 public:
  // Throws shaker::Error, naming the segment by its index in `segments`, for a null operand or
  // one of another character model, an empty group set or one naming groups the model lacks, a
  // level outside [0, kMaxCompositeLevels), a non-finite or empty (end <= start) source or
  // placement, an operand that does not define the segment's groups over its source (checked at
  // its start, middle and end), and two segments overlapping on a group at one level.
  ClipComposite(const CharacterModel& model, std::vector<CompositeSegment> segments);

  // [earliest placement start, latest placement end]; [0, 0] when empty.
  TimeInterval interval() const override { return interval_; }
  GroupSet defined_groups(double t, const BelowLevels* below = nullptr) const override;
  // Allocates nothing. Groups playing the same segment at the same operand time are read from it
  // in one evaluation; `below` is passed on to the operands.
  void evaluate(double t, GroupSet groups, Pose& out,
                const BelowLevels* below = nullptr) const override;

  // The segments in the order given, each with source and start filled in.
  const std::vector<CompositeSegment>& segments() const { return segments_; }
  // The index into segments() of the segment playing `group` at t (holding included), or -1.
  int segment_at(int group, double t, const BelowLevels* below = nullptr) const;

  // Per group of the model, the number of levels in use (its highest level + 1, 0 for a group
  // with no segment); -1 past the model's groups. What a mix layered over this composite reads
  // it below (thesis TopLayerList): everything in it now, whatever is added later.
  BelowLevels top_levels() const;
  // The lowest level at which a layer over `groups` shadows every level in use on them.
  int next_free_level(GroupSet groups) const;

  // A new composite with these segments added (indices continue after the existing ones),
  // sharing every operand with this one. Throws as the constructor does.
  std::shared_ptr<const ClipComposite> with_segment(CompositeSegment segment) const;
  std::shared_ptr<const ClipComposite> with_segments(
      std::span<const CompositeSegment> segments) const;

 private:
  // One segment's placement on one group's level, for lookup.
  struct Entry {
    double start = 0.0, end = 0.0;
    int segment = 0;
  };
  // What plays a group at t: which segment, at which operand time.
  struct Playing {
    int segment = -1;
    double time = 0.0;
  };
  // The first `resolved` segments come from a composite, resolved and checked already.
  ClipComposite(const CharacterModel& model, std::vector<CompositeSegment> segments,
                size_t resolved);
  Playing playing(int group, double t, const BelowLevels* below) const;
  void index_segments();

  std::vector<CompositeSegment> segments_;
  std::vector<double> offsets_;  // per segment: operand time − composite time
  // Per group, per level, the entries by start time.
  std::array<std::vector<std::vector<Entry>>, kMaxGroups> levels_;
  TimeInterval interval_;
};

using CompositePtr = std::shared_ptr<const ClipComposite>;

// An empty composite (the rough-cut of an actor before its first action) has no segments.
CompositePtr make_composite(const CharacterModel& model,
                            std::vector<CompositeSegment> segments = {});

}  // namespace shaker
