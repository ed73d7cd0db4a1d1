#include "render/gl_textures.h"

#include <cstdio>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "render/gl_program.h"

#ifndef GL_CLAMP_TO_BORDER
#define GL_CLAMP_TO_BORDER 0x812D
#endif
#ifndef GL_TEXTURE_BORDER_COLOR
#define GL_TEXTURE_BORDER_COLOR 0x1004
#endif

namespace boomerang::render {

namespace {

void SetBorder(GLenum target, int fill_grey) {
  const float f = static_cast<float>(fill_grey) / 255.0f;
  const GLfloat colour[4] = {f, f, f, 1.0f};
  glTexParameterfv(target, GL_TEXTURE_BORDER_COLOR, colour);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
}

void SetSampling(GLenum target, GLint wrap, int max_level, bool mip) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, mip ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, mip ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, wrap);
  glTexParameteri(target, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, max_level);
}

// Box-filtered halving of a CV_8UC4 or CV_32FC4 image with wrap-around (the image tiles).
template <typename T>
cv::Mat HalveRgba(const cv::Mat& src) {
  cv::Mat dst(std::max(1, src.rows / 2), std::max(1, src.cols / 2), src.type());
  for (int y = 0; y < dst.rows; ++y) {
    const int y0 = (2 * y) % src.rows, y1 = (2 * y + 1) % src.rows;
    for (int x = 0; x < dst.cols; ++x) {
      const int x0 = (2 * x) % src.cols, x1 = (2 * x + 1) % src.cols;
      for (int c = 0; c < 4; ++c) {
        const auto& a = src.at<cv::Vec<T, 4>>(y0, x0)[c];
        const auto& b = src.at<cv::Vec<T, 4>>(y0, x1)[c];
        const auto& d = src.at<cv::Vec<T, 4>>(y1, x0)[c];
        const auto& e = src.at<cv::Vec<T, 4>>(y1, x1)[c];
        if constexpr (std::is_same_v<T, float>) {
          dst.at<cv::Vec<T, 4>>(y, x)[c] = 0.25f * ((a + b) + (d + e));
        } else {
          dst.at<cv::Vec<T, 4>>(y, x)[c] = static_cast<T>((a + b + d + e + 2) >> 2);
        }
      }
    }
  }
  return dst;
}

}  // namespace

bool HasBorderClamp() {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  int major = 0, minor = 0;
  if (version && std::sscanf(version, "OpenGL ES %d.%d", &major, &minor) == 2 &&
      (major > 3 || (major == 3 && minor >= 2))) {
    return true;
  }
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const char* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (e &&
        (std::strcmp(e, "GL_EXT_texture_border_clamp") == 0 || std::strcmp(e, "GL_OES_texture_border_clamp") == 0)) {
      return true;
    }
  }
  return false;
}

GLuint UploadPyramidTexture(const ImagePyramid& pyramid, bool border) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int levels = static_cast<int>(pyramid.levels.size());
  glTexStorage2D(GL_TEXTURE_2D, levels, GL_RGB8, pyramid.padded_width, pyramid.padded_height);
  for (int i = 0; i < levels; ++i) {
    const cv::Mat& m = pyramid.levels[i];
    glTexSubImage2D(GL_TEXTURE_2D, i, 0, 0, m.cols, m.rows, GL_RGB, GL_UNSIGNED_BYTE, m.data);
  }
  SetSampling(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, levels - 1, true);
  if (border) SetBorder(GL_TEXTURE_2D, pyramid.fill_grey);
  CheckGl("orthophoto texture upload");
  return tex;
}

GLuint UploadPyramidTiles(const ImagePyramid& pyramid, const TilePlan& plan, bool border) {
  GLint max_layers = 0;
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &max_layers);
  if (plan.count() > max_layers) {
    throw std::runtime_error("orthophoto needs " + std::to_string(plan.count()) + " tiles; GL allows " +
                             std::to_string(max_layers) + " array layers");
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D_ARRAY, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const int levels = static_cast<int>(pyramid.levels.size());
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, levels, GL_RGB8, plan.tile_w, plan.tile_h, plan.count());
  for (int ty = 0; ty < plan.tiles_y; ++ty) {
    for (int tx = 0; tx < plan.tiles_x; ++tx) {
      for (int i = 0; i < levels; ++i) {
        const cv::Mat m = TileLevel(pyramid, plan, tx, ty, i);
        glTexSubImage3D(GL_TEXTURE_2D_ARRAY, i, 0, 0, ty * plan.tiles_x + tx, m.cols, m.rows, 1, GL_RGB,
                        GL_UNSIGNED_BYTE, m.data);
      }
    }
  }
  SetSampling(GL_TEXTURE_2D_ARRAY, GL_CLAMP_TO_EDGE, levels - 1, true);
  if (border) SetBorder(GL_TEXTURE_2D_ARRAY, pyramid.fill_grey);
  CheckGl("orthophoto tile upload");
  return tex;
}

GLuint UploadNoiseTexture(const cv::Mat& rgba) {
  CV_Assert(rgba.type() == CV_8UC4 || rgba.type() == CV_32FC4);
  const bool is_float = rgba.type() == CV_32FC4;
  std::vector<cv::Mat> levels{rgba};
  while (levels.back().cols > 1 || levels.back().rows > 1) {
    levels.push_back(is_float ? HalveRgba<float>(levels.back()) : HalveRgba<unsigned char>(levels.back()));
  }
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, is_float ? 4 : 1);
  glTexStorage2D(GL_TEXTURE_2D, static_cast<GLsizei>(levels.size()), is_float ? GL_RGBA16F : GL_RGBA8, rgba.cols,
                 rgba.rows);
  for (std::size_t i = 0; i < levels.size(); ++i) {
    glTexSubImage2D(GL_TEXTURE_2D, static_cast<GLint>(i), 0, 0, levels[i].cols, levels[i].rows, GL_RGBA,
                    is_float ? GL_FLOAT : GL_UNSIGNED_BYTE, levels[i].data);
  }
  SetSampling(GL_TEXTURE_2D, GL_REPEAT, static_cast<int>(levels.size()) - 1, true);
  CheckGl("noise texture upload");
  return tex;
}

GLuint UploadRayTexture(const cv::Mat& rays) {
  CV_Assert(rays.type() == CV_32FC2 && rays.isContinuous());
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RG32F, rays.cols, rays.rows);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, rays.cols, rays.rows, GL_RG, GL_FLOAT, rays.data);
  SetSampling(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, 0, false);
  CheckGl("ray texture upload");
  return tex;
}

namespace {
GLuint AttachDepth(int width, int height) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb);
  return rb;
}
}  // namespace

FrameTarget::FrameTarget(int width, int height, bool mono, bool depth) : width_(width), height_(height), mono_(mono) {
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  if (mono_) {
    // Read grey straight back where the driver reads GL_RED from an R8 target.
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    GLint format = 0, type = 0;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &format);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE, &type);
    read_red_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE && format == GL_RED &&
                type == GL_UNSIGNED_BYTE;
  }
  if (!read_red_) {
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    rgba_.create(height_, width_, CV_8UC4);
  }
  if (depth) depth_ = AttachDepth(width_, height_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("GL: the offscreen framebuffer is incomplete");
  }
  CheckGl("framebuffer setup");
}

FrameTarget::~FrameTarget() {
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteFramebuffers(1, &fbo_);
}

void FrameTarget::Bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
}

void FrameTarget::Read(cv::Mat& out) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (read_red_) {
    out.create(height_, width_, CV_8UC1);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_UNSIGNED_BYTE, out.data);
  } else {
    glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data);
    // The channels already hold B, G, R (the textures are OpenCV's BGR bytes).
    if (mono_) {
      out.create(height_, width_, CV_8UC1);
      cv::extractChannel(rgba_, out, 0);
    } else {
      out.create(height_, width_, CV_8UC3);
      cv::cvtColor(rgba_, out, cv::COLOR_BGRA2BGR);
    }
  }
  CheckGl("glReadPixels");
}

AccumTarget::AccumTarget(int width, int height, bool depth) : width_(width), height_(height) {
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_RGBA16F, width, height);
  SetSampling(GL_TEXTURE_2D, GL_CLAMP_TO_EDGE, 0, false);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  if (depth) depth_ = AttachDepth(width, height);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("GL: motion blur needs a renderable RGBA16F target (EXT_color_buffer_half_float)");
  }
  CheckGl("accumulation target setup");
}

AccumTarget::~AccumTarget() {
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
}

void AccumTarget::BindAndClear() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace boomerang::render
