#pragma once
// GLSL ES 3.00 sources of the renderer. One full-screen triangle; its fragment shader
// reads the pixel's camera ray from a per-pixel ray texture (the inverse distortion,
// computed once on the CPU), maps it through a 3x3 matrix to homogeneous ground
// coordinates (the pose and the ground's georeference folded in), divides, and shades
// the ground there. Variants are chosen by #define.
#include <string>

namespace boomerang::render {

enum class GroundKind { kTexture, kTiledTexture, kGenerated };

struct ShaderVariant {
  GroundKind ground = GroundKind::kTexture;
  // No distortion: the homogeneous ground coordinate is affine in the window position, so
  // the vertex shader computes it and it is interpolated exactly (no ray texture).
  bool pinhole = false;
  // The ground texture's border colour is the fill (GL_CLAMP_TO_BORDER): no bounds test.
  bool border = false;
  bool gain = false;        // multiply by u_scale (gain != 1, or 1/n for a sub-frame)
  bool accumulate = false;  // motion blur: write colour * u_scale, no contrast/noise/luma (a post pass applies them)
  bool contrast = false;    // contrast about mid-grey by u_contrast after the gain (contrast != 1)
  bool noise = false;       // add sensor noise
  bool mono = false;        // write luma
  // Generated world only. llvmpipe predicates branches instead of skipping them, so one
  // shader for all land uses pays for all of them at every pixel. Instead a zone-id pass
  // writes each pixel's land use as its depth, then one pass per land use (`zone` 0-5,
  // 5 = the fill) draws at that depth with GL_EQUAL: the early depth test skips the
  // shader for pixels of other zones. -1: all zones in one shader.
  int zone = -1;
  bool zone_id = false;
};

// Depth (window z, exact in float and unorm) at which zone k is drawn.
inline float ZoneDepth(int zone) { return static_cast<float>(zone + 1) / 16.0f; }
constexpr int kZoneCount = 6;  // 5 land uses and the fill

std::string FullScreenVertexShader(bool pinhole = false);
std::string GroundFragmentShader(const ShaderVariant& variant);
// Post pass of a motion-blurred frame: the accumulated sub-frames -> gain, contrast, noise,
// luma (the order of the single-pass shader).
std::string PostFragmentShader(bool noise, bool mono, bool contrast = false);
// The bench's baseline: one textured quad, affine texture coordinates, nothing else.
std::string BareQuadFragmentShader();

}  // namespace boomerang::render
