#include "render/segments.h"

#include "core/error.h"
#include "core/json_text.h"

namespace shaker::render {

const char* segment_kind_name(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::kFloor:
      return "floor";
    case SegmentKind::kBodypart:
      return "bodypart";
    case SegmentKind::kRigidBody:
      return "rigid_body";
    case SegmentKind::kProp:
      return "prop";
  }
  return "?";
}

std::string figure_entity(const Figure& f, const char* kind, int index) {
  return f.entity.empty() ? std::string(kind) + " " + std::to_string(index + 1) : f.entity;
}

SegmentTable segment_table(const DrawList& list) {
  SegmentTable t;
  t.segments.push_back({0, "floor", "", SegmentKind::kFloor});
  auto add_figures = [&](const std::vector<Figure>& figures, const char* what, SegmentKind kind) {
    for (int i = 0; i < int(figures.size()); ++i) {
      const Figure& f = figures[i];
      if (f.model == nullptr)
        throw Error(std::string(what) + " " + std::to_string(i) + " has no model");
      if (kind == SegmentKind::kBodypart) t.first_actor_id.push_back(int(t.segments.size()));
      for (const Bodypart& b : f.model->bodyparts()) {
        t.segments.push_back({int(t.segments.size()), figure_entity(f, what, i), b.name, kind});
      }
    }
  };
  add_figures(list.actors, "actor", SegmentKind::kBodypart);
  add_figures(list.bodies, "body", SegmentKind::kRigidBody);
  for (int i = 0; i < int(list.solids.size()); ++i) {
    const Solid& s = list.solids[i];
    t.segments.push_back({int(t.segments.size()),
                          s.entity.empty() ? "solid " + std::to_string(i + 1) : s.entity, "",
                          s.rigid_body ? SegmentKind::kRigidBody : SegmentKind::kProp});
  }
  if (t.segments.size() > 65536) {
    throw Error("ground truth: " + std::to_string(t.segments.size() - 1) +
                " segments do not fit 16-bit ids (at most 65535)");
  }
  return t;
}

void check_segments(const SegmentTable& table, const DrawList& list, int frame) {
  const SegmentTable now = segment_table(list);
  if (now.segments.size() == table.segments.size()) {
    bool same = true;
    for (size_t i = 0; i < now.segments.size() && same; ++i) {
      const Segment &a = now.segments[i], &b = table.segments[i];
      same = a.entity == b.entity && a.bodypart == b.bodypart && a.kind == b.kind;
    }
    if (same) return;
  }
  throw Error("frame " + std::to_string(frame) +
              ": ground truth needs the same actors, bodies and solids in every frame (segment ids "
              "are fixed over a run), but this frame's differ from the first frame's");
}

std::string segments_json(const SegmentTable& table) {
  std::string out = "{\"segments\": [\n";
  for (size_t i = 0; i < table.segments.size(); ++i) {
    const Segment& s = table.segments[i];
    out += "  {\"id\": " + std::to_string(s.id) + ", \"entity\": " + json_string(s.entity) +
           ", \"bodypart\": " + (s.bodypart.empty() ? "null" : json_string(s.bodypart)) +
           ", \"kind\": " + json_string(segment_kind_name(s.kind)) + "}" +
           (i + 1 < table.segments.size() ? ",\n" : "\n");
  }
  return out + "]}\n";
}

}  // namespace shaker::render
