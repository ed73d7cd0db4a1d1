#pragma once
// A CPU mip pyramid of an orthophoto, built once and shared by every renderer (and every
// thread) that draws it. The image is padded with the world's fill grey to a multiple of
// 2^levels so that every level is an exact 2x2 box average of the one below: the GL
// texture then holds the same texels whatever the GPU, and a tiled texture (see
// TilePlan) holds exactly the texels of the untiled one. Outside the padded image the
// texture's border is the fill too, so the shader needs no bounds test.
#include <opencv2/core.hpp>
#include <vector>

namespace boomerang::render {

// Levels above this are not built (GL_TEXTURE_MAX_LEVEL): 64x minification, enough for
// any drone altitude over imagery of 0.05 m per pixel or coarser.
constexpr int kPyramidTopLevel = 6;
constexpr int kPyramidAlign = 1 << kPyramidTopLevel;

struct ImagePyramid {
  int width = 0;  // the image, px
  int height = 0;
  int padded_width = 0;  // multiples of kPyramidAlign
  int padded_height = 0;
  int fill_grey = 0;            // the padding, and what lies beyond the texture
  std::vector<cv::Mat> levels;  // CV_8UC3 (BGR); level i is padded / 2^i
};

// Throws InputError for an empty image; `image` must be CV_8UC3.
ImagePyramid BuildPyramid(const cv::Mat& image, int fill_grey);

// How a padded image is split into texture tiles no larger than max_texture_size. Tiles
// share one size (they are layers of one array texture): a core of core_w x core_h texels
// plus `margin` texels of the neighbours on each side, so filtering at any level up to
// kPyramidTopLevel never needs texels from another tile.
struct TilePlan {
  bool tiled = false;  // false: one plain texture of the padded size
  int tiles_x = 1;
  int tiles_y = 1;
  int core_w = 0;
  int core_h = 0;
  int margin = 0;
  int tile_w = 0;  // core_w + 2 margin (padded_width when not tiled)
  int tile_h = 0;
  int count() const { return tiles_x * tiles_y; }
};

// Throws InputError when max_texture_size is too small to tile with.
TilePlan PlanTiles(int padded_width, int padded_height, int max_texture_size);

// Level `level` of tile (tx, ty): the pyramid's texels of that tile, fill beyond the
// pyramid's edges (as the untiled texture's border).
cv::Mat TileLevel(const ImagePyramid& pyramid, const TilePlan& plan, int tx, int ty, int level);

}  // namespace boomerang::render
