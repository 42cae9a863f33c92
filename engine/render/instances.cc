#include "render/instances.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/face.h"
#include "render/font.h"
#include "render/joint_ball.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::render {

namespace {

// The instance mapping the unit mesh through diag(scale), then `t`, of segment `id`.
GpuInstance instance(const Transform& t, const Vec3& scale, const Colour& c, int id) {
  const glm::dmat3 r = glm::mat3_cast(t.rotation);
  GpuInstance g;
  for (int row = 0; row < 3; ++row) {
    g.row[row] = glm::vec4(float(r[0][row] * scale.x), float(r[1][row] * scale.y),
                           float(r[2][row] * scale.z), float(t.translation[row]));
  }
  g.colour = glm::vec4(c, float(id));
  return g;
}

// One shape at `at` with half extents `half` (a capsule's and a cylinder's axis their y, radius
// half.x; a capsule's half.y includes its cap).
void add_shape(SolidShape shape, const Transform& at, const Vec3& half, const Colour& colour,
               int id, FrameInstances& out) {
  switch (shape) {
    case SolidShape::kEllipsoid:
      out.spheres.push_back(instance(at, half, colour, id));
      break;
    case SolidShape::kBox:
      out.boxes.push_back(instance(at, half, colour, id));
      break;
    case SolidShape::kCylinder:
      out.cylinders.push_back(instance(at, Vec3(half.x, half.y, half.x), colour, id));
      break;
    case SolidShape::kCapsule: {
      const double r = half.x, h = std::max(0.0, half.y - half.x);
      out.cylinders.push_back(instance(at, Vec3(r, h, r), colour, id));
      for (double side : {-1.0, 1.0}) {
        const Transform cap{at.apply(Vec3(0.0, side * h, 0.0)), at.rotation};
        out.spheres.push_back(instance(cap, Vec3(r), colour, id));
      }
      break;
    }
  }
  out.casters.add(at.translation, glm::length(half));
}

SolidShape solid_shape(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::kEllipsoid:
      return SolidShape::kEllipsoid;
    case ShapeKind::kBox:
      return SolidShape::kBox;
    case ShapeKind::kCapsule:
      return SolidShape::kCapsule;
  }
  return SolidShape::kBox;
}

// Left and right limbs shaded apart (the humanoid's L_ and R_ names), so a figure seen from
// behind reads as such (issue 10's legibility).
Colour side_colour(const std::string& bodypart, const Colour& c) {
  if (bodypart.starts_with("L_")) return glm::min(c * 1.2f + 0.06f, Colour(1.0f));
  if (bodypart.starts_with("R_")) return c * 0.68f;
  return c;
}

// How far the eyes and the nose stand out of the head: less than the keypoints' depth allowance,
// so the face points they mark stay visible (keypoints.cc).
constexpr double kFaceRelief = 0.006;  // metres

// Two eyes and a nose on the head (face.h), in the head's segment.
void add_face(const Figure& f, const Transform* world, int first_id, FrameInstances& out) {
  const int head = f.model->find_bodypart(kFaceBodypart);
  if (head < 0 || f.model->bodypart(head).shape.kind != ShapeKind::kEllipsoid) return;
  const Shape& s = f.model->bodypart(head).shape;
  const Transform& bone = world[head];
  const double unit = 0.5 * s.extent.x;
  auto add = [&](const FacePoint& p, const Vec3& half, const Colour& c) {
    const Vec3 at = face_point(s, p) - (half.z - kFaceRelief) * face_normal(s, p);
    add_shape(SolidShape::kEllipsoid, {bone.apply(at), bone.rotation}, half, c, first_id + head,
              out);
  };
  for (const FacePoint& eye : {kLeftEye, kRightEye}) {
    add(eye, Vec3(0.2 * unit), Colour(0.06f, 0.06f, 0.08f));
  }
  add(kNose, Vec3(0.2, 0.3, 0.35) * unit, f.colour * 0.65f);
}

// The joint balls (joint_ball.h), each in its child bodypart's segment.
void add_joint_balls(const Figure& f, const Transform* world, int first_id, FrameInstances& out) {
  for (int i = 0; i < f.model->bodypart_count(); ++i) {
    const double r = joint_ball_radius(*f.model, i);
    if (r <= 0.0) continue;
    add_shape(SolidShape::kEllipsoid, world[i], Vec3(r),
              side_colour(f.model->bodypart(i).name, f.colour), first_id + i, out);
  }
}

void add_figure(const Figure& f, int& next_id, FrameInstances& out) {
  Transform world[kMaxBodyparts];
  const int n = f.model->bodypart_count();
  world_transforms(*f.model, f.pose, std::span<Transform>(world, n));
  const int first_id = next_id;
  for (int i = 0; i < n; ++i) {
    const Bodypart& b = f.model->bodypart(i);
    const Shape& s = b.shape;
    const Transform at{world[i].apply(s.centre), world[i].rotation};
    add_shape(solid_shape(s.kind), at, 0.5 * s.extent, side_colour(b.name, f.colour), next_id++,
              out);
  }
  add_joint_balls(f, world, first_id, out);
  add_face(f, world, first_id, out);
}

void add_text(std::vector<GpuGlyph>& out, const std::string& text, float x, float y, float scale,
              const glm::vec4& colour) {
  // A one-pixel dark drop shadow keeps the text legible on the floor and on the sky.
  for (int pass = 0; pass < 2; ++pass) {
    const float off = pass == 0 ? scale : 0.0f;
    const glm::vec4 c = pass == 0 ? glm::vec4(0.05f, 0.05f, 0.05f, 1.0f) : colour;
    for (size_t k = 0; k < text.size(); ++k) {
      if (text[k] == ' ') continue;  // no pixels: a quad that would only discard
      const float gx = x + off + float(k) * kGlyphCellWidth * scale;
      out.push_back({glm::vec4(gx, y + off, float(glyph_cell(text[k])), scale), c});
    }
  }
}

}  // namespace

FrameInstances build_instances(const DrawList& list) {
  FrameInstances out;
  int next_id = 1;  // segments.h: 0 is the floor
  for (const Figure& f : list.actors) add_figure(f, next_id, out);
  for (const Figure& f : list.bodies) add_figure(f, next_id, out);
  for (const Solid& b : list.solids) {
    add_shape(b.shape, {b.centre, b.rotation}, 0.5 * b.extent, b.colour, next_id++, out);
  }
  return out;
}

std::vector<int> sphere_levels(const std::vector<GpuInstance>& spheres, const glm::mat4& view_proj,
                               double pixels_per_unit) {
  std::vector<int> out(spheres.size());
  for (size_t i = 0; i < spheres.size(); ++i) {
    const GpuInstance& g = spheres[i];
    double r2 = 0.0;  // the largest semi-axis: the longest column of the 3x3 part
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 col(g.row[0][c], g.row[1][c], g.row[2][c]);
      r2 = std::max(r2, glm::dot(col, col));
    }
    const glm::vec4 centre(g.row[0].w, g.row[1].w, g.row[2].w, 1.0f);
    const double w = std::max(double((view_proj * centre).w), 1e-3);
    const double px = std::sqrt(r2) * pixels_per_unit / w;
    int l = 0;
    while (l + 1 < kSphereLodCount && px > kSphereLods[l].max_radius_px) ++l;
    out[i] = l;
  }
  return out;
}

Vec3 light_direction() { return glm::normalize(Vec3(-0.45, 1.0, 0.35)); }

std::string overlay_caption(const DrawList& list) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "frame %d  t=%.3f s", list.frame_number, list.time);
  return buf;
}

std::vector<GpuGlyph> build_overlay(const DrawList& list, const CameraView& view, int width,
                                    int height) {
  std::vector<GpuGlyph> out;
  if (!list.overlay) return out;
  const float scale = float(std::max(1, height / 300));
  add_text(out, overlay_caption(list), 6.0f * scale, 6.0f * scale, scale, glm::vec4(1.0f));
  for (size_t i = 0; i < list.notes.size(); ++i) {
    add_text(out, list.notes[i], 6.0f * scale, (6.0f + (i + 1) * (kGlyphCellHeight + 2)) * scale,
             scale, glm::vec4(0.95f, 0.95f, 0.80f, 1.0f));
  }
  if (!list.show_names) return out;
  for (const Figure& f : list.actors) {
    if (f.name.empty()) continue;
    const Bounds b = figure_bounds(f);
    double x, y;
    if (!project(view, Vec3(b.centre().x, b.max.y + 0.08, b.centre().z), width, height, x, y)) {
      continue;
    }
    const float w = float(f.name.size()) * kGlyphCellWidth * scale;
    add_text(out, f.name, float(std::floor(x - 0.5 * w)),
             float(std::floor(y)) - kGlyphCellHeight * scale, scale,
             glm::vec4(f.colour, 1.0f) * 0.5f + glm::vec4(0.5f));
  }
  return out;
}

}  // namespace shaker::render
