#include "tools/detector_bench/homography.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "rig/base/bad_input.h"

namespace boomerang::tools::detector_bench {

Eigen::Matrix3d GroundToPixel(const Eigen::Matrix3d& K, const Eigen::Isometry3d& X_WC) {
  const Eigen::Matrix3d R_CW = X_WC.linear().transpose();
  const Eigen::Vector3d t = -R_CW * X_WC.translation();
  Eigen::Matrix3d M;
  M.col(0) = R_CW.col(0);
  M.col(1) = R_CW.col(1);
  M.col(2) = t;
  return K * M;
}

Eigen::Matrix3d PairHomography(const Eigen::Matrix3d& K, const Eigen::Isometry3d& X_WC1,
                               const Eigen::Isometry3d& X_WC2) {
  Eigen::Matrix3d H = GroundToPixel(K, X_WC2) * GroundToPixel(K, X_WC1).inverse();
  return H / H(2, 2);
}

bool Apply(const cv::Matx33d& H, const cv::Point2d& p, cv::Point2d& out) {
  const double w = H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2);
  if (!(w > 1e-12)) return false;
  out.x = (H(0, 0) * p.x + H(0, 1) * p.y + H(0, 2)) / w;
  out.y = (H(1, 0) * p.x + H(1, 1) * p.y + H(1, 2)) / w;
  return std::isfinite(out.x) && std::isfinite(out.y);
}

cv::Matx22d Jacobian(const cv::Matx33d& H, const cv::Point2d& p) {
  const double w = H(2, 0) * p.x + H(2, 1) * p.y + H(2, 2);
  const double u = H(0, 0) * p.x + H(0, 1) * p.y + H(0, 2);
  const double v = H(1, 0) * p.x + H(1, 1) * p.y + H(1, 2);
  const double w2 = w * w;
  return cv::Matx22d((H(0, 0) * w - u * H(2, 0)) / w2, (H(0, 1) * w - u * H(2, 1)) / w2,
                     (H(1, 0) * w - v * H(2, 0)) / w2, (H(1, 1) * w - v * H(2, 1)) / w2);
}

double CornerError(const cv::Matx33d& H_est, const cv::Matx33d& H_true, cv::Size size) {
  const double x1 = size.width - 1.0, y1 = size.height - 1.0;
  const cv::Point2d corners[4] = {{0.0, 0.0}, {x1, 0.0}, {x1, y1}, {0.0, y1}};
  double sum = 0.0;
  for (const cv::Point2d& c : corners) {
    cv::Point2d a, b;
    if (!Apply(H_est, c, a) || !Apply(H_true, c, b)) return std::numeric_limits<double>::infinity();
    sum += std::hypot(a.x - b.x, a.y - b.y);
  }
  return sum / 4.0;
}

cv::Matx33d ToCv(const Eigen::Matrix3d& H) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = H(r, c);
  }
  return out;
}

namespace {

bool FromMat(const cv::Mat& m, cv::Matx33d& out) {
  if (m.rows != 3 || m.cols != 3 || m.channels() != 1) return false;
  cv::Mat d;
  m.convertTo(d, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = d.at<double>(r, c);
  }
  return true;
}

bool Finite(const cv::Matx33d& H) {
  for (int i = 0; i < 9; ++i) {
    if (!std::isfinite(H.val[i])) return false;
  }
  return std::abs(cv::determinant(H)) > 1e-15;
}

}  // namespace

cv::Matx33d ReadHomography(const std::string& path) {
  if (!std::filesystem::exists(path)) throw BadInput(path + ": cannot open file");
  const std::string ext = std::filesystem::path(path).extension().string();
  cv::Matx33d H;
  if (ext == ".xml" || ext == ".yml" || ext == ".yaml" || ext == ".json") {
    try {
      cv::FileStorage fs(path, cv::FileStorage::READ);
      if (!fs.isOpened()) throw BadInput(path + ": not an OpenCV FileStorage file");
      cv::Mat m;
      fs["H"] >> m;
      bool found = FromMat(m, H);
      for (cv::FileNodeIterator it = fs.root().begin(); !found && it != fs.root().end(); ++it) {
        if (!(*it).isMap()) continue;
        (*it) >> m;
        found = FromMat(m, H);
      }
      if (!found) throw BadInput(path + ": no 3x3 matrix (node 'H', or any 3x3 matrix node)");
    } catch (const cv::Exception& e) {
      throw BadInput(path + ": cannot read as OpenCV FileStorage: " + e.err);
    }
  } else {
    std::ifstream in(path);
    std::vector<double> v;
    std::string token;
    while (in >> token) {
      std::size_t used = 0;
      double x = 0.0;
      try {
        x = std::stod(token, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != token.size()) {
        throw BadInput(path + ": '" + token + "' is not a number (expected 3 rows of 3 numbers)");
      }
      v.push_back(x);
    }
    if (v.size() != 9) {
      throw BadInput(path + ": expected 9 numbers (3 rows of 3), got " + std::to_string(v.size()));
    }
    for (int i = 0; i < 9; ++i) H.val[i] = v[static_cast<std::size_t>(i)];
  }
  if (!Finite(H)) throw BadInput(path + ": the homography is singular or not finite");
  return std::abs(H(2, 2)) > 1e-12 ? H * (1.0 / H(2, 2)) : H;
}

}  // namespace boomerang::tools::detector_bench
