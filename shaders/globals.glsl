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
}
g;
layout(set = 0, binding = 1) uniform sampler2DShadow shadow_map;
layout(set = 0, binding = 2) uniform sampler2D font_atlas;

// Fraction of light reaching world point p: 2x2 hardware-filtered comparisons at 4 taps.
float light_visibility(vec3 p) {
  if (g.params.x < 0.5) return 1.0;
  vec4 s = g.light_view_proj * vec4(p, 1.0);
  vec3 c = s.xyz / s.w;
  vec2 uv = c.xy * 0.5 + 0.5;
  if (uv.x < 0.0 || uv.x > 1.0 || uv.y < 0.0 || uv.y > 1.0 || c.z > 1.0) return 1.0;
  float o = 0.75 * g.params.z;
  float v = texture(shadow_map, vec3(uv + vec2(-o, -o), c.z)) +
            texture(shadow_map, vec3(uv + vec2(o, -o), c.z)) +
            texture(shadow_map, vec3(uv + vec2(-o, o), c.z)) +
            texture(shadow_map, vec3(uv + vec2(o, o), c.z));
  return 0.25 * v;
}
