#include "clip/composite.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace shaker {

namespace {

std::string interval_text(const TimeInterval& iv) {
  return "[" + format_number(iv.start) + ", " + format_number(iv.end) + "] s";
}

// Fills in source and start, and checks everything that concerns the segment alone.
void resolve_segment(const CharacterModel& m, int i, CompositeSegment& s) {
  const std::string what = "composite: segment " + std::to_string(i);
  if (!s.clip) throw Error(what + " has no operand clip");
  if (&s.clip->model() != &m) throw Error(what + "'s operand animates another character model");
  if (s.groups == kNoGroups) throw Error(what + " supplies no bodypart-groups");
  if ((s.groups & ~m.all_groups()) != 0)
    throw Error(what + " names bodypart-groups " + m.class_name() + " lacks");
  if (s.level < 0 || s.level >= kMaxCompositeLevels)
    throw Error(what + "'s level must lie in [0, " + std::to_string(kMaxCompositeLevels) +
                "), found " + std::to_string(s.level));
  const TimeInterval src = s.source.value_or(s.clip->interval());
  if (!std::isfinite(src.start) || !std::isfinite(src.end) || !(src.end > src.start))
    throw Error(what + "'s source " + interval_text(src) + " must be finite and non-empty");
  s.source = src;
  s.start = s.start.value_or(src.start);
  const TimeInterval at = s.placement();
  if (!std::isfinite(at.start) || !std::isfinite(at.end) || !(at.end > at.start))
    throw Error(what + "'s placement " + interval_text(at) + " must be finite and non-empty");
  for (double u : {src.start, 0.5 * (src.start + src.end), src.end}) {
    const GroupSet missing = s.groups & ~s.clip->defined_groups(u);
    if (missing != kNoGroups)
      throw Error(what + "'s operand does not define bodypart-group(s) " +
                  group_set_names(m, missing) + " at t=" + format_number(u) + " s of its source " +
                  interval_text(src));
  }
}

}  // namespace

TimeInterval CompositeSegment::placement() const {
  const TimeInterval src = source.value_or(clip ? clip->interval() : TimeInterval{});
  const double at = start.value_or(src.start);
  // Placed where its source lies: exactly there (at + duration may miss the end by an ulp, and
  // a neighbour starting at that end would overlap it).
  if (at == src.start) return src;
  return {at, at + src.duration()};
}

ClipComposite::ClipComposite(const CharacterModel& model, std::vector<CompositeSegment> segments)
    : ClipComposite(model, std::move(segments), 0) {}

ClipComposite::ClipComposite(const CharacterModel& model, std::vector<CompositeSegment> segments,
                             size_t resolved)
    : Clip(model), segments_(std::move(segments)) {
  for (size_t i = resolved; i < segments_.size(); ++i) resolve_segment(model, int(i), segments_[i]);
  index_segments();
}

void ClipComposite::index_segments() {
  const CharacterModel& m = model();
  offsets_.resize(segments_.size());
  interval_ = {0.0, 0.0};
  for (int i = 0; i < int(segments_.size()); ++i) {
    const CompositeSegment& s = segments_[i];
    const TimeInterval at = s.placement();
    offsets_[i] = s.source->start - at.start;
    interval_ =
        i == 0 ? at
               : TimeInterval{std::min(interval_.start, at.start), std::max(interval_.end, at.end)};
    for (int g = 0; g < m.group_count(); ++g) {
      if (!has_group(s.groups, g)) continue;
      auto& levels = levels_[g];
      if (int(levels.size()) <= s.level) levels.resize(s.level + 1);
      levels[s.level].push_back({at.start, at.end, i});
    }
  }
  for (int g = 0; g < m.group_count(); ++g) {
    for (int l = 0; l < int(levels_[g].size()); ++l) {
      auto& es = levels_[g][l];
      std::sort(es.begin(), es.end(), [](const Entry& a, const Entry& b) {
        return a.start < b.start || (a.start == b.start && a.segment < b.segment);
      });
      for (size_t k = 1; k < es.size(); ++k) {
        if (es[k].start < es[k - 1].end)
          throw Error("composite: segments " + std::to_string(es[k - 1].segment) + " and " +
                      std::to_string(es[k].segment) + " overlap on bodypart-group " +
                      m.group_name(g) + " at level " + std::to_string(l) + " (" +
                      interval_text({es[k - 1].start, es[k - 1].end}) + " and " +
                      interval_text({es[k].start, es[k].end}) + ")");
      }
    }
  }
}

ClipComposite::Playing ClipComposite::playing(int group, double t, const BelowLevels* below) const {
  const auto& levels = levels_[group];
  int top = int(levels.size()) - 1;
  if (below && below->level[group] >= 0) top = std::min(top, below->level[group] - 1);
  for (int l = top; l >= 0; --l) {
    const std::vector<Entry>& es = levels[l];
    if (es.empty()) continue;
    // The last entry starting at or before t: at an instant two abutting segments share, the
    // later one.
    const auto after = std::upper_bound(es.begin(), es.end(), t,
                                        [](double v, const Entry& e) { return v < e.start; });
    const Entry* e = after == es.begin() ? nullptr : &*(after - 1);
    double at = t;
    if (l == 0) {
      // The base holds: the first segment's start before it, an earlier one's end in a gap.
      if (!e) e = &es.front();
      at = std::clamp(t, e->start, e->end);
    } else if (!e || t > e->end) {
      continue;
    }
    const TimeInterval& src = *segments_[e->segment].source;
    return {e->segment, std::clamp(at + offsets_[e->segment], src.start, src.end)};
  }
  return {};
}

GroupSet ClipComposite::defined_groups(double t, const BelowLevels* below) const {
  GroupSet defined = kNoGroups;
  for (int g = 0; g < model().group_count(); ++g) {
    if (playing(g, t, below).segment >= 0) defined |= group_bit(g);
  }
  return defined;
}

void ClipComposite::evaluate(double t, GroupSet groups, Pose& out, const BelowLevels* below) const {
  // One operand evaluation per (segment, operand time), all resolved before anything is written.
  struct Call {
    int segment = 0;
    double time = 0.0;
    GroupSet groups = kNoGroups;
  };
  std::array<Call, kMaxGroups> calls;
  int n = 0;
  GroupSet found = kNoGroups;
  for (int g = 0; g < model().group_count(); ++g) {
    if (!has_group(groups, g)) continue;
    const Playing p = playing(g, t, below);
    if (p.segment < 0) continue;
    found |= group_bit(g);
    int c = 0;
    while (c < n && !(calls[c].segment == p.segment && calls[c].time == p.time)) ++c;
    if (c == n) calls[n++] = {p.segment, p.time, kNoGroups};
    calls[c].groups |= group_bit(g);
  }
  require_groups(groups, found, t);
  for (int c = 0; c < n; ++c)
    segments_[calls[c].segment].clip->evaluate(calls[c].time, calls[c].groups, out, below);
}

int ClipComposite::segment_at(int group, double t, const BelowLevels* below) const {
  if (group < 0 || group >= model().group_count())
    throw Error("composite: no bodypart-group " + std::to_string(group) + " in " +
                model().class_name());
  return playing(group, t, below).segment;
}

BelowLevels ClipComposite::top_levels() const {
  BelowLevels top;
  for (int g = 0; g < model().group_count(); ++g) top.level[g] = int(levels_[g].size());
  return top;
}

int ClipComposite::next_free_level(GroupSet groups) const {
  int level = 0;
  for (int g = 0; g < model().group_count(); ++g) {
    if (has_group(groups, g)) level = std::max(level, int(levels_[g].size()));
  }
  return level;
}

CompositePtr ClipComposite::with_segment(CompositeSegment segment) const {
  return with_segments(std::span<const CompositeSegment>(&segment, 1));
}

CompositePtr ClipComposite::with_segments(std::span<const CompositeSegment> segments) const {
  std::vector<CompositeSegment> all;
  all.reserve(segments_.size() + segments.size());
  all.insert(all.end(), segments_.begin(), segments_.end());
  all.insert(all.end(), segments.begin(), segments.end());
  // Not make_shared: the constructor that skips the segments checked already is private.
  return CompositePtr(new ClipComposite(model(), std::move(all), segments_.size()));
}

CompositePtr make_composite(const CharacterModel& model, std::vector<CompositeSegment> segments) {
  return std::make_shared<const ClipComposite>(model, std::move(segments));
}

}  // namespace shaker
