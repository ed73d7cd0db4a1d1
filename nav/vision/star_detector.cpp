#include "nav/vision/star_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace boomerang::nav {
namespace {

// Strongest first; ties by position and size so the order never depends on the scan.
bool Stronger(const cv::KeyPoint& a, const cv::KeyPoint& b) {
  if (a.response != b.response) return a.response > b.response;
  if (a.pt.y != b.pt.y) return a.pt.y < b.pt.y;
  if (a.pt.x != b.pt.x) return a.pt.x < b.pt.x;
  return a.size < b.size;
}

int Sign(float v) { return (v > 0.0f) - (v < 0.0f); }

}  // namespace

const std::vector<StarScale>& StarDetector::AllScales() {
  // Scales 1-7: the octagon pairs of the CenSurE paper, (m, n) inner then outer. Beyond
  // them the paper only says the octagons scale linearly; ours keep the inner/outer width
  // ratio near the paper's (0.47) and grow the outer reach by about 1.27 per scale, with
  // near-regular octagons (m close to w / (1 + sqrt 2)).
  static const std::vector<StarScale> scales = {
      {3, 0, 5, 2},   {3, 1, 5, 3},   {3, 2, 7, 3},    {5, 2, 9, 4},     {5, 3, 9, 7},     {5, 4, 13, 7},
      {5, 5, 15, 10}, {9, 6, 19, 13}, {11, 8, 23, 17}, {13, 10, 29, 21}, {17, 13, 37, 27},
  };
  return scales;
}

std::int64_t StarDetector::OctagonArea(int m, int n) {
  return static_cast<std::int64_t>(m) * m + 4LL * m * n + 2LL * n * n - 2LL * n;
}

cv::Mat StarDetector::OctagonMask(int m, int n) {
  const int w = m + 2 * n;
  cv::Mat mask(w, w, CV_8UC1, cv::Scalar(0));
  const int h = (w - 1) / 2;
  for (int r = 0; r < w; ++r) {
    // Rows of the top (bottom) trapezoid widen (narrow) by one pixel on each side.
    int half = h;
    if (r < n) half = (m - 1) / 2 + r;
    if (r >= n + m) half = (m - 1) / 2 + (w - 1 - r);
    for (int c = h - half; c <= h + half; ++c) mask.at<std::uint8_t>(r, c) = 1;
  }
  return mask;
}

StarDetector::StarDetector(const StarDetectorParams& params) : params_(params) {
  ValidateParams("star", params);
  for (const StarScale& s : AllScales()) {
    if (s.Reach() <= params.max_size) scales_.push_back(s);
  }
}

cv::Ptr<StarDetector> StarDetector::create(const StarDetectorParams& params) {
  return cv::makePtr<StarDetector>(params);
}

void StarDetector::BuildTables(const cv::Mat& grey) {
  rows_ = grey.rows;
  cols_ = grey.cols;
  stride_ = cols_ + 1;
  const std::size_t n = static_cast<std::size_t>(rows_ + 1) * static_cast<std::size_t>(stride_);
  integral_.assign(n, 0);
  diag_.assign(n, 0);
  anti_diag_.assign(n, 0);
  row_sum_.assign(static_cast<std::size_t>(stride_), 0);
  for (int y = 0; y < rows_; ++y) {
    const std::uint8_t* src = grey.ptr<std::uint8_t>(y);
    const std::size_t row = static_cast<std::size_t>(y + 1) * stride_;
    const std::size_t up = static_cast<std::size_t>(y) * stride_;
    std::int64_t acc = 0;
    for (int x = 0; x < cols_; ++x) {
      acc += src[x];
      row_sum_[static_cast<std::size_t>(x + 1)] = acc;
    }
    for (int i = 0; i <= cols_; ++i) {  // i = x + 1; i = 0 is x = -1, where R = 0
      const std::int64_t r = row_sum_[static_cast<std::size_t>(i)];
      integral_[row + i] = integral_[up + i] + r;
      diag_[row + i] = r + (i > 0 ? diag_[up + i - 1] : 0);
      // Up-right: beyond the last column R stays the full row sum, so clamp there.
      anti_diag_[row + i] = r + anti_diag_[up + std::min(i + 1, cols_)];
    }
  }
}

std::vector<StarDetector::Tap> StarDetector::OctagonTaps(int m, int n) const {
  // The sum over the octagon centred on (x, y) as +-T[(y + dy + 1) * stride + x + dx + 1]
  // for a fixed list of (table, dy, dx): the same look-ups for every pixel.
  std::vector<Tap> taps;
  const auto tap = [&](const std::vector<std::int64_t>& t, int dy, int dx, int sign) {
    taps.push_back({t.data(), static_cast<std::ptrdiff_t>(dy) * stride_ + dx, sign});
  };
  const int h = (m + 2 * n - 1) / 2;
  const int da = -(m - 1) / 2, db = (m - 1) / 2;  // the top and bottom sides
  const int dy0 = -h;                             // top row
  const int dym = dy0 + n;                        // first row of the full-width middle
  const int dy1 = dym + m;                        // first row of the bottom trapezoid
  // The middle rectangle, rows dym .. dy1 - 1, columns -h .. h.
  tap(integral_, dy1 - 1, h, +1);
  tap(integral_, dym - 1, h, -1);
  tap(integral_, dy1 - 1, -h - 1, -1);
  tap(integral_, dym - 1, -h - 1, +1);
  if (n > 0) {
    // Top trapezoid, row k spans [da - k, db + k]: right ends on a down-right diagonal,
    // left ends (excluded, da - 1 - k) on an up-right one.
    tap(diag_, dym - 1, db + n - 1, +1);
    tap(diag_, dy0 - 1, db - 1, -1);
    tap(anti_diag_, dym - 1, da - n, -1);
    tap(anti_diag_, dy0 - 1, da, +1);
    // Bottom trapezoid, row k spans [-h + 1 + k, h - 1 - k].
    tap(anti_diag_, dy1 + n - 1, db, +1);
    tap(anti_diag_, dy1 - 1, h, -1);
    tap(diag_, dy1 + n - 1, da - 1, -1);
    tap(diag_, dy1 - 1, -h - 1, +1);
  }
  return taps;
}

void StarDetector::Responses(const StarScale& s, cv::Mat& out) const {
  out.create(rows_, cols_, CV_32FC1);
  out.setTo(cv::Scalar(0));
  const int reach = s.Reach();
  // Means by multiplying with the reciprocal areas (a division per pixel would cost more
  // than all the look-ups).
  const double inner_scale = 1.0 / static_cast<double>(OctagonArea(s.inner_m, s.inner_n));
  const double ring_scale =
      1.0 / static_cast<double>(OctagonArea(s.outer_m, s.outer_n) - OctagonArea(s.inner_m, s.inner_n));
  const std::vector<Tap> inner = OctagonTaps(s.inner_m, s.inner_n), outer = OctagonTaps(s.outer_m, s.outer_n);
  for (int y = reach; y < rows_ - reach; ++y) {
    float* dst = out.ptr<float>(y);
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(y + 1) * stride_ + 1;
    for (int x = reach; x < cols_ - reach; ++x) {
      const std::ptrdiff_t base = row + x;
      std::int64_t in = 0, all = 0;
      for (const Tap& t : inner) in += t.sign * t.table[base + t.offset];
      for (const Tap& t : outer) all += t.sign * t.table[base + t.offset];
      dst[x] = static_cast<float>(static_cast<double>(in) * inner_scale - static_cast<double>(all - in) * ring_scale);
    }
  }
}

cv::Mat StarDetector::Response(const cv::Mat& grey, int index) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("StarDetector::Response: image must be CV_8UC1");
  if (index < 0 || index >= static_cast<int>(scales_.size())) {
    throw std::invalid_argument("StarDetector::Response: no such scale");
  }
  BuildTables(grey);
  cv::Mat out;
  Responses(scales_[static_cast<std::size_t>(index)], out);
  return out;
}

bool StarDetector::IsLine(const cv::Mat& response, int x, int y, int radius, int reach) const {
  // Central differences need the response one pixel either side: stay reach + 1 inside.
  const int x0 = std::max(x - radius, reach + 1), x1 = std::min(x + radius, cols_ - reach - 2);
  const int y0 = std::max(y - radius, reach + 1), y1 = std::min(y + radius, rows_ - reach - 2);
  double lxx = 0.0, lyy = 0.0, lxy = 0.0;
  double bxx = 0.0, byy = 0.0, bxy = 0.0;
  for (int v = y0; v <= y1; ++v) {
    const float* row = response.ptr<float>(v);
    const float* above = response.ptr<float>(v - 1);
    const float* below = response.ptr<float>(v + 1);
    for (int u = x0; u <= x1; ++u) {
      const float dx = 0.5f * (row[u + 1] - row[u - 1]);
      const float dy = 0.5f * (below[u] - above[u]);
      lxx += static_cast<double>(dx) * dx;
      lyy += static_cast<double>(dy) * dy;
      lxy += static_cast<double>(dx) * dy;
      const int sx = Sign(dx), sy = Sign(dy);
      bxx += sx * sx;
      byy += sy * sy;
      bxy += sx * sy;
    }
  }
  const double det = lxx * lyy - lxy * lxy;
  const double trace = lxx + lyy;
  if (!(det > 0.0) || trace * trace > params_.line_threshold_projected * det) return true;
  const double bdet = bxx * byy - bxy * bxy;
  const double btrace = bxx + byy;
  return !(bdet > 0.0) || btrace * btrace > params_.line_threshold_binarized * bdet;
}

void StarDetector::detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                                    cv::OutputArray descriptors, bool useProvidedKeypoints) {
  if (useProvidedKeypoints || descriptors.needed()) {
    CV_Error(cv::Error::StsNotImplemented, "StarDetector detects only; it computes no descriptors");
  }
  keypoints.clear();
  const cv::Mat src = image.getMat();
  if (src.empty()) return;
  if (src.type() == CV_8UC3) {
    cv::cvtColor(src, grey_, cv::COLOR_BGR2GRAY);
  } else if (src.type() == CV_8UC1) {
    grey_ = src;
  } else {
    CV_Error(cv::Error::StsBadArg, "StarDetector: image must be CV_8UC1 or CV_8UC3");
  }
  const cv::Mat mask_mat = mask.getMat();
  if (!mask_mat.empty() && (mask_mat.type() != CV_8UC1 || mask_mat.size() != grey_.size())) {
    CV_Error(cv::Error::StsBadArg, "StarDetector: the mask must be CV_8UC1 of the image's size");
  }
  BuildTables(grey_);
  const int count = static_cast<int>(scales_.size());
  responses_.resize(scales_.size());
  for (std::size_t s = 0; s < scales_.size(); ++s) Responses(scales_[s], responses_[s]);

  const int r = params_.suppress_nonmax_size / 2;
  const float threshold = static_cast<float>(params_.response_threshold);
  for (int s = 1; s + 1 < count; ++s) {
    const StarScale& scale = scales_[static_cast<std::size_t>(s)];
    // The window must see defined responses at the coarser neighbour, which reaches furthest.
    const int border = scales_[static_cast<std::size_t>(s + 1)].Reach() + r;
    const cv::Mat& here = responses_[static_cast<std::size_t>(s)];
    for (int y = border; y < rows_ - border; ++y) {
      const float* row = here.ptr<float>(y);
      for (int x = border; x < cols_ - border; ++x) {
        const float v = row[x];
        if (!(std::abs(v) > threshold)) continue;
        if (!mask_mat.empty() && mask_mat.at<std::uint8_t>(y, x) == 0) continue;
        const bool bright = v > 0.0f;
        // An extremum over (x, y, scale); on an exact tie the first in (scale, y, x) order wins.
        bool extremum = true;
        for (int ds = -1; ds <= 1 && extremum; ++ds) {
          const cv::Mat& other = responses_[static_cast<std::size_t>(s + ds)];
          for (int dy = -r; dy <= r && extremum; ++dy) {
            const float* orow = other.ptr<float>(y + dy);
            for (int dx = -r; dx <= r; ++dx) {
              if (ds == 0 && dy == 0 && dx == 0) continue;
              const float q = orow[x + dx];
              const bool later = ds > 0 || (ds == 0 && (dy > 0 || (dy == 0 && dx > 0)));
              const bool beaten = bright ? (q > v || (q == v && !later)) : (q < v || (q == v && !later));
              if (beaten) {
                extremum = false;
                break;
              }
            }
          }
        }
        if (!extremum) continue;
        const int radius = std::max(2, (scale.InnerWidth() - 1) / 2);
        if (IsLine(here, x, y, radius, scale.Reach())) continue;
        keypoints.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(scale.OuterWidth()),
                               -1.0f, std::abs(v), 0, -1);
      }
    }
  }
  std::sort(keypoints.begin(), keypoints.end(), Stronger);
}

}  // namespace boomerang::nav
