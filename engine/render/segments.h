// Segment ids (issue 18): every pixel of DIR/<camera>/segment_NNNNNN.png holds the id of the
// surface seen there. 0 is the floor (and nothing: depth 0 tells the two apart); then, in the
// draw list's order, one id per bodypart of every actor, one per bodypart of every rigid body
// or prop (DrawList::bodies), one per solid. The renderer gives its instances the same ids
// (instances.h). Ids are fixed over a run, so every frame of it must hold the same entities.
#pragma once

#include <string>
#include <vector>

#include "render/draw_list.h"

namespace shaker::render {

enum class SegmentKind { kFloor, kBodypart, kRigidBody, kProp };
const char* segment_kind_name(SegmentKind kind);  // "floor", "bodypart", "rigid_body", "prop"

struct Segment {
  int id = 0;
  std::string entity;    // the figure's entity name ("actor 1", "solid 2" when unnamed)
  std::string bodypart;  // empty for the floor and solids
  SegmentKind kind = SegmentKind::kFloor;
};

struct SegmentTable {
  std::vector<Segment> segments;  // segments[id].id == id
  // The id of actor `actor`'s bodypart 0 (the others follow in the model's order).
  std::vector<int> first_actor_id;
};

// The entity name of actor or body `index` of a list: Figure::entity, else "actor N" / "body N"
// (N from 1).
std::string figure_entity(const Figure& f, const char* kind, int index);

// Throws when the list has more than 65535 segments (they are 16-bit).
SegmentTable segment_table(const DrawList& list);
// Throws "frame F: ..." when the list's entities (counts, models, names) differ from the table's.
void check_segments(const SegmentTable& table, const DrawList& list, int frame);

// {"segments": [{"id": 0, "entity": "floor", "bodypart": null, "kind": "floor"}, ...]}
std::string segments_json(const SegmentTable& table);

}  // namespace shaker::render
