#include "render/orthophoto.h"

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "render/data_path.h"
#include "render/input_error.h"

namespace boomerang::render {

namespace fs = std::filesystem;

namespace {

bool Exists(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// The sidecar world file of an image: <stem>.wld, <stem>.<e1><e3>w (jgw, pgw, tfw),
// <stem>.<ext>w, each also in upper case.
std::string FindWorldFile(const fs::path& image) {
  std::string ext = image.extension().string();
  if (!ext.empty()) ext = ext.substr(1);
  std::vector<std::string> exts = {"wld"};
  if (ext.size() >= 2) exts.push_back(std::string(1, ext.front()) + ext.back() + "w");
  if (!ext.empty()) exts.push_back(ext + "w");
  for (const auto& e : exts) {
    for (const bool upper : {false, true}) {
      std::string x = e;
      if (upper) {
        for (char& c : x) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      }
      fs::path candidate = image;
      candidate.replace_extension(x);
      if (Exists(candidate)) return candidate.string();
    }
  }
  return "";
}

std::string FindSrsFile(const fs::path& image) {
  const fs::path dir = image.parent_path();
  const std::string stem = image.stem().string();
  for (const std::string& name : {stem + ".prj", stem + ".wkt", stem + "-srs.wkt"}) {
    if (Exists(dir / name)) return (dir / name).string();
  }
  return "";
}

}  // namespace

Orthophoto::Orthophoto(const cv::Mat& image, const WorldFile& world_file, double unit_m, std::string source)
    : image_(image), world_file_(world_file), unit_m_(unit_m), source_(std::move(source)) {
  if (image_.empty()) throw InputError(source_, 0, "the orthophoto image has size 0");
  if (image_.type() != CV_8UC3) throw InputError(source_, 0, "the orthophoto image must be 8-bit with 3 channels");
  if (!(unit_m > 0.0) || !std::isfinite(unit_m)) throw InputError(source_, 0, "unit_m must be positive");
  const WorldFile& w = world_file_;
  Eigen::Matrix2d a;  // pixel -> map
  a << w.a, w.b, w.d, w.e;
  const Eigen::Vector2d centre_px(0.5 * (width() - 1), 0.5 * (height() - 1));
  origin_map_ = a * centre_px + Eigen::Vector2d(w.c, w.f);
  // world = unit * (a * pixel + c - origin_map)
  pixel_to_world_.leftCols<2>() = unit_m_ * a;
  pixel_to_world_.col(2) = unit_m_ * (Eigen::Vector2d(w.c, w.f) - origin_map_);
  const Eigen::Matrix2d inv = pixel_to_world_.leftCols<2>().inverse();
  world_to_pixel_.leftCols<2>() = inv;
  world_to_pixel_.col(2) = -inv * pixel_to_world_.col(2);
}

std::shared_ptr<const Orthophoto> Orthophoto::Load(const OrthophotoParams& params, const std::string& base_dir) {
  const std::string image_path = ResolveDataPath(params.image, base_dir, "orthophoto image");
  const cv::Mat image = cv::imread(image_path, cv::IMREAD_COLOR);
  if (image.empty()) throw InputError(image_path, 0, "cannot read the orthophoto image (unreadable or not an image)");

  std::string world_path;
  if (!params.world_file.empty()) {
    world_path = ResolveDataPath(params.world_file, base_dir, "world file");
  } else {
    world_path = FindWorldFile(image_path);
    if (world_path.empty()) {
      throw InputError(image_path, 0,
                       "no world file next to the image (looked for .wld, .<e1><e3>w, .<ext>w); "
                       "give world_file in the world YAML");
    }
  }
  const WorldFile world_file = ReadWorldFile(world_path);

  double unit_m = params.unit_m;
  std::string unit_name = "metre (given)";
  if (unit_m <= 0.0) {
    std::string srs_path;
    if (!params.srs_file.empty()) {
      srs_path = ResolveDataPath(params.srs_file, base_dir, "coordinate system (WKT) file");
    } else {
      srs_path = FindSrsFile(image_path);
    }
    LinearUnit unit;
    if (!srs_path.empty()) unit = ReadWktLinearUnit(srs_path);
    unit_m = unit.metres;
    unit_name = unit.name;
  }
  auto ortho = std::make_shared<Orthophoto>(image, world_file, unit_m, image_path);
  ortho->unit_name_ = unit_name;
  return ortho;
}

double Orthophoto::metres_per_pixel() const { return std::sqrt(std::abs(pixel_to_world_.leftCols<2>().determinant())); }

Eigen::Vector2d Orthophoto::WorldToPixel(const Eigen::Vector2d& p_W) const {
  return world_to_pixel_.leftCols<2>() * p_W + world_to_pixel_.col(2);
}

Eigen::Vector2d Orthophoto::PixelToWorld(const Eigen::Vector2d& pixel) const {
  return pixel_to_world_.leftCols<2>() * pixel + pixel_to_world_.col(2);
}

}  // namespace boomerang::render
