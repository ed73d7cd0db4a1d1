#include "render/ground_shaders.h"

#include <string>

#include "render/generated_world_shader.h"

namespace boomerang::render {

namespace {

const char* kHeader = R"(#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
precision highp sampler2DArray;
)";

// Sensor noise: a hash of (pixel, frame seed) -> Box-Muller normals. Pure function of
// its inputs, so a frame's noise is reproducible.
const char* kNoise = R"(
uniform highp uvec2 u_noise_seed;
uniform float u_noise_sigma;  // grey levels / 255
uniform vec2 u_size;          // output size, px
uint NoiseHash(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return x;
}
vec3 Gauss3(vec2 uv) {
  uvec2 pix = uvec2(uv * u_size);
  uint h0 = NoiseHash(pix.x ^ NoiseHash(pix.y ^ NoiseHash(u_noise_seed.x)) ^ u_noise_seed.y);
  uint h1 = NoiseHash(h0 + 0x9e3779b9u);
  uint h2 = NoiseHash(h1 + 0x9e3779b9u);
  uint h3 = NoiseHash(h2 + 0x9e3779b9u);
  const float k = 1.0 / 16777216.0;
  float r0 = sqrt(-2.0 * log((float(h0 >> 8) + 1.0) * k));
  float r1 = sqrt(-2.0 * log((float(h2 >> 8) + 1.0) * k));
  float a0 = 6.28318530718 * float(h1 >> 8) * k;
  float a1 = 6.28318530718 * float(h3 >> 8) * k;
  return vec3(r0 * cos(a0), r0 * sin(a0), r1 * cos(a1));
}
)";

// Contrast about mid-grey of the display-encoded colour after the gain. The input is
// clipped first (a saturated value stays saturated), the result clipped before the noise.
// Only in the CONTRAST variant: a contrast of 1 compiles the shader it had without it.
const char* kContrast = R"(
uniform float u_contrast;
vec3 Contrast(vec3 c) { return clamp((clamp(c, 0.0, 1.0) - 0.5) * u_contrast + 0.5, 0.0, 1.0); }
)";

// Colour in BGR slots (the textures hold OpenCV's BGR bytes) -> output.
const char* kOutput = R"(
vec4 Output(vec3 c) {
#ifdef MONO
  float y = dot(c, vec3(0.114, 0.587, 0.299));
  return vec4(y, y, y, 1.0);
#else
  return vec4(c, 1.0);
#endif
}
)";

const char* kTextureGround = R"(
uniform sampler2D u_tex;
vec3 Ground(vec2 q) { return texture(u_tex, q).rgb; }
)";

// q is the normalised coordinate of the padded image; tiles are layers of one array,
// each a core plus a margin. The gradient comes from the continuous q, so the mip level
// does not jump at tile seams.
const char* kTiledGround = R"(
uniform sampler2DArray u_tiles;
uniform vec2 u_tex_size;   // padded image, texels
uniform vec2 u_core;       // tile core, texels
uniform float u_margin;    // texels
uniform vec2 u_tile_size;  // core + 2 margin, texels
uniform ivec2 u_tile_count;
vec3 Ground(vec2 q) {
  vec2 s = q * u_tex_size;
  vec2 t = clamp(floor(s / u_core), vec2(0.0), vec2(u_tile_count - 1));
  vec2 local = (s - t * u_core + u_margin) / u_tile_size;
  float layer = t.y * float(u_tile_count.x) + t.x;
  vec2 gx = dFdx(s) / u_tile_size;
  vec2 gy = dFdy(s) / u_tile_size;
  return textureGrad(u_tiles, vec3(local, layer), gx, gy).rgb;
}
)";

const char* kMain = R"(
in vec2 v_uv;
#ifdef PINHOLE
in vec3 v_h;
#else
uniform sampler2D u_rays;  // RG32F: per output pixel, the camera ray (x/z, y/z)
uniform mat3 u_M;          // ray (x/z, y/z, 1) -> homogeneous ground coordinate
#endif
uniform vec4 u_bounds;     // the world in ground coordinates: min.xy, max.xy
uniform vec3 u_fill;       // colour where the ray misses the world
uniform float u_scale;     // gain, or 1/n for a sub-frame
out vec4 o_color;
void main() {
#ifdef PINHOLE
  vec3 h = v_h;
#else
  vec2 r = textureLod(u_rays, v_uv, 0.0).xy;
  vec3 h = u_M * vec3(r, 1.0);
#endif
#ifdef BORDER
  // Rays at or above the horizon (and NaN rays) go far outside, onto the border = fill.
  vec2 q = h.z > 0.0 ? h.xy / h.z : vec2(-1.0e6);
  vec3 c = Ground(q);
#else
  vec2 q = h.xy / max(h.z, 1e-30);
  vec3 c = Ground(q);
  // NaN rays (no physical ray) fail every comparison, so they get the fill too.
  bool inside = h.z > 0.0 && all(greaterThanEqual(q, u_bounds.xy)) && all(lessThanEqual(q, u_bounds.zw));
  c = inside ? c : u_fill;
#endif
#ifdef GAIN
  c *= u_scale;
#endif
#ifdef ACCUMULATE
  o_color = vec4(c, 1.0);
#else
#ifdef CONTRAST
  c = Contrast(c);
#endif
#ifdef NOISE
  c += u_noise_sigma * Gauss3(v_uv);
#endif
  o_color = Output(c);
#endif
}
)";

// The generated world's zone-id pass: the land use of each pixel as its depth.
const char* kZoneIdMain = R"(
in vec2 v_uv;
#ifdef PINHOLE
in vec3 v_h;
#else
uniform sampler2D u_rays;
uniform mat3 u_M;
#endif
uniform vec4 u_bounds;
out vec4 o_color;
void main() {
#ifdef PINHOLE
  vec3 h = v_h;
#else
  vec2 r = textureLod(u_rays, v_uv, 0.0).xy;
  vec3 h = u_M * vec3(r, 1.0);
#endif
  vec2 q = h.xy / max(h.z, 1e-30);
  bool inside = h.z > 0.0 && all(greaterThanEqual(q, u_bounds.xy)) && all(lessThanEqual(q, u_bounds.zw));
  gl_FragDepth = float(GroundZone(q, inside) + 1) / 16.0;
  o_color = vec4(0.0);
}
)";

std::string Defines(const ShaderVariant& v) {
  std::string s;
  if (v.pinhole) s += "#define PINHOLE 1\n";
  if (v.border) s += "#define BORDER 1\n";
  if (v.gain || v.accumulate) s += "#define GAIN 1\n";
  if (v.accumulate) s += "#define ACCUMULATE 1\n";
  if (v.contrast && !v.accumulate) s += "#define CONTRAST 1\n";
  if (v.noise && !v.accumulate) s += "#define NOISE 1\n";
  if (v.mono && !v.accumulate) s += "#define MONO 1\n";
  if (v.zone >= 0) s += "#define GENERATED_ZONE " + std::to_string(v.zone) + "\n";
  return s;
}

}  // namespace

std::string FullScreenVertexShader(bool pinhole) {
  // One triangle over the whole viewport; v_uv is the window position / size, so the
  // fragment of window pixel (i, j) reads texel (i, j) of the ray texture. Window row j
  // is image row j: glReadPixels returns the image top row first, with no flip.
  return std::string(kHeader) + (pinhole ? "#define PINHOLE 1\n" : "") + R"(
out vec2 v_uv;
uniform float u_z;    // NDC depth of the triangle (the generated world's zone passes)
#ifdef PINHOLE
uniform mat3 u_M;
uniform vec4 u_K;     // fx, fy, cx, cy (px)
uniform vec2 u_size;  // output size (px)
out vec3 v_h;
#endif
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  v_uv = p;
#ifdef PINHOLE
  // Pixel coordinates have their centres at integers: window x = u + 0.5.
  vec2 r = (p * u_size - 0.5 - u_K.zw) / u_K.xy;
  v_h = u_M * vec3(r, 1.0);
#endif
  gl_Position = vec4(p * 2.0 - 1.0, u_z, 1.0);
}
)";
}

std::string GroundFragmentShader(const ShaderVariant& v) {
  std::string s = kHeader;
  s += Defines(v);
  if (v.noise && !v.accumulate) s += kNoise;
  if (v.contrast && !v.accumulate) s += kContrast;
  s += kOutput;
  switch (v.ground) {
    case GroundKind::kTexture:
      s += kTextureGround;
      break;
    case GroundKind::kTiledTexture:
      s += kTiledGround;
      break;
    case GroundKind::kGenerated:
      s += GeneratedWorldGlsl();
      break;
  }
  s += (v.zone_id && v.ground == GroundKind::kGenerated) ? kZoneIdMain : kMain;
  return s;
}

std::string PostFragmentShader(bool noise, bool mono, bool contrast) {
  std::string s = kHeader;
  ShaderVariant v;
  v.noise = noise;
  v.mono = mono;
  v.contrast = contrast;
  s += Defines(v);
  if (noise) s += kNoise;
  if (contrast) s += kContrast;
  s += kOutput;
  s += R"(
in vec2 v_uv;
uniform sampler2D u_accum;
uniform float u_scale;  // gain
out vec4 o_color;
void main() {
  vec3 c = textureLod(u_accum, v_uv, 0.0).rgb * u_scale;
#ifdef CONTRAST
  c = Contrast(c);
#endif
#ifdef NOISE
  c += u_noise_sigma * Gauss3(v_uv);
#endif
  o_color = Output(c);
}
)";
  return s;
}

std::string BareQuadFragmentShader() {
  return std::string(kHeader) + R"(
in vec2 v_uv;
uniform sampler2D u_tex;
uniform vec4 u_rect;  // texture coordinates of the quad: origin.xy, size.zw
out vec4 o_color;
void main() { o_color = texture(u_tex, u_rect.xy + v_uv * u_rect.zw); }
)";
}

}  // namespace boomerang::render
