#include "tools/detector_bench/pair_set.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "render/scene.h"
#include "tools/detector_bench/homography.h"

namespace boomerang::tools::detector_bench {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kNorthUpYaw = 90.0 * kDegToRad;  // yaw 90 deg: image top north, right east

std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

bool Wanted(const PairSetParams& p, const std::string& family) {
  return p.families.empty() || std::find(p.families.begin(), p.families.end(), family) != p.families.end();
}

class PairRenderer {
 public:
  PairRenderer(render::Renderer& renderer, const std::string& world, const PairSetParams& p, Rng& rng, PairSet& out)
      : renderer_(renderer), world_(world), p_(p), rng_(rng), out_(out) {
    const cv::Matx33d k = renderer.camera().CameraMatrix();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) K_(r, c) = k(r, c);
    }
  }

  Eigen::Isometry3d CameraPose(double x, double y, double z, double pitch, double yaw) const {
    return renderer_.camera().CameraPose(render::PoseFromXyzRpy(x, y, z, 0.0, pitch, yaw));
  }

  int Render(const std::vector<Eigen::Isometry3d>& poses, double noise_sigma, const std::string& label) {
    render::Scene scene;
    scene.X_WC = poses;
    scene.distortion = false;
    scene.noise_sigma = noise_sigma;
    scene.noise_seed = rng_.NextU64();  // drawn for every frame, so the sequence never shifts
    cv::Mat frame = renderer_.Render(scene);
    if (frame.type() == CV_8UC3) cv::cvtColor(frame, frame, cv::COLOR_BGR2GRAY);
    return Add(frame, label);
  }

  int Add(const cv::Mat& grey, const std::string& label) {
    out_.images.push_back({world_ + "/" + label, grey});
    return static_cast<int>(out_.images.size()) - 1;
  }

  void Pair(const std::string& family, const std::string& condition, double value, int a, int b,
            const Eigen::Matrix3d& H) {
    out_.pairs.push_back({world_, family, condition, value, a, b, ToCv(H)});
  }

  void Run() {
    const double x = p_.centre_x_m, y = p_.centre_y_m, z = p_.altitude_m;
    const Eigen::Isometry3d X_ref = CameraPose(x, y, z, 0.0, kNorthUpYaw);
    const int ref = Render({X_ref}, 0.0, "reference");
    const cv::Mat ref_img = out_.images[static_cast<std::size_t>(ref)].grey;  // a header: the vector grows
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    const auto geometric = [&](const std::string& family, const std::string& condition, double value,
                               const Eigen::Isometry3d& X) {
      const int b = Render({X}, 0.0, family + "/" + condition);
      Pair(family, condition, value, ref, b, PairHomography(K_, X_ref, X));
    };
    if (Wanted(p_, "rotation")) {
      for (const double deg : p_.rotations_deg) {
        const std::string c = Format("%.0f deg", deg);
        if (deg == 0.0) {
          Pair("rotation", c, deg, ref, ref, I);  // the same frame: the baseline
        } else {
          geometric("rotation", c, deg, CameraPose(x, y, z, 0.0, kNorthUpYaw + deg * kDegToRad));
        }
      }
    }
    if (Wanted(p_, "scale")) {
      for (const double f : p_.altitude_factors) {
        geometric("scale", Format("altitude x%.2f", f), f, CameraPose(x, y, z * f, 0.0, kNorthUpYaw));
      }
    }
    if (Wanted(p_, "translation")) {
      const double footprint_m = z * renderer_.camera().width() / renderer_.camera().fx();
      for (const double o : p_.overlaps_pct) {
        const double shift = (1.0 - o / 100.0) * footprint_m;
        geometric("translation", Format("overlap %.0f %%", o), o, CameraPose(x + shift, y, z, 0.0, kNorthUpYaw));
      }
    }
    if (Wanted(p_, "tilt")) {
      for (const double deg : p_.tilts_deg) {
        geometric("tilt", Format("%.0f deg", deg), deg, CameraPose(x, y, z, deg * kDegToRad, kNorthUpYaw));
      }
    }
    if (Wanted(p_, "blur")) {
      for (const double sigma : p_.gaussian_sigmas_px) {
        cv::Mat blurred;
        cv::GaussianBlur(ref_img, blurred, cv::Size(0, 0), sigma);
        const std::string c = Format("gaussian sigma %.1f px", sigma);
        Pair("blur", c, sigma, ref, Add(blurred, "blur/" + c), I);
      }
      // Motion blur: sub-frames spread evenly along the track (east, the image's x),
      // centred on the reference pose, so the blurred frame's geometry is the reference's.
      const double m_per_px = z / renderer_.camera().fx();
      for (const double len : p_.motion_blur_px) {
        std::vector<Eigen::Isometry3d> poses;
        const int n = p_.motion_blur_samples;
        for (int i = 0; i < n; ++i) {
          const double t = (static_cast<double>(i) / (n - 1) - 0.5) * len * m_per_px;
          poses.push_back(CameraPose(x + t, y, z, 0.0, kNorthUpYaw));
        }
        const std::string c = Format("motion %.0f px", len);
        // Value: the Gaussian sigma of the same variance (a box of length L: L / sqrt 12).
        const int b = Render(poses, 0.0, "blur/" + c);
        Pair("blur", c, len / std::sqrt(12.0), ref, b, I);
      }
    }
    if (Wanted(p_, "brightness")) {
      for (const auto& [gain, offset] : p_.gain_offsets) {
        cv::Mat changed;
        ref_img.convertTo(changed, CV_8U, gain, offset);  // saturating
        char c[64];
        std::snprintf(c, sizeof(c), "gain %.2f offset %+.0f", gain, offset);
        Pair("brightness", c, gain, ref, Add(changed, std::string("brightness/") + c), I);
      }
    }
    if (Wanted(p_, "noise")) {
      for (const double sigma : p_.noise_sigmas) {
        const std::string c = Format("sigma %.0f grey levels", sigma);
        Pair("noise", c, sigma, ref, Render({X_ref}, sigma, "noise/" + c), I);
      }
    }
  }

 private:
  render::Renderer& renderer_;
  std::string world_;
  const PairSetParams& p_;
  Rng& rng_;
  PairSet& out_;
  Eigen::Matrix3d K_ = Eigen::Matrix3d::Identity();
};

}  // namespace

const std::vector<std::string>& FamilyNames() { return kFamilyNames; }

render::CameraParams BenchCameraParams(int width, int height) {
  render::CameraParams p;  // the IMX219 optics
  p.width = width;
  p.height = height;
  p.mono = true;
  p.distortion = render::BrownConrady{};
  return p;
}

void RenderPairs(render::Renderer& renderer, const std::string& world_name, const PairSetParams& params, Rng& rng,
                 PairSet& out) {
  ValidateParams("pairs", params);
  PairRenderer(renderer, world_name, params, rng, out).Run();
}

void AddExternalPair(const cv::Mat& a, const cv::Mat& b, const cv::Matx33d& H_ab, const std::string& label,
                     PairSet& out) {
  const auto grey = [](const cv::Mat& m) {
    cv::Mat g;
    if (m.channels() == 3) {
      cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
    } else if (m.channels() == 4) {
      cv::cvtColor(m, g, cv::COLOR_BGRA2GRAY);
    } else {
      g = m;
    }
    if (g.depth() != CV_8U) g.convertTo(g, CV_8U);
    return g;
  };
  out.images.push_back({"external/" + label + "/a", grey(a)});
  out.images.push_back({"external/" + label + "/b", grey(b)});
  const int n = static_cast<int>(out.images.size());
  out.pairs.push_back({"external", "external", label, 0.0, n - 2, n - 1, H_ab});
}

}  // namespace boomerang::tools::detector_bench
