// The per-frame uniform block every pipeline reads (engine/render/gpu_types.h mirrors it).
layout(set = 0, binding = 0) uniform Globals {
  mat4 view_proj;
  mat4 light_view_proj;
  vec4 light_dir;   // xyz: unit vector towards the light; w: the shadow lookup's normal offset (m)
  vec4 camera_pos;  // xyz
  vec4 floor_area;  // centre x, centre z, half size, grid spacing (metres)
  vec4 viewport;    // width, height, 1/width, 1/height (pixels)
  vec4 floor_shadow;  // x0, z0, x1, z1: the rectangle of the floor shadows can fall on
}
g;
// The lighting (Lighting in engine/render/pipelines.h), compiled in as specialisation constants:
// on lavapipe arithmetic on uniforms costs per pixel.
layout(constant_id = 0) const float kAmbient = 0.4;  // the light in shadow
layout(constant_id = 1) const float kLightX = 0.0;   // unit vector towards the light
layout(constant_id = 2) const float kLightY = 1.0;
layout(constant_id = 3) const float kLightZ = 0.0;
layout(constant_id = 4) const float kSkyR = 0.8;  // the background colour
layout(constant_id = 5) const float kSkyG = 0.8;
layout(constant_id = 6) const float kSkyB = 0.9;
// Whether the floor's cell takes the shadow lookup (floor.frag).
layout(constant_id = 7) const bool kShadowed = true;
// The directional light's weight where lit: (1 - kAmbient) times the scene light's intensity.
layout(constant_id = 8) const float kDiffuse = 0.6;
const vec3 kLightDir = vec3(kLightX, kLightY, kLightZ);
const vec3 kSky = vec3(kSkyR, kSkyG, kSkyB);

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

// The same over a 3x3-texel tent: four bilinear comparison taps half a texel apart from c, so a
// shadow's edge across a figure ramps over two texels instead of stepping by one where the
// light grazes the surface (issue 10: a stepped self-shadow on the chest). The figures take it;
// the floor, most of the image on lavapipe, keeps the single tap.
float light_visibility_smooth(vec3 c) {
  vec2 d = 0.5 / vec2(textureSize(shadow_map, 0));
  return 0.25 * (texture(shadow_map, vec3(c.x - d.x, c.y - d.y, c.z)) +
                 texture(shadow_map, vec3(c.x + d.x, c.y - d.y, c.z)) +
                 texture(shadow_map, vec3(c.x - d.x, c.y + d.y, c.z)) +
                 texture(shadow_map, vec3(c.x + d.x, c.y + d.y, c.z)));
}
