#include "render/keypoints.h"

#include <algorithm>
#include <cmath>

#include "core/json_text.h"
#include "render/face.h"
#include "render/joint_ball.h"
#include "render/joint_ball.h"
#include "skeleton/forward_kinematics.h"

namespace shaker::render {

const std::array<const char*, kCocoKeypointCount> kCocoKeypointNames = {
    "nose",           "left_eye",   "right_eye",   "left_ear",   "right_ear",   "left_shoulder",
    "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist", "left_hip",
    "right_hip",      "left_knee",  "right_knee",  "left_ankle", "right_ankle"};

namespace {

// How far in front of a keypoint the depth image may be before the point counts as hidden,
// beyond its own depth inside its bodyparts: a pixel's centre is up to half a pixel off the
// point's ray, and depth is rounded to the millimetre.
constexpr double kDepthAllowance = 0.015;  // metres

// COCO's nose, eyes and ears on the head's surface, where the renderer draws the face.
constexpr FacePoint kFace[5] = {kNose, kLeftEye, kRightEye, kLeftEar, kRightEar};
// The bodyparts whose joints are COCO's shoulders, elbows, wrists, hips, knees and ankles
// (left, right in turn), after the five face points.
constexpr const char* kCocoJoints[12] = {"L_Bicep", "R_Bicep", "L_Forearm", "R_Forearm",
                                         "L_Hand",  "R_Hand",  "L_Thigh",   "R_Thigh",
                                         "L_Shin",  "R_Shin",  "L_Foot",    "R_Foot"};

// Where the ray from `eye` to `p` (both in the shape's frame, centred on it) enters the shape,
// as a fraction of the way (1 when it does not contain p: the point is its own surface).
double entry_fraction(const Shape& s, const Vec3& eye, const Vec3& p) {
  const Vec3 h = 0.5 * s.extent, d = p - eye;
  if (s.kind == ShapeKind::kBox) {
    double enter = 0.0;
    for (int a = 0; a < 3; ++a) {
      if (std::abs(p[a]) > h[a] + 1e-6) return 1.0;
      if (d[a] != 0.0)
        enter = std::max(enter, std::min((-h[a] - eye[a]) / d[a], (h[a] - eye[a]) / d[a]));
    }
    return std::clamp(enter, 0.0, 1.0);
  }
  // Ellipsoids, and capsules as the ellipsoid of their extents.
  const Vec3 o = eye / h, dd = d / h, q = p / h;
  if (glm::dot(q, q) > 1.0 + 1e-6) return 1.0;
  const double a = glm::dot(dd, dd), b = glm::dot(o, dd), c = glm::dot(o, o) - 1.0;
  const double disc = std::max(b * b - a * c, 0.0);
  return std::clamp((-b - std::sqrt(disc)) / a, 0.0, 1.0);
}

struct Pose3 {
  const CharacterModel& model;
  Transform world[kMaxBodyparts];
};

// How deep `p` lies inside the shapes of `parts` along the camera's ray (metres along the axis).
double depth_inside(const Pose3& pose, const std::vector<int>& parts, const Vec3& eye,
                    const Vec3& p, double z) {
  double deepest = 0.0;
  for (const int b : parts) {
    const Shape& s = pose.model.bodypart(b).shape;
    const Transform& w = pose.world[b];
    const Quat inv = glm::conjugate(w.rotation);
    const Vec3 e = inv * (eye - w.translation) - s.centre, q = inv * (p - w.translation) - s.centre;
    deepest = std::max(deepest, (1.0 - entry_fraction(s, e, q)) * z);
  }
  return deepest;
}

// `ball`: the radius of the joint ball drawn round the point (joint_ball.h), which hides its
// centre by as much.
Keypoint make_keypoint(const std::string& name, const Vec3& world, const Pose3& pose,
                       const std::vector<int>& own, const Pinhole& cam, const GroundTruth& truth,
                       double ball = 0.0) {
  Keypoint k;
  k.name = name;
  k.world = world;
  const Vec3 c = to_camera(cam, world);
  if (!pixel_of(cam, c, k.u, k.v)) return k;
  k.in_front = true;
  const int x = int(std::floor(k.u + 0.5)), y = int(std::floor(k.v + 0.5));
  if (x < 0 || y < 0 || x >= truth.width || y >= truth.height) return k;
  k.in_image = true;
  const Vec3 eye = -(glm::transpose(cam.R) * cam.t);
  const uint16_t seen = truth.depth_at(x, y);
  const double inside = std::max(depth_inside(pose, own, eye, world, c.z), ball);
  k.visible = seen == 0 || seen * 1e-3 >= c.z - inside - kDepthAllowance;
  return k;
}

CocoKeypoint coco_point(const Keypoint& k) {
  if (!k.in_image) return {};
  return {k.u, k.v, k.visible ? 2 : 1};
}

}  // namespace

ActorKeypoints actor_keypoints(const Figure& actor, const std::string& entity,
                               const Pinhole& camera, const GroundTruth& truth) {
  const CharacterModel& m = *actor.model;
  Pose3 pose{m, {}};
  world_transforms(m, actor.pose, std::span<Transform>(pose.world, m.bodypart_count()));
  ActorKeypoints out;
  out.actor = entity;
  // A joint belongs to both bodyparts it joins; a handle to its bodypart.
  auto joint = [&](int b) {
    std::vector<int> own = {b};
    if (m.bodypart(b).parent >= 0) own.push_back(m.bodypart(b).parent);
    return make_keypoint(m.bodypart(b).name, pose.world[b].translation, pose, own, camera, truth,
                         joint_ball_radius(m, b));
  };
  for (int b = 0; b < m.bodypart_count(); ++b) out.points.push_back(joint(b));
  for (const Handle& h : m.handles()) {
    out.points.push_back(make_keypoint(h.name, pose.world[h.bodypart].apply(h.point), pose,
                                       {h.bodypart}, camera, truth));
  }
  const int head = m.find_bodypart(kFaceBodypart);
  out.has_coco = head >= 0;
  for (const char* j : kCocoJoints) out.has_coco = out.has_coco && m.find_bodypart(j) >= 0;
  if (!out.has_coco) return out;
  // Face points lie on the head's surface: seen only from their side (no depth inside).
  const Shape& s = m.bodypart(head).shape;
  for (int i = 0; i < 5; ++i) {
    const Vec3 local = face_point(s, kFace[i]);
    out.coco[i] = coco_point(make_keypoint(kCocoKeypointNames[i], pose.world[head].apply(local),
                                           pose, {}, camera, truth));
  }
  for (int i = 0; i < 12; ++i)
    out.coco[5 + i] = coco_point(out.points[m.find_bodypart(kCocoJoints[i])]);
  return out;
}

std::string keypoints_json_line(int frame, const ActorKeypoints& k) {
  std::string out = "{\"frame\": " + std::to_string(frame) +
                    ", \"actor\": " + json_string(k.actor) + ", \"points\": {";
  for (size_t i = 0; i < k.points.size(); ++i) {
    const Keypoint& p = k.points[i];
    const std::string pixel =
        p.in_front ? "[" + json_number(p.u) + ", " + json_number(p.v) + "]" : "null";
    out += (i ? ", " : "") + json_string(p.name) + ": {\"world\": " + json_vec3(p.world) +
           ", \"pixel\": " + pixel + ", \"visible\": " + (p.visible ? "true" : "false") +
           ", \"in_image\": " + (p.in_image ? "true" : "false") + "}";
  }
  out += "}, \"coco\": ";
  if (!k.has_coco) return out + "null}";
  out += "[";
  for (int i = 0; i < kCocoKeypointCount; ++i) {
    const CocoKeypoint& c = k.coco[i];
    out += std::string(i ? ", " : "") + "[" + json_number(c.u) + ", " + json_number(c.v) + ", " +
           std::to_string(c.flag) + "]";
  }
  return out + "]}";
}

}  // namespace shaker::render
