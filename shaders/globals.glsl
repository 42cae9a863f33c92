// The per-frame uniform block every pipeline reads (engine/render/gpu_types.h mirrors it).
layout(set = 0, binding = 0) uniform Globals {
  mat4 view_proj;
  mat4 light_view_proj;
  vec4 light_dir;   // xyz: unit vector towards the light
  vec4 camera_pos;  // xyz
  vec4 floor_area;  // centre x, centre z, half size, grid spacing (metres)
  vec4 sky;         // rgb: background colour
  vec4 viewport;    // width, height, 1/width, 1/height (pixels)
  vec4 params;      // x: shadows on (1) or off (0), y: ambient, z: 1 / shadow-map size
  vec4 floor_shadow;  // x0, z0, x1, z1: the rectangle of the floor shadows can fall on
}
g;
layout(set = 0, binding = 1) uniform sampler2DShadow shadow_map;
layout(set = 0, binding = 2) uniform sampler2D font_atlas;

// Where a world point falls in the shadow map (xy in 0..1, z its depth from the light). The
// light's projection is orthographic, so this is affine and interpolates exactly as a varying.
vec3 shadow_coord(vec3 p) {
  vec4 s = g.light_view_proj * vec4(p, 1.0);
  return vec3(s.xy * 0.5 + 0.5, min(s.z, 1.0));
}

// Fraction of light reaching a point at shadow-map coordinate c: one comparison lookup, which
// the sampler's linear filter turns into a 2x2 percentage-closer filter. No branches: outside the
// map the sampler's white border (depth 1) reads as lit, and frames without shadows use a light
// projection that puts everything outside.
float light_visibility(vec3 c) { return texture(shadow_map, c); }
