#pragma once
// Synthetic ground features with distinct random descriptors, for localisation tests.
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "nav/mapping/grid_map.h"
#include "nav/vision/ground_feature.h"

namespace boomerang::nav::test {

// n features scattered over a square of side `size_m` around `center`.
inline std::vector<GroundFeature> ScatteredFeatures(int n, const Eigen::Vector2d& center, double size_m,
                                                    std::uint64_t seed) {
  cv::RNG rng(seed);
  std::vector<GroundFeature> out(static_cast<std::size_t>(n));
  for (GroundFeature& f : out) {
    f.p_W = center + Eigen::Vector2d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)) * size_m;
    for (auto& b : f.descriptor) b = static_cast<std::uint8_t>(rng.uniform(0, 256));
    f.strength = 1.0f;
  }
  return out;
}

// The features as they would be projected with a pose that is off: rotated by `angle`
// about `pivot` and shifted by `shift` (the inverse of what localisation must find).
inline std::vector<GroundFeature> Misplaced(std::vector<GroundFeature> f, const Eigen::Vector2d& pivot, double angle,
                                            const Eigen::Vector2d& shift) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (GroundFeature& g : f) {
    const Eigen::Vector2d d = g.p_W - pivot;
    g.p_W = pivot + shift + Eigen::Vector2d(c * d.x() - s * d.y(), s * d.x() + c * d.y());
  }
  return f;
}

inline GridMap MapOf(const std::vector<GroundFeature>& features, std::uint32_t first_frame = 0) {
  GridMap map;
  for (const GroundFeature& f : features) {
    MapPoint p;
    p.p_W = f.p_W;
    p.descriptor = f.descriptor;
    p.strength = f.strength;
    p.first_frame = first_frame;
    map.Insert(p);
  }
  return map;
}

}  // namespace boomerang::nav::test
