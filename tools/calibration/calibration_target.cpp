#include "tools/calibration/calibration_target.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "render/orthophoto.h"
#include "render/world.h"
#include "render/world_file.h"
#include "rig/base/rng.h"

namespace boomerang::tools {

namespace {

constexpr double kPi = 3.14159265358979323846;
double Rad(double deg) { return deg * kPi / 180.0; }

// The board's outer outline (the squares' outer corners) in the world, m.
std::vector<Eigen::Vector3d> Outline(const CalibrationTargetParams& p) {
  const double hx = 0.5 * (p.cols + 1) * p.square_m, hy = 0.5 * (p.rows + 1) * p.square_m;
  return {{-hx, -hy, 0.0}, {hx, -hy, 0.0}, {hx, hy, 0.0}, {-hx, hy, 0.0}};
}

// Solves the pose of one planned view: the board frame is the world frame, so the board
// pose in the camera (R_CB, t_CB) is X_CW. The orientation comes from the plan; the
// position is iterated until the distorted outline has the planned size and place.
Eigen::Isometry3d SolveView(const render::CameraModel& cam, const CalibrationTargetParams& p,
                            const CalibrationViewPlan& v, int index) {
  const double w = cam.width(), h = cam.height(), m = p.margin_px;
  const double span_u = w - 1.0 - 2.0 * m, span_v = h - 1.0 - 2.0 * m;
  // Planned centre of the outline's bounding box (exact for align 0; a first guess otherwise).
  const double u_aim = 0.5 * (w - 1.0) + v.align_x * 0.5 * span_u * (1.0 - v.size);
  const double v_aim = 0.5 * (h - 1.0) + v.align_y * 0.5 * span_v * (1.0 - v.size);
  const Eigen::Vector3d r =
      Eigen::Vector3d((u_aim - cam.cx()) / cam.fx(), (v_aim - cam.cy()) / cam.fy(), 1.0).normalized();

  // Board normal (toward the camera): -r turned by view_deg about an axis across r.
  const Eigen::Vector3d u1 = (Eigen::Vector3d::UnitX() - r.x() * r).normalized();
  const Eigen::Vector3d u2 = r.cross(u1);
  const double az = Rad(v.azimuth_deg);
  const Eigen::Vector3d axis = std::cos(az) * u1 + std::sin(az) * u2;
  const Eigen::Vector3d n = Eigen::AngleAxisd(Rad(v.view_deg), axis) * (-r);
  // Board x along the image's x (before the roll), y = n x x (north up in the image).
  Eigen::Vector3d x_b = (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(n) * n).normalized();
  x_b = Eigen::AngleAxisd(Rad(v.roll_deg), n) * x_b;
  Eigen::Matrix3d R_CB;
  R_CB.col(0) = x_b;
  R_CB.col(1) = n.cross(x_b);
  R_CB.col(2) = n;

  const std::vector<Eigen::Vector3d> outline = Outline(p);
  const double board_size = (outline[2] - outline[0]).norm();
  Eigen::Vector3d t_CB = r * (cam.fx() * board_size / (v.size * std::hypot(span_u, span_v)));
  const std::string name = "calibration view " + std::to_string(index);
  for (int iter = 0; iter < 100; ++iter) {
    double u0 = 1e300, u1b = -1e300, v0 = 1e300, v1 = -1e300;
    for (const Eigen::Vector3d& q : outline) {
      const auto px = cam.ProjectCamera(R_CB * q + t_CB, true);
      if (!px) throw std::invalid_argument(name + ": the board is behind the camera");
      u0 = std::min(u0, px->x());
      u1b = std::max(u1b, px->x());
      v0 = std::min(v0, px->y());
      v1 = std::max(v1, px->y());
    }
    const double size = std::max((u1b - u0) / span_u, (v1 - v0) / span_v);
    auto place = [&](double align, double lo, double hi, double centre, double m_lo, double m_hi) {
      if (align < -0.5) return m_lo - lo;
      if (align > 0.5) return m_hi - hi;
      return centre - 0.5 * (lo + hi);
    };
    const double du = place(v.align_x, u0, u1b, 0.5 * (w - 1.0), m, w - 1.0 - m);
    const double dv = place(v.align_y, v0, v1, 0.5 * (h - 1.0), m, h - 1.0 - m);
    if (std::abs(size - v.size) < 1e-9 && std::abs(du) < 1e-6 && std::abs(dv) < 1e-6) break;
    t_CB *= size / v.size;  // farther when too large; keeps the board's place in the image
    t_CB.x() += du * t_CB.z() / cam.fx();
    t_CB.y() += dv * t_CB.z() / cam.fy();
  }
  // The whole outline must lie inside the frame, margin included, and the camera above the board.
  for (const Eigen::Vector3d& q : outline) {
    const auto px = cam.ProjectCamera(R_CB * q + t_CB, true);
    if (!px || px->x() < m - 1e-3 || px->x() > w - 1.0 - m + 1e-3 || px->y() < m - 1e-3 ||
        px->y() > h - 1.0 - m + 1e-3) {
      throw std::invalid_argument(name + ": the board does not fit the frame as planned");
    }
  }
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear() = R_CB;
  X_CW.translation() = t_CB;
  const Eigen::Isometry3d X_WC = X_CW.inverse();
  if (!(X_WC.translation().z() > 0.0)) throw std::invalid_argument(name + ": the camera is below the board");
  return X_WC;
}

}  // namespace

std::vector<CalibrationViewPlan> DefaultCalibrationPlan() {
  std::vector<CalibrationViewPlan> plan = {
      // Centred: fronto-parallel, then tilted every way (the focal length needs tilt).
      {0, 0, 0.95, 0, 0, 0},    {0, 0, 0.90, 25, 0, 5},    {0, 0, 0.90, 25, 90, -5},   {0, 0, 0.85, 40, 45, 0},
      {0, 0, 0.85, 40, 225, 0}, {0, 0, 0.70, 30, 135, 45}, {0, 0, 0.70, 35, 315, -60},
  };
  // Edges.
  const double edges[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  for (int k = 0; k < 4; ++k) plan.push_back({edges[k][0], edges[k][1], 0.60, 35, 90.0 * k + 20, 10.0 * k - 15});
  // Corners, where the distortion is largest: three sizes and turns each.
  const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (int k = 0; k < 4; ++k) {
    const double ax = corners[k][0], ay = corners[k][1];
    plan.push_back({ax, ay, 0.55, 30, 45.0 + 90.0 * k, std::fmod(17.0 * k, 40.0) - 20});
    plan.push_back({ax, ay, 0.40, 20, 135.0 + 90.0 * k, 15.0 - 10.0 * k});
    plan.push_back({ax, ay, 0.50, 38, 225.0 + 90.0 * k, 90});
  }
  return plan;
}

cv::Mat MakeChessboardTexture(const CalibrationTargetParams& p) {
  ValidateParams("calibration_target", p);
  const int t = p.texels_per_square;
  const int nx = p.cols + 1 + 2 * p.margin_squares, ny = p.rows + 1 + 2 * p.margin_squares;
  cv::Mat image(ny * t, nx * t, CV_8UC3, cv::Scalar::all(p.white_grey));
  for (int sy = 0; sy < p.rows + 1; ++sy) {
    for (int sx = 0; sx < p.cols + 1; ++sx) {
      // The top-left square is black, as on OpenCV's printed pattern.
      if ((sx + sy) % 2 != 0) continue;
      const cv::Rect r((sx + p.margin_squares) * t, (sy + p.margin_squares) * t, t, t);
      image(r).setTo(cv::Scalar::all(p.black_grey));
    }
  }
  return image;
}

CalibrationTarget::CalibrationTarget(const render::CameraParams& camera, const CalibrationTargetParams& params,
                                     const std::vector<CalibrationViewPlan>& plan)
    : camera_(camera), params_(params) {
  ValidateParams("calibration_target", params_);
  if (plan.empty()) throw std::invalid_argument("CalibrationTarget: empty view plan");
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const CalibrationViewPlan& v = plan[i];
    if (!(v.size > 0.0 && v.size <= 1.0) || !(v.view_deg >= 0.0 && v.view_deg <= 60.0)) {
      throw std::invalid_argument("CalibrationViewPlan " + std::to_string(i) + ": size in (0, 1], view_deg in [0, 60]");
    }
    X_WC_.push_back(SolveView(camera_, params_, v, static_cast<int>(i)));
  }
  // Texel size square / t; the image is centred on the board, so the world origin (the
  // image centre) is the board's centre.
  const cv::Mat texture = MakeChessboardTexture(params_);
  render::WorldFile wf;
  wf.a = params_.square_m / params_.texels_per_square;
  wf.e = -wf.a;
  wf.c = 0.0;
  wf.f = 0.0;
  auto ortho = std::make_shared<render::Orthophoto>(texture, wf, 1.0, "calibration chessboard (in memory)");
  renderer_ = std::make_unique<render::Renderer>(camera_, render::World::FromOrthophoto(ortho, params_.fill_grey));
}

CalibrationTarget::~CalibrationTarget() = default;

void CalibrationTarget::Render(int view, msgs::Image& out) {
  render::Scene scene;
  scene.X_WC = {X_WC(view)};
  scene.distortion = true;
  scene.noise_sigma = params_.noise_sigma;
  Rng rng = Rng::Stream(params_.seed, "tools/calibration/calibration_target/noise/" + std::to_string(view));
  scene.noise_seed = rng.NextU64();
  renderer_->Render(scene, out.pixels);
  const double period_ns = 1e9 / camera_.params().rate_hz;
  out.t_sample = static_cast<msgs::TimeNs>(std::llround(view * period_ns));
}

msgs::Image CalibrationTarget::Render(int view) {
  msgs::Image out;
  Render(view, out);
  return out;
}

std::vector<msgs::Image> CalibrationTarget::RenderAll() {
  std::vector<msgs::Image> frames(static_cast<std::size_t>(view_count()));
  for (int i = 0; i < view_count(); ++i) Render(i, frames[static_cast<std::size_t>(i)]);
  return frames;
}

Eigen::Vector3d CalibrationTarget::CornerWorld(int i, int j) const {
  return {(i - 0.5 * (params_.cols - 1)) * params_.square_m, (0.5 * (params_.rows - 1) - j) * params_.square_m, 0.0};
}

std::vector<cv::Point2f> CalibrationTarget::TrueCorners(int view) const {
  std::vector<cv::Point2f> out;
  for (int j = 0; j < params_.rows; ++j) {
    for (int i = 0; i < params_.cols; ++i) {
      const auto px = camera_.Project(X_WC(view), CornerWorld(i, j), true);
      out.emplace_back(static_cast<float>(px->x()), static_cast<float>(px->y()));
    }
  }
  return out;
}

}  // namespace boomerang::tools
