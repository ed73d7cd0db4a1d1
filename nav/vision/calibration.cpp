#include "nav/vision/calibration.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace boomerang::nav {

CalibrationResult Calibrate(const std::vector<CalibrationView>& views, cv::Size image_size,
                            const CalibrationParams& params) {
  ValidateParams("calibration", params);
  if (image_size.width <= 0 || image_size.height <= 0) {
    throw CalibrationError("calibration: image size " + std::to_string(image_size.width) + "x" +
                           std::to_string(image_size.height) + " is invalid");
  }
  if (static_cast<int>(views.size()) < params.min_views) {
    throw CalibrationError("calibration needs at least " + std::to_string(params.min_views) +
                           " views with the target found, got " + std::to_string(views.size()));
  }
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  CalibrationResult result;
  for (const CalibrationView& v : views) {
    if (v.object_points.size() != v.image_points.size() || v.object_points.size() < 4) {
      throw CalibrationError("calibration: view '" + v.name + "' has " + std::to_string(v.object_points.size()) +
                             " object points and " + std::to_string(v.image_points.size()) +
                             " image points (need equal counts, at least 4)");
    }
    object_points.push_back(v.object_points);
    image_points.push_back(v.image_points);
    result.view_names.push_back(v.name);
  }

  int flags = 0;
  if (params.fix_k3) flags |= cv::CALIB_FIX_K3;
  if (params.fix_tangential) flags |= cv::CALIB_ZERO_TANGENT_DIST;
  if (params.fix_aspect_ratio) flags |= cv::CALIB_FIX_ASPECT_RATIO;
  if (params.fix_principal_point) flags |= cv::CALIB_FIX_PRINCIPAL_POINT;
  cv::Mat camera_matrix = cv::Mat::eye(3, 3, CV_64F);  // fix_aspect_ratio keeps fx / fy = 1
  cv::Mat dist = cv::Mat::zeros(1, 5, CV_64F);
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intrinsics, std_extrinsics, per_view;
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, params.max_iterations,
                                  params.epsilon);
  try {
    result.rms_px = cv::calibrateCamera(object_points, image_points, image_size, camera_matrix, dist, rvecs, tvecs,
                                        std_intrinsics, std_extrinsics, per_view, flags, criteria);
  } catch (const cv::Exception& e) {
    throw CalibrationError(std::string("calibration failed: ") + e.what());
  }
  if (!std::isfinite(result.rms_px) || !cv::checkRange(camera_matrix) || !cv::checkRange(dist)) {
    throw CalibrationError("calibration did not converge (non-finite result): the views do not constrain the camera");
  }

  CameraIntrinsics& in = result.intrinsics;
  SetImageSize(in, image_size);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) in.camera_matrix(r, c) = camera_matrix.at<double>(r, c);
  }
  for (int i = 0; i < 5; ++i) in.distortion[i] = dist.at<double>(0, i);
  for (int i = 0; i < 9 && i < std_intrinsics.rows; ++i) result.std_dev[i] = std_intrinsics.at<double>(i, 0);
  result.per_view_rms_px.assign(per_view.begin<double>(), per_view.end<double>());
  result.views_used = static_cast<int>(views.size());
  result.k3_fixed = params.fix_k3;
  return result;
}

}  // namespace boomerang::nav
