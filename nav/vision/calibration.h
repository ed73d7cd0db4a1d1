#pragma once
// Zhang's camera calibration (cv::calibrateCamera) from views of a planar target: the
// camera matrix and Brown-Conrady distortion (k1, k2, p1, p2, k3), with the RMS
// reprojection error overall and per view.
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav/vision/camera_intrinsics.h"
#include "rig/base/bad_input.h"
#include "rig/base/params.h"

namespace boomerang::nav {

// Calibration impossible from the input (too few views, mismatched points). The CLI maps
// it to exit code 2.
class CalibrationError : public BadInput {
 public:
  using BadInput::BadInput;
};

struct CalibrationParams {
  // Hold k3 at 0. OpenCV's advice for ordinary (non-fisheye) lenses: k3 is poorly
  // constrained and trades off against k1 and k2.
  bool fix_k3 = true;
  // Hold p1 = p2 = 0 (no tangential distortion).
  bool fix_tangential = false;
  // Hold fx / fy at the initial guess's ratio, 1 (square pixels).
  bool fix_aspect_ratio = false;
  // Hold the principal point at the image centre (as cv::calibrateCamera initialises it).
  bool fix_principal_point = false;
  // Levenberg-Marquardt termination: at most max_iterations or a relative change below
  // epsilon.
  int max_iterations = 200;
  double epsilon = 1e-12;
  // Fewest views with the board found; more, with the board in every part of
  // the frame (corners included), constrain distortion far better.
  int min_views = 3;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("fix_k3", fix_k3);
    a->Visit("fix_tangential", fix_tangential);
    a->Visit("fix_aspect_ratio", fix_aspect_ratio);
    a->Visit("fix_principal_point", fix_principal_point);
    a->Visit("max_iterations", max_iterations, "", Range::Between(1, 10000));
    a->Visit("epsilon", epsilon, "", Range{0.0, 1.0, true, true});
    a->Visit("min_views", min_views, "", Range::Between(3, 1000));
  }
};

// One image with the target found: matching object (target frame, m) and image (px) points.
struct CalibrationView {
  std::vector<cv::Point3f> object_points;
  std::vector<cv::Point2f> image_points;
  std::string name;  // the image's file or frame, for reports
};

struct CalibrationResult {
  CameraIntrinsics intrinsics;
  double rms_px = 0.0;                  // RMS reprojection error over all points
  std::vector<double> per_view_rms_px;  // one per view, in input order
  std::vector<std::string> view_names;
  int views_used = 0;
  // 1-sigma uncertainty of fx, fy, cx, cy (px) and k1, k2, p1, p2, k3 from the Jacobian
  // (0 for held parameters).
  cv::Vec<double, 9> std_dev = cv::Vec<double, 9>::all(0.0);
  bool k3_fixed = true;
};

// Throws std::invalid_argument for params out of range, CalibrationError for fewer than
// min_views views, a view with fewer than 4 points or mismatched counts, or an image
// size of 0.
CalibrationResult Calibrate(const std::vector<CalibrationView>& views, cv::Size image_size,
                            const CalibrationParams& params = {});

}  // namespace boomerang::nav
