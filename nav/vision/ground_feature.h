#pragma once
// One keypoint of a frame, projected onto the ground: the unit the map stores and the
// matchers compare.
#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

namespace boomerang::nav {

struct GroundFeature {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // m, nav frame x, y on the ground
  std::array<std::uint8_t, 32> descriptor{};      // ORB
  float strength = 0.0f;                          // detector response
  cv::Point2f pixel;                              // in the undistorted frame, px
};

}  // namespace boomerang::nav
