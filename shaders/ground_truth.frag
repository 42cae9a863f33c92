#version 450
// Ground truth of one pixel: the depth along the optical axis in millimetres (1..65535; the
// cleared 0 is "nothing hit") and the segment id, into an R16G16_UINT target without MSAA, so
// ids are never blended.
//
// The depth along the optical axis is the clip-space w, i.e. 1 / gl_FragCoord.w, exact for the
// planar faces of boxes and of the floor. Ellipsoids and cylinders are drawn as meshes inscribed
// in them; their depth is moved along the pixel's ray from the mesh onto the quadric itself, so
// depth is that of the model's shape whatever the level of detail. Coverage and occlusion stay
// the mesh's, as in the colour image.
layout(constant_id = 0) const int kSurface = 0;  // 0 planar, 1 ellipsoid, 2 cylinder about Y

layout(location = 0) in vec3 unit_pos;
layout(location = 1) flat in vec3 unit_eye;
layout(location = 2) flat in uint id;
layout(location = 0) out uvec2 out_truth;

void main() {
  float depth = 1.0 / gl_FragCoord.w;
  if (kSurface != 0) {
    // |w * (p + u d)| = 1 along the ray p + u d (u <= 0 towards the eye), solved in the stable
    // form u = c / (-b + sqrt(b^2 - a c)): p is on the mesh, so c <= 0 is small.
    // (A branch, not a select of two vectors on the constant: lavapipe evaluated that select
    // wrongly, taking the cylinder's weights for ellipsoids.)
    vec3 w = vec3(1.0);
    if (kSurface == 2) w.y = 0.0;
    vec3 p = unit_pos, d = unit_pos - unit_eye;
    float a = dot(w * d, d), b = dot(w * p, d), c = dot(w * p, p) - 1.0;
    float u = c / max(sqrt(max(b * b - a * c, 0.0)) - b, 1e-20);
    // The cylinder's flat ends stay where the mesh has them.
    if (kSurface == 2 && abs(p.y + u * d.y) > 1.0) u = 0.0;
    depth *= 1.0 + u;
  }
  out_truth = uvec2(uint(clamp(round(depth * 1000.0), 1.0, 65535.0)), id);
}
