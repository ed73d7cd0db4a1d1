#include "physics/sensors/gps.h"

#include <cmath>
#include <cstdint>

namespace boomerang::physics {

Gps::Gps(const GpsParams& params, Rng rng) : params_(params), rng_(rng) {
  ValidateParams("gps", params);

  const double dt = 1.0 / params.rate_hz;
  gm_[0] = GaussMarkov(params.horizontal_gm_sigma_m, params.gm_time_constant_s, dt);
  gm_[1] = GaussMarkov(params.horizontal_gm_sigma_m, params.gm_time_constant_s, dt);
  gm_[2] = GaussMarkov(params.vertical_gm_sigma_m, params.gm_time_constant_s, dt);
  for (auto& gm : gm_) gm.Start(rng_);

  latency_ns_ = msgs::FromSeconds(params.latency_s);
  reacquisition_ns_ = msgs::FromSeconds(params.reacquisition_s);
  horizontal_sigma_m_ = std::hypot(params.horizontal_white_sigma_m, params.horizontal_gm_sigma_m);
  vertical_sigma_m_ = std::hypot(params.vertical_white_sigma_m, params.vertical_gm_sigma_m);
}

Eigen::Vector3d Gps::correlated_error() const { return {gm_[0].value(), gm_[1].value(), gm_[2].value()}; }

msgs::GpsFix Gps::Sample(const Truth& truth, bool jammed) {
  // The noise is drawn first and always, in a fixed order.
  for (auto& gm : gm_) gm.Step(rng_);
  const double we = rng_.Normal();
  const double wn = rng_.Normal();
  const double wu = rng_.Normal();
  const double ve = rng_.Normal();
  const double vn = rng_.Normal();
  const double vu = rng_.Normal();

  // Reacquisition counts from the first sample seen outside the jamming.
  if (jammed) {
    lost_ = true;
    clear_started_ = false;
  } else if (lost_) {
    if (!clear_started_) {
      clear_started_ = true;
      clear_since_ = truth.t;
    }
    if (truth.t - clear_since_ >= reacquisition_ns_) lost_ = false;
  }

  msgs::GpsFix fix;
  fix.t_sample = truth.t;
  fix.has_fix = !jammed && !lost_;
  if (!fix.has_fix) return fix;

  const double hw = params_.horizontal_white_sigma_m;
  const double vw = params_.vertical_white_sigma_m;
  fix.p_W = truth.p_WB + correlated_error() + Eigen::Vector3d(hw * we, hw * wn, vw * wu);
  fix.v_W = truth.v_WB + params_.velocity_sigma_mps * Eigen::Vector3d(ve, vn, vu);
  fix.horizontal_accuracy_m = horizontal_sigma_m_;
  fix.vertical_accuracy_m = vertical_sigma_m_;
  fix.satellites = static_cast<std::uint8_t>(params_.satellites);
  return fix;
}

}  // namespace boomerang::physics
