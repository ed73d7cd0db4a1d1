#include "render/renderer.h"

#include <GLES3/gl3.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <stdexcept>

#include "render/egl_context.h"
#include "render/gl_program.h"
#include "render/gl_textures.h"
#include "render/ground_shaders.h"
#include "render/input_error.h"

namespace boomerang::render {

namespace {

constexpr GLint kUnitRays = 0;
constexpr GLint kUnitGround = 1;
constexpr GLint kUnitDetail = 2;
constexpr GLint kUnitAccum = 3;

int VariantKey(const ShaderVariant& v) {
  return (v.accumulate ? 1 : 0) | (v.noise ? 2 : 0) | (v.mono ? 4 : 0) | (v.pinhole ? 8 : 0) | (v.gain ? 16 : 0) |
         ((v.zone + 1) << 5) | (v.zone_id ? 256 : 0) | (v.contrast ? 512 : 0);
}

}  // namespace

struct Renderer::Impl {
  Impl(const CameraModel& cam, std::shared_ptr<const World> w, const RendererOptions& opt)
      : camera(cam), world(std::move(w)), options(opt) {}

  CameraModel camera;
  std::shared_ptr<const World> world;
  RendererOptions options;
  std::unique_ptr<EglContext> context;
  std::unique_ptr<FrameTarget> frame;
  std::unique_ptr<AccumTarget> accum;
  GLuint vao = 0;
  GLuint rays = 0;  // the distorted rays (the pinhole needs none)
  GLuint ground_tex = 0;
  GLuint detail_tex = 0;
  GroundKind kind = GroundKind::kTexture;
  bool border = false;  // orthophoto texture clamped to a fill-coloured border
  TilePlan plan;
  std::map<int, GlProgram> programs;
  std::map<int, GlProgram> post_programs;

  void Init();
  void Destroy();
  GlProgram& Program(const ShaderVariant& v);
  GlProgram& PostProgram(bool noise, bool mono, bool contrast);
  void SetPose(GlProgram& p, const Eigen::Isometry3d& X_WC);
  void SetNoise(GlProgram& p, const Scene& scene);
  void SetContrast(GlProgram& p, const Scene& scene);
  // Draws the ground seen from X_WC into the bound target with colour * scale.
  void DrawGround(const ShaderVariant& v, const Eigen::Isometry3d& X_WC, double scale, const Scene& scene);
  void Draw(const Scene& scene, cv::Mat& out);
};

void Renderer::Impl::Init() {
  context = std::make_unique<EglContext>();
  const bool generated = world->type() == WorldParams::Type::kGenerated;
  frame = std::make_unique<FrameTarget>(camera.width(), camera.height(), camera.params().mono, generated);
  glGenVertexArrays(1, &vao);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_DITHER);  // dithering would make the bytes depend on the driver's pattern
  if (world->type() == WorldParams::Type::kOrthophoto) {
    const ImagePyramid& pyramid = world->pyramid();
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (options.max_texture_size > 0) max_size = std::min<GLint>(max_size, options.max_texture_size);
    plan = PlanTiles(pyramid.padded_width, pyramid.padded_height, max_size);
    border = HasBorderClamp();
    glActiveTexture(GL_TEXTURE0 + kUnitGround);
    if (plan.tiled) {
      kind = GroundKind::kTiledTexture;
      ground_tex = UploadPyramidTiles(pyramid, plan, border);
    } else {
      kind = GroundKind::kTexture;
      ground_tex = UploadPyramidTexture(pyramid, border);
    }
  } else {
    kind = GroundKind::kGenerated;
    glActiveTexture(GL_TEXTURE0 + kUnitGround);
    ground_tex = UploadNoiseTexture(world->generated()->macro_noise());
    glActiveTexture(GL_TEXTURE0 + kUnitDetail);
    detail_tex = UploadNoiseTexture(world->generated()->detail_noise());
  }
  CheckGl("renderer setup");
}

void Renderer::Impl::Destroy() {
  if (!context) return;
  context->MakeCurrent();
  programs.clear();
  post_programs.clear();
  frame.reset();
  accum.reset();
  if (vao) glDeleteVertexArrays(1, &vao);
  if (rays) glDeleteTextures(1, &rays);
  if (ground_tex) glDeleteTextures(1, &ground_tex);
  if (detail_tex) glDeleteTextures(1, &detail_tex);
  context.reset();
}

GlProgram& Renderer::Impl::Program(const ShaderVariant& v) {
  const int key = VariantKey(v);
  auto it = programs.find(key);
  if (it != programs.end()) return it->second;
  GlProgram p(FullScreenVertexShader(v.pinhole), GroundFragmentShader(v));
  p.Use();
  glUniform1i(p.Uniform("u_rays"), kUnitRays);
  glUniform1i(p.Uniform("u_tex"), kUnitGround);
  glUniform1i(p.Uniform("u_tiles"), kUnitGround);
  glUniform1i(p.Uniform("u_macro"), kUnitGround);
  glUniform1i(p.Uniform("u_detail"), kUnitDetail);
  const float fill = static_cast<float>(world->fill_grey()) / 255.0f;
  glUniform3f(p.Uniform("u_fill"), fill, fill, fill);
  glUniform2f(p.Uniform("u_size"), static_cast<float>(camera.width()), static_cast<float>(camera.height()));
  glUniform4f(p.Uniform("u_K"), static_cast<float>(camera.fx()), static_cast<float>(camera.fy()),
              static_cast<float>(camera.cx()), static_cast<float>(camera.cy()));
  if (kind == GroundKind::kTiledTexture) {
    const ImagePyramid& pyr = world->pyramid();
    glUniform2f(p.Uniform("u_tex_size"), static_cast<float>(pyr.padded_width), static_cast<float>(pyr.padded_height));
    glUniform2f(p.Uniform("u_core"), static_cast<float>(plan.core_w), static_cast<float>(plan.core_h));
    glUniform1f(p.Uniform("u_margin"), static_cast<float>(plan.margin));
    glUniform2f(p.Uniform("u_tile_size"), static_cast<float>(plan.tile_w), static_cast<float>(plan.tile_h));
    glUniform2i(p.Uniform("u_tile_count"), plan.tiles_x, plan.tiles_y);
  }
  if (kind == GroundKind::kGenerated) {
    const GeneratedWorld& g = *world->generated();
    const auto& s = g.shader_seed();
    glUniform4ui(p.Uniform("u_seed"), s[0], s[1], s[2], s[3]);
    // The river: an offset within the middle half of the world, two phases, 14-26 m half width.
    const double h = g.half_size_m();
    glUniform4f(p.Uniform("u_river"), static_cast<float>(h * ((s[0] >> 8) / 16777216.0 - 0.5)),
                static_cast<float>(6.283185307 * ((s[1] >> 8) / 16777216.0)),
                static_cast<float>(6.283185307 * ((s[2] >> 8) / 16777216.0)),
                static_cast<float>(14.0 + 12.0 * ((s[3] >> 8) / 16777216.0)));
  }
  CheckGl("shader setup");
  return programs.emplace(key, std::move(p)).first->second;
}

GlProgram& Renderer::Impl::PostProgram(bool noise, bool mono, bool contrast) {
  const int key = (noise ? 2 : 0) | (mono ? 4 : 0) | (contrast ? 8 : 0);
  auto it = post_programs.find(key);
  if (it != post_programs.end()) return it->second;
  GlProgram p(FullScreenVertexShader(), PostFragmentShader(noise, mono, contrast));
  p.Use();
  glUniform1i(p.Uniform("u_accum"), kUnitAccum);
  glUniform2f(p.Uniform("u_size"), static_cast<float>(camera.width()), static_cast<float>(camera.height()));
  return post_programs.emplace(key, std::move(p)).first->second;
}

// The ground coordinate q of a world point p (x, y) is q = A p + b; u_M maps a camera ray
// to homogeneous q, u_bounds is the world's box in q.
void Renderer::Impl::SetPose(GlProgram& p, const Eigen::Isometry3d& X_WC) {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  Eigen::Vector4d bounds;
  const Eigen::Vector3d p_WC = X_WC.translation();
  if (kind == GroundKind::kGenerated) {
    // Relative to the camera, so float keeps millimetres far from the origin.
    b = -p_WC.head<2>();
    const double h = world->generated()->half_size_m();
    bounds << -h - p_WC.x(), -h - p_WC.y(), h - p_WC.x(), h - p_WC.y();
    glUniform2f(p.Uniform("u_cam"), static_cast<float>(p_WC.x()), static_cast<float>(p_WC.y()));
  } else {
    // Normalised coordinates of the padded texture: (pixel + 0.5) / padded size.
    const Orthophoto& o = *world->orthophoto();
    const ImagePyramid& pyr = world->pyramid();
    const Eigen::Matrix<double, 2, 3> w2p = o.WorldToPixelAffine();
    const Eigen::Vector2d inv(1.0 / pyr.padded_width, 1.0 / pyr.padded_height);
    A = inv.asDiagonal() * w2p.leftCols<2>();
    b = inv.asDiagonal() * (w2p.col(2) + Eigen::Vector2d(0.5, 0.5));
    bounds << 0.0, 0.0, static_cast<double>(pyr.width) / pyr.padded_width,
        static_cast<double>(pyr.height) / pyr.padded_height;
  }
  // Ray r = (x/z, y/z, 1) in C; d = R r in W; the ground hit g = p + p.z / (-d.z) d.
  // Homogeneous q: h.xy = (A p.xy + b)(-d.z) + p.z A d.xy, h.z = -d.z.
  const Eigen::Matrix3d R = X_WC.linear();
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  if (p_WC.z() > 0.0) {
    const Eigen::RowVector3d minus_dz = -R.row(2);
    M.topRows<2>() = (A * p_WC.head<2>() + b) * minus_dz + p_WC.z() * A * R.topRows<2>();
    M.row(2) = minus_dz;
  } else {
    M(2, 2) = -1.0;  // at or below the ground: every ray misses
  }
  const Eigen::Matrix3f Mf = M.cast<float>();
  glUniformMatrix3fv(p.Uniform("u_M"), 1, GL_FALSE, Mf.data());
  glUniform4f(p.Uniform("u_bounds"), static_cast<float>(bounds[0]), static_cast<float>(bounds[1]),
              static_cast<float>(bounds[2]), static_cast<float>(bounds[3]));
}

void Renderer::Impl::SetNoise(GlProgram& p, const Scene& scene) {
  glUniform2ui(p.Uniform("u_noise_seed"), static_cast<GLuint>(scene.noise_seed & 0xffffffffu),
               static_cast<GLuint>(scene.noise_seed >> 32));
  glUniform1f(p.Uniform("u_noise_sigma"), static_cast<float>(scene.noise_sigma / 255.0));
}

void Renderer::Impl::SetContrast(GlProgram& p, const Scene& scene) {
  glUniform1f(p.Uniform("u_contrast"), static_cast<float>(scene.contrast));
}

void Renderer::Impl::DrawGround(const ShaderVariant& v, const Eigen::Isometry3d& X_WC, double scale,
                                const Scene& scene) {
  if (kind != GroundKind::kGenerated) {
    GlProgram& p = Program(v);
    p.Use();
    SetPose(p, X_WC);
    glUniform1f(p.Uniform("u_scale"), static_cast<float>(scale));
    if (v.contrast) SetContrast(p, scene);
    if (v.noise) SetNoise(p, scene);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return;
  }
  // Zone ids into the depth buffer, then one pass per zone at its depth.
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
  glDepthFunc(GL_ALWAYS);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  ShaderVariant id = v;
  id.zone_id = true;
  id.accumulate = id.noise = id.mono = id.gain = id.contrast = false;
  GlProgram& ip = Program(id);
  ip.Use();
  SetPose(ip, X_WC);
  glUniform1f(ip.Uniform("u_z"), 0.0f);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_EQUAL);
  for (int zone = 0; zone < kZoneCount; ++zone) {
    ShaderVariant zv = v;
    zv.zone = zone;
    GlProgram& p = Program(zv);
    p.Use();
    SetPose(p, X_WC);
    glUniform1f(p.Uniform("u_scale"), static_cast<float>(scale));
    glUniform1f(p.Uniform("u_z"), 2.0f * ZoneDepth(zone) - 1.0f);
    if (v.contrast) SetContrast(p, scene);
    if (v.noise) SetNoise(p, scene);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glDisable(GL_DEPTH_TEST);
}

void Renderer::Impl::Draw(const Scene& scene, cv::Mat& out) {
  if (scene.X_WC.empty()) throw std::invalid_argument("Renderer::Render: the scene has no camera pose");
  if (!(scene.gain > 0.0) || !(scene.noise_sigma >= 0.0)) {
    throw std::invalid_argument("Renderer::Render: gain must be > 0 and noise_sigma >= 0");
  }
  if (!(scene.contrast > 0.0 && std::isfinite(scene.contrast))) {
    throw std::invalid_argument("Renderer::Render: contrast must be finite and > 0");
  }
  context->MakeCurrent();
  // Created before the textures are bound: creating a texture binds it to the active unit.
  if (scene.X_WC.size() > 1 && !accum) {
    accum = std::make_unique<AccumTarget>(camera.width(), camera.height(), kind == GroundKind::kGenerated);
  }
  ShaderVariant v;
  v.ground = kind;
  v.pinhole = !scene.distortion || camera.distortion().IsZero();
  v.border = border && kind != GroundKind::kGenerated;
  v.noise = scene.noise_sigma > 0.0;
  v.mono = camera.params().mono;
  v.contrast = scene.contrast != 1.0;
  if (!v.pinhole) {
    glActiveTexture(GL_TEXTURE0 + kUnitRays);
    if (rays == 0) rays = UploadRayTexture(camera.RayTable(true));
    glBindTexture(GL_TEXTURE_2D, rays);
  }
  glActiveTexture(GL_TEXTURE0 + kUnitGround);
  glBindTexture(kind == GroundKind::kTiledTexture ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D, ground_tex);
  if (detail_tex) {
    glActiveTexture(GL_TEXTURE0 + kUnitDetail);
    glBindTexture(GL_TEXTURE_2D, detail_tex);
  }
  glBindVertexArray(vao);
  if (scene.X_WC.size() == 1) {
    v.gain = scene.gain != 1.0;
    frame->Bind();
    DrawGround(v, scene.X_WC[0], scene.gain, scene);
  } else {
    // Motion blur: sum the sub-frames in float, then gain, contrast, noise and luma once.
    accum->BindAndClear();
    ShaderVariant sub = v;
    sub.accumulate = true;
    sub.contrast = false;
    sub.noise = false;
    sub.mono = false;
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ONE);
    for (const Eigen::Isometry3d& X_WC : scene.X_WC) {
      DrawGround(sub, X_WC, 1.0 / static_cast<double>(scene.X_WC.size()), scene);
    }
    glDisable(GL_BLEND);
    GlProgram& post = PostProgram(v.noise, v.mono, v.contrast);
    post.Use();
    glUniform1f(post.Uniform("u_scale"), static_cast<float>(scene.gain));
    if (v.contrast) SetContrast(post, scene);
    if (v.noise) SetNoise(post, scene);
    glActiveTexture(GL_TEXTURE0 + kUnitAccum);
    glBindTexture(GL_TEXTURE_2D, accum->texture());
    frame->Bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  frame->Read(out);
}

Renderer::Renderer(const CameraModel& camera, std::shared_ptr<const World> world, const RendererOptions& options)
    : impl_(std::make_unique<Impl>(camera, std::move(world), options)) {
  if (!impl_->world) throw std::invalid_argument("Renderer: null world");
  if (options.max_texture_size != 0 && options.max_texture_size < 3 * kPyramidAlign) {
    throw std::invalid_argument("RendererOptions.max_texture_size must be 0 or >= " +
                                std::to_string(3 * kPyramidAlign));
  }
  try {
    impl_->Init();
  } catch (...) {
    impl_->Destroy();
    throw;
  }
}

Renderer::~Renderer() { impl_->Destroy(); }

cv::Mat Renderer::Render(const Scene& scene) {
  cv::Mat out;
  impl_->Draw(scene, out);
  return out;
}

void Renderer::Render(const Scene& scene, cv::Mat& out) { impl_->Draw(scene, out); }

void Renderer::Release() { impl_->context->Release(); }

const std::string& Renderer::backend_name() const { return impl_->context->backend_name(); }
bool Renderer::software() const { return impl_->context->software(); }
const CameraModel& Renderer::camera() const { return impl_->camera; }
const World& Renderer::world() const { return *impl_->world; }
int Renderer::texture_tiles() const {
  if (impl_->kind == GroundKind::kGenerated) return 0;
  return impl_->plan.count();
}

}  // namespace boomerang::render
