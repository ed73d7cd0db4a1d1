#include "render/image_pyramid.h"

#include <algorithm>
#include <string>

#include "render/input_error.h"

namespace boomerang::render {

namespace {

int RoundUp(int v, int m) { return (v + m - 1) / m * m; }

// Exact 2x2 box average with rounding: (a + b + c + d + 2) / 4.
cv::Mat Halve(const cv::Mat& src) {
  cv::Mat dst(src.rows / 2, src.cols / 2, CV_8UC3);
  for (int y = 0; y < dst.rows; ++y) {
    const auto* r0 = src.ptr<cv::Vec3b>(2 * y);
    const auto* r1 = src.ptr<cv::Vec3b>(2 * y + 1);
    auto* out = dst.ptr<cv::Vec3b>(y);
    for (int x = 0; x < dst.cols; ++x) {
      for (int c = 0; c < 3; ++c) {
        const int sum = r0[2 * x][c] + r0[2 * x + 1][c] + r1[2 * x][c] + r1[2 * x + 1][c];
        out[x][c] = static_cast<unsigned char>((sum + 2) >> 2);
      }
    }
  }
  return dst;
}

}  // namespace

ImagePyramid BuildPyramid(const cv::Mat& image, int fill_grey) {
  if (image.empty() || image.cols < 1 || image.rows < 1) throw InputError("orthophoto image has size 0");
  if (image.type() != CV_8UC3) throw InputError("orthophoto image must be 8-bit, 3 channels");
  ImagePyramid p;
  p.width = image.cols;
  p.height = image.rows;
  p.padded_width = RoundUp(image.cols, kPyramidAlign);
  p.padded_height = RoundUp(image.rows, kPyramidAlign);
  p.fill_grey = fill_grey;
  cv::Mat level0;
  cv::copyMakeBorder(image, level0, 0, p.padded_height - image.rows, 0, p.padded_width - image.cols,
                     cv::BORDER_CONSTANT, cv::Scalar::all(fill_grey));
  p.levels.push_back(level0);
  for (int i = 1; i <= kPyramidTopLevel; ++i) p.levels.push_back(Halve(p.levels.back()));
  return p;
}

TilePlan PlanTiles(int padded_width, int padded_height, int max_texture_size) {
  TilePlan plan;
  if (padded_width <= max_texture_size && padded_height <= max_texture_size) {
    plan.core_w = plan.tile_w = padded_width;
    plan.core_h = plan.tile_h = padded_height;
    return plan;
  }
  plan.tiled = true;
  plan.margin = kPyramidAlign;
  const int core = (max_texture_size - 2 * plan.margin) / kPyramidAlign * kPyramidAlign;
  if (core < kPyramidAlign) {
    throw InputError("GL texture size limit " + std::to_string(max_texture_size) +
                     " is too small to tile an image (needs >= " + std::to_string(3 * kPyramidAlign) + ")");
  }
  plan.core_w = std::min(core, padded_width);
  plan.core_h = std::min(core, padded_height);
  plan.tiles_x = (padded_width + plan.core_w - 1) / plan.core_w;
  plan.tiles_y = (padded_height + plan.core_h - 1) / plan.core_h;
  plan.tile_w = plan.core_w + 2 * plan.margin;
  plan.tile_h = plan.core_h + 2 * plan.margin;
  return plan;
}

cv::Mat TileLevel(const ImagePyramid& pyramid, const TilePlan& plan, int tx, int ty, int level) {
  const cv::Mat& src = pyramid.levels.at(level);
  if (!plan.tiled) return src;
  const int x0 = (tx * plan.core_w - plan.margin) >> level;
  const int y0 = (ty * plan.core_h - plan.margin) >> level;
  const int w = plan.tile_w >> level;
  const int h = plan.tile_h >> level;
  // The part inside the pyramid, fill around it.
  cv::Mat tile(h, w, CV_8UC3, cv::Scalar::all(pyramid.fill_grey));
  const cv::Rect inside = cv::Rect(x0, y0, w, h) & cv::Rect(0, 0, src.cols, src.rows);
  if (inside.area() > 0) src(inside).copyTo(tile(inside - cv::Point(x0, y0)));
  return tile;
}

}  // namespace boomerang::render
