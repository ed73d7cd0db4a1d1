#include "nav/integrity/nav_health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace boomerang::nav {

namespace {
// A refused fix's NIS can be any size; capped so one wild fix cannot hold the mean up
// for a whole window.
constexpr double kNisCap = 100.0;
// Samples of the field at rest that make its reference strength.
constexpr int kMagRestSamples = 50;
// The IMU noise estimate's time constant, s.
constexpr double kNoiseWindowS = 1.0;

std::string Seconds(msgs::TimeNs dt) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", msgs::ToSeconds(dt));
  return text;
}

void Add(std::string* reasons, const std::string& reason) {
  if (!reasons->empty()) *reasons += "; ";
  *reasons += reason;
}

bool SilentSince(msgs::TimeNs last, msgs::TimeNs now, double bound_s) {
  return last >= 0 && msgs::ToSeconds(now - last) > bound_s;
}
}  // namespace

NavHealthMonitor::NavHealthMonitor(const NavHealthParams& params)
    : params_((ValidateParams("nav.health", params), params)),
      baro_stuck_(params.stuck_samples),
      nis_(static_cast<std::size_t>(params_.nis_window)),
      scale_errors_(static_cast<std::size_t>(params_.scale_window)) {
  imu_stuck_.fill(StuckDetector<1>(params.stuck_samples));
  mag_stuck_.fill(StuckDetector<1>(params.stuck_samples));
}

void NavHealthMonitor::OnImu(const msgs::ImuSample& imu) {
  const double dt = last_imu_t_ < 0 ? 0.0 : msgs::ToSeconds(imu.t_sample - last_imu_t_);
  last_imu_t_ = imu.t_sample;
  if (dt > 0.0) {
    if (imu_period_s_ <= 0.0 || dt < imu_period_s_) imu_period_s_ = dt;
    const double missing = std::max(0.0, std::round(dt / imu_period_s_) - 1.0);
    imu_missing_rate_ = imu_missing_rate_ * std::exp(-dt / kNoiseWindowS) + missing / kNoiseWindowS;
  }
  // Second differences remove the motion's rate and its steady change: what is left at
  // 1 kHz is the sensor's white noise (6 sigma^2 in the mean square).
  const double k = -std::expm1(-dt / kNoiseWindowS);
  for (int i = 0; i < 6; ++i) {
    const double v = i < 3 ? imu.specific_force_B[i] : imu.w_WB_B[i - 3];
    if (imu_samples_ >= 2) {
      const double d2 = v - 2.0 * imu_prev_[i] + imu_prev2_[i];
      imu_d2_[i] += (imu_samples_ == 2 ? 1.0 : k) * (d2 * d2 - imu_d2_[i]);
    }
    imu_prev2_[i] = imu_prev_[i];
    imu_prev_[i] = v;
  }
  if (imu_samples_ < 3) ++imu_samples_;
  for (int i = 0; i < 3; ++i) {
    imu_stuck_[i].Observe({imu.specific_force_B[i]});
    imu_stuck_[3 + i].Observe({imu.w_WB_B[i]});
  }
}

double NavHealthMonitor::ImuNoise(int which) const {
  if (imu_samples_ < 3) return 0.0;
  double worst = 0.0;
  for (int i = 3 * which; i < 3 * which + 3; ++i) worst = std::max(worst, imu_d2_[i]);
  return std::sqrt(worst / 6.0);
}

void NavHealthMonitor::OnBaro(const msgs::BaroSample& baro) {
  last_baro_t_ = baro.t_sample;
  baro_stuck_.Observe({static_cast<double>(baro.pressure_pa)});
}

void NavHealthMonitor::OnMag(const msgs::MagSample& mag) {
  last_mag_t_ = mag.t_sample;
  for (int i = 0; i < 3; ++i) mag_stuck_[i].Observe({mag.field_B[i]});
  mag_strength_ = mag.field_B.norm();
  if (!flying_ && mag_rest_count_ < kMagRestSamples) {
    mag_rest_sum_ += mag_strength_;
    ++mag_rest_count_;
  }
}

void NavHealthMonitor::OnMapFixNis(double nis) {
  const double v = std::isfinite(nis) ? std::min(nis, kNisCap) : kNisCap;
  nis_.Push(v);
}

void NavHealthMonitor::OnFrame(const msgs::VisionFrameReport& frame, double height_m) {
  last_frame_t_ = frame.t;
  if (!flying_) {
    frozen_run_ = blind_run_ = exposure_run_ = 0;
    return;
  }
  frozen_run_ = frame.repeated ? frozen_run_ + 1 : 0;
  const bool high_enough = height_m >= params_.camera_min_height_m;
  if (frame.processed && high_enough) {
    blind_run_ = frame.features < params_.blind_features ? blind_run_ + 1 : 0;
  }
  if (high_enough && frame.fix_scale > 0.0) {
    scale_errors_.Push(frame.fix_scale - 1.0);
  }
  const bool dark_for_the_flight = reference_dn_ > 0.0 && frame.mean_dn < params_.dark_fraction * reference_dn_;
  const bool exposed_wrong =
      frame.mean_dn < params_.dark_mean_dn || frame.mean_dn > params_.bright_mean_dn || dark_for_the_flight;
  exposure_run_ = exposed_wrong ? exposure_run_ + 1 : 0;
  if (!exposed_wrong) {
    // The reference follows the ground's brightness, never a failing camera's.
    const double dt = reference_t_ < 0 ? 0.0 : msgs::ToSeconds(frame.t - reference_t_);
    reference_t_ = frame.t;
    reference_dn_ = reference_dn_ < 0.0 ? frame.mean_dn
                                        : reference_dn_ - std::expm1(-dt / params_.exposure_reference_s) *
                                                              (frame.mean_dn - reference_dn_);
  }
}

double NavHealthMonitor::Rate(double rate, std::int64_t* last, std::int64_t now, double dt_s) const {
  const std::int64_t fresh = *last < 0 ? 0 : now - *last;
  *last = now;
  const double tau = params_.refusal_window_s;
  return rate * std::exp(-dt_s / tau) + static_cast<double>(fresh) / tau;
}

bool NavHealthMonitor::Update(const NavHealthInputs& in) {
  // Aiding clocks: a fix counts from when its counter moved (the first look starts them).
  if (in.position_fixes != position_fixes_ || in.gps_trusted || last_position_t_ < 0) last_position_t_ = in.t;
  if (in.velocity_fixes != velocity_fixes_ || in.position_fixes != position_fixes_ || in.gps_trusted ||
      last_aid_t_ < 0) {
    last_aid_t_ = in.t;
  }
  position_fixes_ = in.position_fixes;
  velocity_fixes_ = in.velocity_fixes;
  const double dt_s = last_update_t_ < 0 ? 0.0 : msgs::ToSeconds(in.t - last_update_t_);
  last_update_t_ = in.t;
  baro_refusal_rate_ = Rate(baro_refusal_rate_, &baro_refusals_, in.baro_refusals, dt_s);
  gps_refusal_rate_ = Rate(gps_refusal_rate_, &gps_refusals_, in.gps_refusals, dt_s);
  odometry_refusal_rate_ = Rate(odometry_refusal_rate_, &odometry_refusals_, in.odometry_refusals, dt_s);
  mag_refusal_rate_ = Rate(mag_refusal_rate_, &mag_refusals_, in.mag_refusals, dt_s);
  flying_ = in.flying;
  if (!in.flying) {
    // On the ground the clocks wait for the take-off and the stuck counts restart (a
    // vehicle at rest with a quiet sensor may repeat a reading).
    last_position_t_ = last_aid_t_ = in.t;
    for (StuckDetector<1>& d : imu_stuck_) d.Reset();
    imu_samples_ = 0;  // and the noise estimates (a touchdown's shock is no sensor noise)
    baro_stuck_.Reset();
    for (StuckDetector<1>& d : mag_stuck_) d.Reset();
  }

  std::uint32_t failed = 0;
  if (in.horizontal_sigma_m > params_.lost_sigma_m) {
    failed |= msgs::kCheckSigmaLost;
  } else if (in.horizontal_sigma_m > params_.degraded_sigma_m) {
    failed |= msgs::kCheckSigmaDegraded;
  }
  if (in.flying) {
    if (msgs::ToSeconds(in.t - last_aid_t_) > params_.lost_after_s) {
      failed |= msgs::kCheckUnaided;
    } else if (msgs::ToSeconds(in.t - last_position_t_) > params_.degraded_after_s) {
      failed |= msgs::kCheckUnfixed;
    }
  }
  if (nis_.full() && map_fix_nis_mean() > params_.nis_mean_bound) {
    failed |= msgs::kCheckNisInconsistent;
  }
  for (const StuckDetector<1>& d : imu_stuck_) {
    if (d.stuck()) failed |= msgs::kCheckImuStuck;
  }
  if (baro_stuck_.stuck()) failed |= msgs::kCheckBaroStuck;
  for (const StuckDetector<1>& d : mag_stuck_) {
    if (d.stuck()) failed |= msgs::kCheckMagStuck;
  }
  const double silent = params_.silent_after_s;
  if (SilentSince(last_imu_t_, in.t, silent)) failed |= msgs::kCheckImuSilent;
  if (SilentSince(last_baro_t_, in.t, silent)) failed |= msgs::kCheckBaroSilent;
  if (SilentSince(last_mag_t_, in.t, silent)) failed |= msgs::kCheckMagSilent;
  if (in.gyro_bias_radps > params_.gyro_bias_bound_radps) failed |= msgs::kCheckGyroBias;
  if (in.accel_bias_mps2 > params_.accel_bias_bound_mps2) failed |= msgs::kCheckAccelBias;
  if (baro_refusal_rate_ > params_.refusal_rate_bound_hz) failed |= msgs::kCheckBaroInconsistent;
  if (gps_refusal_rate_ > params_.refusal_rate_bound_hz) failed |= msgs::kCheckGpsInconsistent;
  if (odometry_refusal_rate_ > params_.refusal_rate_bound_hz) failed |= msgs::kCheckOdometryInconsistent;
  if (mag_refusal_rate_ > params_.refusal_rate_bound_hz) failed |= msgs::kCheckMagInconsistent;
  if (in.flying && mag_rest_count_ == kMagRestSamples) {
    const double rest = mag_rest_sum_ / kMagRestSamples;
    if (std::abs(mag_strength_ - rest) > params_.mag_strength_tolerance * rest) failed |= msgs::kCheckMagImplausible;
  }
  if (frozen_run_ >= params_.frozen_frames) failed |= msgs::kCheckCameraFrozen;
  if (in.flying && SilentSince(last_frame_t_, in.t, params_.camera_silent_after_s)) {
    failed |= msgs::kCheckCameraSilent;
  }
  if (exposure_run_ >= params_.exposure_frames) failed |= msgs::kCheckCameraExposure;
  if (in.flying && ImuNoise(1) > params_.gyro_noise_bound_radps) failed |= msgs::kCheckGyroNoisy;
  if (in.flying && imu_missing_rate_ > params_.imu_missing_bound_hz) failed |= msgs::kCheckImuIntermittent;
  if (in.flying && ImuNoise(0) > params_.accel_noise_bound_mps2) failed |= msgs::kCheckAccelNoisy;
  if (blind_run_ >= params_.blind_frames) failed |= msgs::kCheckCameraBlind;
  if (scale_errors_.full() && std::abs(scale_error_mean()) > params_.scale_error_bound) {
    failed |= msgs::kCheckHeightScale;
  }
  if (in.motor_failing) failed |= msgs::kCheckMotor;
  status_.checks = failed;

  const msgs::NavHealthState state = (failed & (msgs::kCheckSigmaLost | msgs::kCheckUnaided))
                                         ? msgs::NavHealthState::kLost
                                     : failed != 0 ? msgs::NavHealthState::kDegraded
                                                   : msgs::NavHealthState::kHealthy;
  if (state == status_.state) return false;
  status_.state = state;
  status_.reason = Reason(failed, in);
  return true;
}

std::string NavHealthMonitor::Reason(std::uint32_t failed, const NavHealthInputs& in) const {
  std::string reasons;
  char text[96];
  if (failed & (msgs::kCheckSigmaLost | msgs::kCheckSigmaDegraded)) {
    std::snprintf(text, sizeof text, "horizontal sigma %.1f m > %.1f m", in.horizontal_sigma_m,
                  failed & msgs::kCheckSigmaLost ? params_.lost_sigma_m : params_.degraded_sigma_m);
    Add(&reasons, text);
  }
  if (failed & msgs::kCheckUnaided) Add(&reasons, "no horizontal aiding for " + Seconds(in.t - last_aid_t_));
  if (failed & msgs::kCheckUnfixed) Add(&reasons, "no position fix for " + Seconds(in.t - last_position_t_));
  if (failed & msgs::kCheckHeightScale) {
    std::snprintf(text, sizeof text, "height disagrees with the camera (map scale %.3f)", 1.0 + scale_error_mean());
    Add(&reasons, text);
  }
  if (failed & msgs::kCheckNisInconsistent) {
    std::snprintf(text, sizeof text, "map fixes inconsistent (mean NIS %.1f > %.1f)", map_fix_nis_mean(),
                  params_.nis_mean_bound);
    Add(&reasons, text);
  }
  // The sensor checks by name.
  const std::uint32_t named = failed & ~(msgs::kCheckSigmaLost | msgs::kCheckSigmaDegraded | msgs::kCheckUnaided |
                                         msgs::kCheckUnfixed | msgs::kCheckNisInconsistent | msgs::kCheckHeightScale);
  if (named != 0) Add(&reasons, msgs::NavCheckNames(named));
  return reasons;
}

}  // namespace boomerang::nav
