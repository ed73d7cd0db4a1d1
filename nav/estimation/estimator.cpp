#include "nav/estimation/estimator.h"

#include <algorithm>
#include <cmath>

namespace boomerang::nav {

Estimator::Estimator(const EstimatorParams& params)
    : params_((ValidateParams("estimator", params), params)),
      eskf_(params.eskf),
      baro_(params.baro_reference_samples) {}

void Estimator::ResetInitWindow() {
  imu_count_ = 0;
  f_sum_.setZero();
  f_sq_sum_.setZero();
  w_sum_.setZero();
  mag_count_ = 0;
  mag_sum_.setZero();
  gps_count_ = 0;
  gps_sum_.setZero();
}

void Estimator::OnImu(const msgs::ImuSample& imu) {
  t_latest_ = std::max(t_latest_, imu.t_sample);
  if (eskf_.initialized()) {
    eskf_.Predict(imu);
    if (stationary_ && imu.t_sample - last_zupt_ >= msgs::FromSeconds(params_.zupt_period_s)) {
      eskf_.UpdateZeroVelocity(params_.zupt_sigma_mps);
      last_zupt_ = imu.t_sample;
    }
    return;
  }
  if (imu_count_ == 0) init_start_ = imu.t_sample;
  ++imu_count_;
  f_sum_ += imu.specific_force_B;
  f_sq_sum_ += imu.specific_force_B.cwiseAbs2();
  w_sum_ += imu.w_WB_B;
  TryInitialize(imu.t_sample);
}

void Estimator::TryInitialize(msgs::TimeNs t) {
  const msgs::TimeNs elapsed = t - init_start_;
  if (elapsed < msgs::FromSeconds(params_.init_duration_s)) return;
  const double n = static_cast<double>(imu_count_);
  const Eigen::Vector3d f_mean = f_sum_ / n;
  if (params_.init_max_accel_std_mps2 > 0.0) {
    const double var = (f_sq_sum_ / n - f_mean.cwiseAbs2()).cwiseMax(0.0).sum();
    if (std::sqrt(var) > params_.init_max_accel_std_mps2) {  // moved during the window: start again
      ResetInitWindow();
      return;
    }
  }
  const bool mag_ready = !params_.use_mag || mag_count_ > 0;
  if (!mag_ready && elapsed < msgs::FromSeconds(params_.init_duration_s + params_.init_mag_timeout_s)) return;

  msgs::ImuSample mean_imu;
  mean_imu.t_sample = t;
  mean_imu.specific_force_B = f_mean;
  mean_imu.w_WB_B = w_sum_ / n;
  msgs::MagSample mean_mag;
  mean_mag.t_sample = t;
  if (params_.use_mag && mag_count_ > 0) mean_mag.field_B = mag_sum_ / static_cast<double>(mag_count_);

  const EskfParams& ep = params_.eskf;
  Eigen::Vector3d p0(0.0, 0.0, params_.initial_height_m);
  Eigen::Vector3d sigma0(ep.initial_position_sigma_m, ep.initial_position_sigma_m, ep.initial_height_sigma_m);
  if (params_.use_gps && gps_count_ > 0) {
    const Eigen::Vector3d gps_mean = gps_sum_ / static_cast<double>(gps_count_);
    p0.head<2>() = gps_mean.head<2>();
    // Only the fix's white part: its slow error defines the frame (the filter's b_gps is 0 here).
    sigma0.head<2>().setConstant(std::sqrt(eskf_.GpsWhiteVariance(gps_last_accuracy_m_)));
    if (params_.gps_height_relative_to_takeoff) {
      gps_height_offset_m_ = gps_mean.z() - params_.initial_height_m;
      has_gps_height_offset_ = true;
    }
  }
  if (eskf_.Initialize(mean_imu, mean_mag, t, p0, sigma0)) {
    last_zupt_ = t;
    frame_from_gps_ = params_.use_gps && gps_count_ > 0;
  } else {
    has_gps_height_offset_ = false;
    ResetInitWindow();
  }
}

void Estimator::OnMag(const msgs::MagSample& mag) {
  t_latest_ = std::max(t_latest_, mag.t_sample);
  if (!params_.use_mag) return;
  if (eskf_.initialized()) {
    if (mag_excluded_) return;
    eskf_.UpdateMag(mag);
  } else if (imu_count_ > 0) {
    ++mag_count_;
    mag_sum_ += mag.field_B;
  }
}

void Estimator::OnBaro(const msgs::BaroSample& baro) {
  t_latest_ = std::max(t_latest_, baro.t_sample);
  // The reference forms from the first samples, on the ground, before or after init.
  if (!baro_.AddSample(baro)) return;
  if (!params_.use_baro || !eskf_.initialized() || baro_excluded_) return;
  eskf_.UpdateBaroHeight(baro_.height_m() + params_.initial_height_m, params_.eskf.baro_sigma_m, baro.t_sample);
}

void Estimator::OnGps(const msgs::GpsFix& fix) {
  t_latest_ = std::max(t_latest_, fix.t_sample);
  if (!params_.use_gps || !gps_trusted_ || !fix.has_fix) return;
  if (!eskf_.initialized()) {
    if (imu_count_ > 0) {
      ++gps_count_;
      gps_sum_ += fix.p_W;
      gps_last_accuracy_m_ = fix.horizontal_accuracy_m;
    }
    return;
  }
  msgs::GpsFix local = fix;
  if (params_.gps_height_relative_to_takeoff) {
    if (!has_gps_height_offset_) {
      // No fix at rest: take the offset from the filter's height now (baro-referenced).
      gps_height_offset_m_ = fix.p_W.z() - eskf_.p_W().z();
      has_gps_height_offset_ = true;
    }
    local.p_W.z() -= gps_height_offset_m_;
  }
  last_gps_result_ = eskf_.UpdateGps(local);
  frame_from_gps_ = frame_from_gps_ || last_gps_result_.position == UpdateStatus::kAccepted ||
                    last_gps_result_.position == UpdateStatus::kReset;
}

msgs::NavEstimate Estimator::Estimate() const {
  if (eskf_.initialized()) return eskf_.Estimate();
  msgs::NavEstimate e;
  e.t_sample = t_latest_;
  return e;
}

}  // namespace boomerang::nav
