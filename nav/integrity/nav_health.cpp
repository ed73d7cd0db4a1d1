#include "nav/integrity/nav_health.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace boomerang::nav {

namespace {
// A refused fix's NIS can be any size; capped so one wild fix cannot hold the mean up
// for a whole window.
constexpr double kNisCap = 100.0;

std::string Seconds(msgs::TimeNs dt) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", msgs::ToSeconds(dt));
  return text;
}

void Add(std::string* reasons, const std::string& reason) {
  if (!reasons->empty()) *reasons += "; ";
  *reasons += reason;
}
}  // namespace

NavHealthMonitor::NavHealthMonitor(const NavHealthParams& params)
    : params_((ValidateParams("nav.health", params), params)),
      imu_stuck_(params.stuck_samples),
      baro_stuck_(params.stuck_samples),
      mag_stuck_(params.stuck_samples),
      nis_(static_cast<std::size_t>(params_.nis_window), 0.0) {}

void NavHealthMonitor::OnImu(const msgs::ImuSample& imu) {
  const Eigen::Vector3d& f = imu.specific_force_B;
  const Eigen::Vector3d& w = imu.w_WB_B;
  imu_stuck_.Observe({f.x(), f.y(), f.z(), w.x(), w.y(), w.z()});
}

void NavHealthMonitor::OnBaro(const msgs::BaroSample& baro) {
  baro_stuck_.Observe({static_cast<double>(baro.pressure_pa)});
}

void NavHealthMonitor::OnMag(const msgs::MagSample& mag) {
  mag_stuck_.Observe({mag.field_B.x(), mag.field_B.y(), mag.field_B.z()});
}

void NavHealthMonitor::OnMapFixNis(double nis) {
  const double v = std::isfinite(nis) ? std::min(nis, kNisCap) : kNisCap;
  if (nis_count_ == nis_.size()) nis_sum_ -= nis_[nis_next_];  // full: the oldest leaves
  nis_[nis_next_] = v;
  nis_sum_ += v;
  nis_next_ = (nis_next_ + 1) % nis_.size();
  nis_count_ = std::min(nis_count_ + 1, nis_.size());
}

double NavHealthMonitor::map_fix_nis_mean() const {
  return nis_count_ == 0 ? 0.0 : nis_sum_ / static_cast<double>(nis_count_);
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
  if (!in.flying) {
    // On the ground the clocks wait for the take-off and the stuck counts restart (a
    // vehicle at rest with a quiet sensor may repeat a reading).
    last_position_t_ = last_aid_t_ = in.t;
    imu_stuck_.Reset();
    baro_stuck_.Reset();
    mag_stuck_.Reset();
  }

  unsigned failed = 0;
  if (in.horizontal_sigma_m > params_.lost_sigma_m) {
    failed |= kSigmaLost;
  } else if (in.horizontal_sigma_m > params_.degraded_sigma_m) {
    failed |= kSigmaDegraded;
  }
  if (in.flying) {
    if (msgs::ToSeconds(in.t - last_aid_t_) > params_.lost_after_s) {
      failed |= kUnaided;
    } else if (msgs::ToSeconds(in.t - last_position_t_) > params_.degraded_after_s) {
      failed |= kUnfixed;
    }
  }
  if (static_cast<int>(nis_count_) >= params_.nis_window && map_fix_nis_mean() > params_.nis_mean_bound) {
    failed |= kNisInconsistent;
  }
  if (imu_stuck_.stuck()) failed |= kImuStuck;
  if (baro_stuck_.stuck()) failed |= kBaroStuck;
  if (mag_stuck_.stuck()) failed |= kMagStuck;

  const msgs::NavHealthState state = (failed & (kSigmaLost | kUnaided)) ? msgs::NavHealthState::kLost
                                     : failed != 0                      ? msgs::NavHealthState::kDegraded
                                                                        : msgs::NavHealthState::kHealthy;
  if (state == status_.state) return false;
  status_.state = state;
  status_.reason = Reason(failed, in);
  return true;
}

std::string NavHealthMonitor::Reason(unsigned failed, const NavHealthInputs& in) const {
  std::string reasons;
  char text[96];
  if (failed & (kSigmaLost | kSigmaDegraded)) {
    std::snprintf(text, sizeof text, "horizontal sigma %.1f m > %.1f m", in.horizontal_sigma_m,
                  failed & kSigmaLost ? params_.lost_sigma_m : params_.degraded_sigma_m);
    Add(&reasons, text);
  }
  if (failed & kUnaided) Add(&reasons, "no horizontal aiding for " + Seconds(in.t - last_aid_t_));
  if (failed & kUnfixed) Add(&reasons, "no position fix for " + Seconds(in.t - last_position_t_));
  if (failed & kNisInconsistent) {
    std::snprintf(text, sizeof text, "map fixes inconsistent (mean NIS %.1f > %.1f)", map_fix_nis_mean(),
                  params_.nis_mean_bound);
    Add(&reasons, text);
  }
  if (failed & kImuStuck) Add(&reasons, "IMU stuck");
  if (failed & kBaroStuck) Add(&reasons, "barometer stuck");
  if (failed & kMagStuck) Add(&reasons, "magnetometer stuck");
  return reasons;
}

}  // namespace boomerang::nav
