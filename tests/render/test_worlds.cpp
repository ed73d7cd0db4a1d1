#include "test_worlds.h"

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace boomerang::render::testing {

namespace fs = std::filesystem;

TempDir::TempDir() {
  static int counter = 0;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const fs::path p = fs::temp_directory_path() /
                       ("boomerang_render_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::error_code ec;
    if (fs::create_directory(p, ec)) {
      path_ = p.string();
      return;
    }
  }
  throw std::runtime_error("cannot create a temp directory");
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

SyntheticOrtho MakeSyntheticOrtho(const std::vector<Eigen::Vector2d>& dots, bool textured) {
  const int w = 1000, h = 800;
  const double mpp = 0.05;
  cv::Mat grey(h, w, CV_32F, cv::Scalar(60.0));
  if (textured) {
    // Smooth structure (so that tiling and mipmapping have something to show) from a
    // fixed pattern: no randomness needed.
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        grey.at<float>(y, x) = static_cast<float>(65.0 + 15.0 * std::sin(x * 0.05) * std::cos(y * 0.037) +
                                                  10.0 * std::sin((x + 2 * y) * 0.011));
      }
    }
  }
  WorldFile wf;
  wf.a = mpp;
  wf.e = -mpp;
  wf.c = 1000.0;  // arbitrary map coordinates of the top-left pixel centre
  wf.f = 2000.0;
  // Pixel of a world point: the centre pixel ((w-1)/2, (h-1)/2) is the origin.
  for (const Eigen::Vector2d& d : dots) {
    const double cx = 0.5 * (w - 1) + d.x() / mpp;
    const double cy = 0.5 * (h - 1) - d.y() / mpp;
    const double sigma = 1.5;
    for (int y = static_cast<int>(cy) - 8; y <= static_cast<int>(cy) + 8; ++y) {
      for (int x = static_cast<int>(cx) - 8; x <= static_cast<int>(cx) + 8; ++x) {
        if (x < 0 || y < 0 || x >= w || y >= h) continue;
        const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        const double a = std::exp(-0.5 * r2 / (sigma * sigma));
        float& v = grey.at<float>(y, x);
        v = static_cast<float>(v + (250.0 - v) * a);
      }
    }
  }
  cv::Mat g8, bgr;
  grey.convertTo(g8, CV_8U);
  cv::cvtColor(g8, bgr, cv::COLOR_GRAY2BGR);
  SyntheticOrtho s;
  s.orthophoto = std::make_shared<Orthophoto>(bgr, wf, 1.0, "synthetic");
  s.dots = dots;
  return s;
}

void WriteOrthoFiles(const std::string& dir, const std::string& stem, int width, int height, double pixel_size,
                     bool feet) {
  cv::Mat img(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) img.at<cv::Vec3b>(y, x) = cv::Vec3b(x % 256, y % 256, (x + y) % 256);
  }
  cv::imwrite(dir + "/" + stem + ".png", img);
  WriteText(dir + "/" + stem + ".pgw",
            std::to_string(pixel_size) + "\n0\n0\n" + std::to_string(-pixel_size) + "\n500000.5\n4000000.5\n");
  if (feet) {
    WriteText(dir + "/" + stem + ".prj",
              "PROJCS[\"test\",GEOGCS[\"g\",DATUM[\"d\",SPHEROID[\"s\",6378137,298.257]],PRIMEM[\"Greenwich\",0],"
              "UNIT[\"degree\",0.0174532925199433]],PROJECTION[\"Transverse_Mercator\"],UNIT[\"foot\",0.3048]]");
  }
}

}  // namespace boomerang::render::testing
