#include "render/generated_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "rig/base/rng.h"

namespace boomerang::render {

namespace {

constexpr int kN = GeneratedWorld::kNoiseSize;

// Tileable value noise: a random lattice of `cells` x `cells` (a power of two dividing
// kN) over the texture, interpolated with a quintic fade.
void AddValueNoise(std::vector<double>& field, int cells, double weight, Rng& rng) {
  std::vector<double> lattice(static_cast<std::size_t>(cells) * cells);
  for (double& v : lattice) v = rng.Uniform01();
  const int mask = cells - 1;
  // Per column (and, the same, per row): the lattice cell and the fade weight.
  std::vector<int> cell(kN);
  std::vector<double> fade(kN);
  for (int i = 0; i < kN; ++i) {
    const double f = static_cast<double>(i) * cells / kN;
    cell[i] = static_cast<int>(std::floor(f));
    const double t = f - cell[i];
    fade[i] = t * t * t * (t * (t * 6 - 15) + 10);
  }
  for (int y = 0; y < kN; ++y) {
    const double* row0 = &lattice[static_cast<std::size_t>(cell[y] & mask) * cells];
    const double* row1 = &lattice[static_cast<std::size_t>((cell[y] + 1) & mask) * cells];
    const double sy = fade[y];
    double* out = &field[static_cast<std::size_t>(y) * kN];
    for (int x = 0; x < kN; ++x) {
      const int x0 = cell[x] & mask, x1 = (cell[x] + 1) & mask;
      const double sx = fade[x];
      const double a = row0[x0] + (row0[x1] - row0[x0]) * sx;
      const double b = row1[x0] + (row1[x1] - row1[x0]) * sx;
      out[x] += weight * (a + (b - a) * sy);
    }
  }
}

// Replaces each value by its quantile in (0, 1): a histogram of 65536 bins, linear within
// a bin, so the map is monotonic and continuous and thresholds mean area fractions.
void Equalise(const std::vector<double>& field, cv::Mat& out, int channel) {
  constexpr int kBins = 65536;
  const auto [lo_it, hi_it] = std::minmax_element(field.begin(), field.end());
  const double lo = *lo_it, span = std::max(*hi_it - lo, 1e-300);
  std::vector<double> pos(field.size());
  std::vector<int> count(kBins + 1, 0);
  for (std::size_t i = 0; i < field.size(); ++i) {
    pos[i] = (field[i] - lo) / span * kBins;
    ++count[std::min(kBins, static_cast<int>(pos[i]))];
  }
  std::vector<double> below(kBins + 2, 0.0);
  for (int b = 0; b <= kBins; ++b) below[b + 1] = below[b] + count[b];
  const double n = static_cast<double>(field.size());
  for (std::size_t i = 0; i < field.size(); ++i) {
    const int b = std::min(kBins, static_cast<int>(pos[i]));
    const double q = (below[b] + (pos[i] - b) * count[b] + 0.5) / (n + 1.0);
    const int y = static_cast<int>(i) / kN, x = static_cast<int>(i) % kN;
    if (out.type() == CV_32FC4) {
      out.at<cv::Vec4f>(y, x)[channel] = static_cast<float>(q);
    } else {
      out.at<cv::Vec4b>(y, x)[channel] = static_cast<unsigned char>(std::min(255.0, std::floor(q * 256.0)));
    }
  }
}

cv::Mat MakeNoise(Rng& rng, std::initializer_list<std::pair<int, double>> octaves, int type) {
  cv::Mat out(kN, kN, type);
  for (int c = 0; c < 4; ++c) {
    std::vector<double> field(static_cast<std::size_t>(kN) * kN, 0.0);
    for (const auto& [cells, weight] : octaves) AddValueNoise(field, cells, weight, rng);
    Equalise(field, out, c);
  }
  return out;
}

}  // namespace

GeneratedWorld::GeneratedWorld(const GeneratedWorldParams& params) : params_(params) {
  ValidateParams("world", params);
  Rng macro_rng = Rng::Stream(params.seed, "render/generated_world/macro");
  macro_ = MakeNoise(macro_rng, {{8, 1.0}, {16, 0.5}, {32, 0.25}, {64, 0.12}}, CV_32FC4);
  Rng detail_rng = Rng::Stream(params.seed, "render/generated_world/detail");
  detail_ = MakeNoise(detail_rng, {{16, 0.6}, {32, 0.6}, {64, 0.5}, {128, 0.45}, {256, 0.4}}, CV_8UC4);
  Rng seed_rng = Rng::Stream(params.seed, "render/generated_world/shader");
  for (auto& s : shader_seed_) s = static_cast<std::uint32_t>(seed_rng.NextU64() >> 32);
}

}  // namespace boomerang::render
