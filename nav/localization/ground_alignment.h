#pragma once
// The 2D similarity (rotation, uniform scale, translation) that carries a frame's
// ground features onto the points they matched, by RANSAC, and the quality test that
// decides whether it is a fix. On flat ground with a good height the scale is 1: a scale
// far from 1 means the matches are wrong (or the height is), and the fix is refused.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "nav/localization/feature_matcher.h"
#include "nav/localization/ground_alignment_params.h"

namespace boomerang::nav {

struct GroundAlignment {
  bool found = false;     // RANSAC produced a transform
  bool accepted = false;  // ... and it passed the quality test
  // ... or at least its inlier part (enough of them, a high enough share), whatever its
  // scale and rotation: its scale then says something about the height.
  bool supported = false;
  std::string reason;  // why not, when not accepted
  double scale = 1.0;
  double angle_rad = 0.0;                                 // counter-clockwise
  Eigen::Vector2d center = Eigen::Vector2d::Zero();       // the point it was fitted about (the pivot)
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();  // of the pivot, m
  int matches = 0;
  int inliers = 0;
  double rms_m = 0.0;     // inlier residual, m
  double spread_m = 0.0;  // RMS distance of the inliers from their centroid, m

  // Where the transform puts a point.
  Eigen::Vector2d Apply(const Eigen::Vector2d& p) const;
};

// `pivot`: a point near the features (the predicted camera position): the fit runs in
// coordinates relative to it, which keeps OpenCV's single-precision solver exact.
GroundAlignment AlignGround(const std::vector<FeatureMatch>& matches, const Eigen::Vector2d& pivot,
                            const AlignmentParams& params);

}  // namespace boomerang::nav
