#pragma once
// Exact ground truth between two views of the ground plane, and the small homography
// helpers the metrics need. A pinhole camera with matrix K at pose X_WC sees the world
// point (x, y, 0) at pixel ~ K [r1 r2 t] (x, y, 1)^T, where r1, r2 are the first two
// columns of R_CW and t = -R_CW p_WC: a homography G from the ground to the image. Two
// views of the same plane are then related by H_21 = G_2 G_1^-1, exactly (no
// approximation: the ground is a plane and the frames are rendered without distortion).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <string>

namespace boomerang::tools::detector_bench {

// Ground plane z = 0 (metres) -> pixel of a pinhole camera K at X_WC (camera-to-world).
Eigen::Matrix3d GroundToPixel(const Eigen::Matrix3d& K, const Eigen::Isometry3d& X_WC);
// Pixels of view 1 -> pixels of view 2, normalised so that H(2, 2) = 1.
Eigen::Matrix3d PairHomography(const Eigen::Matrix3d& K, const Eigen::Isometry3d& X_WC1,
                               const Eigen::Isometry3d& X_WC2);

// H applied to a pixel (homogeneous division); false when the point maps to infinity or
// behind (w <= 0 for a homography built from poses means the point is behind view 2).
bool Apply(const cv::Matx33d& H, const cv::Point2d& p, cv::Point2d& out);
// The 2x2 Jacobian of the map p -> H p at p: the local affine map of a small region.
cv::Matx22d Jacobian(const cv::Matx33d& H, const cv::Point2d& p);
// Mean distance between the four image corners mapped by H_est and by H_true, px (the
// HPatches / SuperPoint homography-estimation error). Infinity when either fails.
double CornerError(const cv::Matx33d& H_est, const cv::Matx33d& H_true, cv::Size size);

cv::Matx33d ToCv(const Eigen::Matrix3d& H);

// Reads a 3x3 homography: an OpenCV FileStorage file (.xml, .yml, .yaml, .json; the
// first 3x3 matrix node, or the node named H) or the plain text of the Oxford
// (Mikolajczyk) dataset, three rows of three numbers. Throws BadInput naming the file
// for anything else.
cv::Matx33d ReadHomography(const std::string& path);

}  // namespace boomerang::tools::detector_bench
