#include "physics/dryden_turbulence.h"

#include <algorithm>
#include <cmath>

namespace boomerang::physics {

namespace {
constexpr double kFeetPerMetre = 1.0 / 0.3048;
constexpr double kDegToRad = 0.017453292519943295769;
}  // namespace

DrydenScales LowAltitudeDrydenScales(double height_m, double w20_mps) {
  const double h_ft = std::clamp(height_m * kFeetPerMetre, 10.0, 1000.0);
  const double s = 0.177 + 0.000823 * h_ft;
  DrydenScales d;
  d.sigma_w_mps = 0.1 * w20_mps;
  d.sigma_u_mps = d.sigma_w_mps / std::pow(s, 0.4);
  d.sigma_v_mps = d.sigma_u_mps;
  d.length_w_m = h_ft / kFeetPerMetre;
  d.length_u_m = h_ft / std::pow(s, 1.2) / kFeetPerMetre;
  d.length_v_m = d.length_u_m;
  return d;
}

DrydenTurbulence::DrydenTurbulence(const TurbulenceParams& params, double dt_s, double wind_from_deg, Rng rng)
    : params_(params), dt_s_(dt_s), rng_(rng) {
  const double b = wind_from_deg * kDegToRad;
  downwind_W_ = Eigen::Vector3d(-std::sin(b), -std::cos(b), 0.0);
  left_W_ = Eigen::Vector3d(-downwind_W_.y(), downwind_W_.x(), 0.0);
  refresh_ticks_ = std::max(1, static_cast<int>(std::lround(params.refresh_period_s / dt_s)));
  for (int i = 0; i < 3; ++i) z_[i] = rng_.Normal();
}

void DrydenTurbulence::Refresh(double height_m, double airspeed_mps) {
  scales_ = LowAltitudeDrydenScales(height_m, params_.w20_mps);
  const double v = std::max(airspeed_mps, params_.min_airspeed_mps);
  sigma_ = Eigen::Vector3d(scales_.sigma_u_mps, scales_.sigma_v_mps, scales_.sigma_w_mps);
  const Eigen::Vector3d length(scales_.length_u_m, scales_.length_v_m, scales_.length_w_m);
  for (int i = 0; i < 3; ++i) {
    phi_[i] = std::exp(-v * dt_s_ / length[i]);
    // 1 - phi^2 = -expm1(-2 V dt / L), exact even when phi is close to 1.
    drive_[i] = std::sqrt(-std::expm1(-2.0 * v * dt_s_ / length[i]));
  }
}

const Eigen::Vector3d& DrydenTurbulence::Step(double height_m, double airspeed_mps) {
  if (ticks_to_refresh_ == 0) {
    Refresh(height_m, airspeed_mps);
    ticks_to_refresh_ = refresh_ticks_;
  }
  --ticks_to_refresh_;
  for (int i = 0; i < 3; ++i) {
    z_[i] = phi_[i] * z_[i] + drive_[i] * rng_.Normal();
    gust_uvw_[i] = sigma_[i] * z_[i];
  }
  gust_W_ = gust_uvw_.x() * downwind_W_ + gust_uvw_.y() * left_W_;
  gust_W_.z() = gust_uvw_.z();
  return gust_W_;
}

}  // namespace boomerang::physics
