#pragma once
// Projecting pixels onto the ground: the horizon margin and the camera's mount
// (nav/vision/ground_projection.h).
#include <Eigen/Core>

#include "rig/base/params.h"

namespace boomerang::nav {

struct GroundProjectorParams {
  // Rays must point at least this far below the horizon, rad. Near the
  // horizon a tiny attitude error moves the ground point very far.
  double min_depression_rad = 0.0;
  // Camera position in the body frame (FLU), m.
  Eigen::Vector3d p_BC = Eigen::Vector3d::Zero();

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("min_depression_rad", min_depression_rad, "rad", Range::Below(0, 1.5707963267948966));
    a->Derived("p_BC", p_BC, "m", Range::Any(), "camera.mount.p_BC");
  }
};

}  // namespace boomerang::nav
