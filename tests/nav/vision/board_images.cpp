#include "tests/nav/vision/board_images.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <tuple>

namespace boomerang::nav::testing {

CameraIntrinsics TestCamera() {
  CameraIntrinsics c;
  SetImageSize(c, cv::Size(320, 240));
  SetCameraMatrix(c, cv::Matx33d(270.0, 0.0, 159.5, 0.0, 270.0, 119.5, 0.0, 0.0, 1.0));
  SetDistortion(c, cv::Vec<double, 5>(-0.18, 0.05, 0.0005, -0.0003, 0.0));
  return c;
}

std::vector<cv::Point3f> BoardPoints(const Board& board) {
  std::vector<cv::Point3f> p;
  for (int j = 0; j < board.rows; ++j) {
    for (int i = 0; i < board.cols; ++i) {
      p.emplace_back(static_cast<float>(i * board.square_m), static_cast<float>(j * board.square_m), 0.0f);
    }
  }
  return p;
}

BoardPose LookAtBoard(const Board& board, double distance_m, double tilt_x, double tilt_y, double roll, double shift_x,
                      double shift_y) {
  // Board axes = camera axes (x right, y down, z away), then tilted and rolled.
  cv::Matx33d rx(1, 0, 0, 0, std::cos(tilt_x), -std::sin(tilt_x), 0, std::sin(tilt_x), std::cos(tilt_x));
  cv::Matx33d ry(std::cos(tilt_y), 0, std::sin(tilt_y), 0, 1, 0, -std::sin(tilt_y), 0, std::cos(tilt_y));
  cv::Matx33d rz(std::cos(roll), -std::sin(roll), 0, std::sin(roll), std::cos(roll), 0, 0, 0, 1);
  const cv::Matx33d r = rz * rx * ry;
  const cv::Vec3d centre(0.5 * (board.cols - 1) * board.square_m, 0.5 * (board.rows - 1) * board.square_m, 0.0);
  BoardPose pose;
  cv::Rodrigues(r, pose.rvec);
  pose.tvec = cv::Vec3d(shift_x, shift_y, distance_m) - r * centre;
  return pose;
}

cv::Mat DrawBoard(const CameraIntrinsics& camera, const Board& board, const BoardPose& pose, bool distort,
                  int supersample) {
  const int kSub = supersample;
  const cv::Size size = CvImageSize(camera);
  // The undistorted normalised ray of every sub-sample, solved once per camera.
  using Key = std::tuple<int, int, std::vector<double>, bool, int>;
  static std::map<Key, std::vector<cv::Point2f>> cache;
  const cv::Matx33d camera_k = CvCameraMatrix(camera);
  const cv::Vec<double, 5> camera_d = CvDistortion(camera);
  std::vector<double> key_values(camera_k.val, camera_k.val + 9);
  key_values.insert(key_values.end(), camera_d.val, camera_d.val + 5);
  std::vector<cv::Point2f>& rays = cache[Key(size.width, size.height, key_values, distort, kSub)];
  if (rays.empty()) {
    std::vector<cv::Point2f> samples;
    samples.reserve(static_cast<std::size_t>(size.area() * kSub * kSub));
    for (int v = 0; v < size.height; ++v) {
      for (int u = 0; u < size.width; ++u) {
        for (int sy = 0; sy < kSub; ++sy) {
          for (int sx = 0; sx < kSub; ++sx) {
            samples.emplace_back(static_cast<float>(u - 0.5 + (sx + 0.5) / kSub),
                                 static_cast<float>(v - 0.5 + (sy + 0.5) / kSub));
          }
        }
      }
    }
    const cv::Mat k(CvCameraMatrix(camera));
    if (distort) {
      cv::undistortPoints(samples, rays, k, cv::Mat(CvDistortion(camera)), cv::noArray(), cv::noArray(),
                          cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 20, 1e-10));
    } else {
      cv::undistortPoints(samples, rays, k, cv::noArray());
    }
  }
  cv::Matx33d r;
  cv::Rodrigues(pose.rvec, r);
  // Plane z = 0: ray ~ [r1 r2 t] (X, Y, 1).
  const cv::Matx33d h(r(0, 0), r(0, 1), pose.tvec[0], r(1, 0), r(1, 1), pose.tvec[1], r(2, 0), r(2, 1), pose.tvec[2]);
  const cv::Matx33d hinv = h.inv();
  cv::Mat image(size, CV_8UC1);
  const double s = board.square_m;
  std::size_t n = 0;
  for (int v = 0; v < size.height; ++v) {
    for (int u = 0; u < size.width; ++u) {
      double sum = 0.0;
      for (int i = 0; i < kSub * kSub; ++i, ++n) {
        const cv::Vec3d q = hinv * cv::Vec3d(rays[n].x, rays[n].y, 1.0);
        double value = 120.0;
        if (q[2] != 0.0) {
          const double a = std::floor(q[0] / q[2] / s) + 1.0, b = std::floor(q[1] / q[2] / s) + 1.0;
          if (a >= 0 && a <= board.cols && b >= 0 && b <= board.rows) {
            value = (static_cast<long>(a + b) % 2 == 0) ? 25.0 : 230.0;
          } else if (a >= -1 && a <= board.cols + 1 && b >= -1 && b <= board.rows + 1) {
            value = 230.0;
          }
        }
        sum += value;
      }
      image.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(sum / (kSub * kSub));
    }
  }
  return image;
}

std::vector<cv::Point2f> ProjectCorners(const CameraIntrinsics& camera, const Board& board, const BoardPose& pose,
                                        bool distort) {
  std::vector<cv::Point2f> px;
  cv::projectPoints(BoardPoints(board), pose.rvec, pose.tvec, cv::Mat(CvCameraMatrix(camera)),
                    distort ? cv::Mat(CvDistortion(camera)) : cv::Mat(), px);
  return px;
}

}  // namespace boomerang::nav::testing
