#pragma once
// Projecting pixels onto the ground: the horizon margin and the camera's mount
// (nav/vision/ground_projection.h).
#include <Eigen/Core>

namespace boomerang::nav {

struct GroundProjectorParams {
  // Rays must point at least this far below the horizon, rad, [0, pi/2). Near the
  // horizon a tiny attitude error moves the ground point very far.
  double min_depression_rad = 0.0;
  // Camera position in the body frame (FLU), m.
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();
};

}  // namespace boomerang::nav
