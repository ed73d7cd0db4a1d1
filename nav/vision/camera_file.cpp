#include "nav/vision/camera_file.h"
#include "nav/vision/camera_intrinsics_cv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core/persistence.hpp>

namespace boomerang::nav {

namespace {

// Shortest decimal text that reads back to the same double.
std::string Num(double x) {
  if (x == 0.0) return "0";  // also -0
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

std::string List(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + Num(v[i]);
  return s + "]";
}

std::string Matrix(const char* key, int rows, int cols, const double* data) {
  return std::string(key) + ":\n  rows: " + std::to_string(rows) + "\n  cols: " + std::to_string(cols) +
         "\n  data: " + List(data, rows * cols) + "\n";
}

}  // namespace

void WriteCameraFile(const std::string& path, const CameraFile& file) {
  const CameraIntrinsics& in = file.intrinsics;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec)) {
    throw CameraFileError(path + ": cannot write the camera file (no directory " + parent.string() + ")");
  }
  try {
    cv::FileStorage fs(path, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw CameraFileError(path + ": cannot write the camera file");
    fs << "image_width" << in.width;
    fs << "image_height" << in.height;
    fs << "camera_matrix" << cv::Mat(CvCameraMatrix(in));
    fs << "distortion_coefficients" << cv::Mat(CvDistortion(in)).reshape(1, 1);
    fs << "rms" << file.rms_px;
    fs << "views" << file.views;
  } catch (const cv::Exception& e) {
    throw CameraFileError(path + ": cannot write the camera file: " + e.what());
  }
}

CameraFile ReadCameraFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw CameraFileError(path + ": no such camera file");
  cv::FileStorage fs;
  try {
    if (!fs.open(path, cv::FileStorage::READ)) throw CameraFileError(path + ": cannot read the camera file");
  } catch (const cv::Exception& e) {
    throw CameraFileError(path + ": not an OpenCV FileStorage file: " + e.what());
  }
  auto node = [&](const char* key) {
    const cv::FileNode n = fs[key];
    if (n.empty()) throw CameraFileError(path + ": missing key '" + key + "'");
    return n;
  };
  CameraFile file;
  CameraIntrinsics& in = file.intrinsics;
  try {
    const cv::FileNode w = node("image_width"), h = node("image_height");
    if (!w.isInt() || !h.isInt()) throw CameraFileError(path + ": image_width and image_height must be integers");
    SetImageSize(in, cv::Size(static_cast<int>(w), static_cast<int>(h)));
    if (in.width <= 0 || in.height <= 0) {
      throw CameraFileError(path + ": image_width and image_height must be positive");
    }
    cv::Mat k, d;
    node("camera_matrix") >> k;
    if (k.rows != 3 || k.cols != 3) throw CameraFileError(path + ": camera_matrix must be a 3x3 matrix");
    k.convertTo(k, CV_64F);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) in.camera_matrix(r, c) = k.at<double>(r, c);
    }
    node("distortion_coefficients") >> d;
    if (d.total() < 4 || d.total() > 5 || (d.rows != 1 && d.cols != 1)) {
      throw CameraFileError(path + ": distortion_coefficients must hold 4 or 5 values (k1, k2, p1, p2[, k3])");
    }
    d.convertTo(d, CV_64F);
    d = d.reshape(1, 1);
    for (int i = 0; i < static_cast<int>(d.total()); ++i) in.distortion[i] = d.at<double>(0, i);
    if (!fs["rms"].empty()) file.rms_px = static_cast<double>(fs["rms"]);
    if (!fs["views"].empty()) file.views = static_cast<int>(fs["views"]);
  } catch (const cv::Exception& e) {
    throw CameraFileError(path + ": malformed camera file: " + e.what());
  }
  if (!(in.fx() > 0.0) || !(in.fy() > 0.0) || !cv::checkRange(cv::Mat(CvCameraMatrix(in))) ||
      !cv::checkRange(cv::Mat(CvDistortion(in)))) {
    throw CameraFileError(path + ": camera_matrix needs fx, fy > 0 and finite values");
  }
  return file;
}

std::string RosCameraInfoYaml(const CameraIntrinsics& in, const std::string& camera_name) {
  const cv::Matx33d k = CvCameraMatrix(in);
  const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double projection[12] = {k(0, 0), k(0, 1), k(0, 2), 0.0, k(1, 0), k(1, 1), k(1, 2), 0.0, 0.0, 0.0, 1.0, 0.0};
  std::string s;
  s += "image_width: " + std::to_string(in.width) + "\n";
  s += "image_height: " + std::to_string(in.height) + "\n";
  s += "camera_name: " + camera_name + "\n";
  s += Matrix("camera_matrix", 3, 3, k.val);
  s += "distortion_model: plumb_bob\n";
  s += Matrix("distortion_coefficients", 1, 5, CvDistortion(in).val);
  s += Matrix("rectification_matrix", 3, 3, identity);
  s += Matrix("projection_matrix", 3, 4, projection);
  return s;
}

void WriteRosCameraInfo(const std::string& path, const CameraIntrinsics& intrinsics, const std::string& camera_name) {
  std::ofstream out(path, std::ios::binary);
  out << RosCameraInfoYaml(intrinsics, camera_name);
  out.close();
  if (!out) throw CameraFileError(path + ": cannot write the ROS camera_info file");
}

}  // namespace boomerang::nav
