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
      mag_stuck_(params.stuck_samples) {}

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
  nis_.push_back(v);
  nis_sum_ += v;
  if (static_cast<int>(nis_.size()) > params_.nis_window) {
    nis_sum_ -= nis_.front();
    nis_.pop_front();
  }
}

double NavHealthMonitor::map_fix_nis_mean() const {
  return nis_.empty() ? 0.0 : nis_sum_ / static_cast<double>(nis_.size());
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

  std::string lost, degraded;
  char text[96];
  if (in.horizontal_sigma_m > params_.lost_sigma_m) {
    std::snprintf(text, sizeof text, "horizontal sigma %.1f m > %.1f m", in.horizontal_sigma_m, params_.lost_sigma_m);
    Add(&lost, text);
  } else if (in.horizontal_sigma_m > params_.degraded_sigma_m) {
    std::snprintf(text, sizeof text, "horizontal sigma %.1f m > %.1f m", in.horizontal_sigma_m,
                  params_.degraded_sigma_m);
    Add(&degraded, text);
  }
  if (in.flying) {
    const msgs::TimeNs unaided = in.t - last_aid_t_;
    const msgs::TimeNs unfixed = in.t - last_position_t_;
    if (msgs::ToSeconds(unaided) > params_.lost_after_s) {
      Add(&lost, "no horizontal aiding for " + Seconds(unaided));
    } else if (msgs::ToSeconds(unfixed) > params_.degraded_after_s) {
      Add(&degraded, "no position fix for " + Seconds(unfixed));
    }
  }
  if (static_cast<int>(nis_.size()) >= params_.nis_window && map_fix_nis_mean() > params_.nis_mean_bound) {
    std::snprintf(text, sizeof text, "map fixes inconsistent (mean NIS %.1f > %.1f)", map_fix_nis_mean(),
                  params_.nis_mean_bound);
    Add(&degraded, text);
  }
  if (imu_stuck_.stuck()) Add(&degraded, "IMU stuck");
  if (baro_stuck_.stuck()) Add(&degraded, "barometer stuck");
  if (mag_stuck_.stuck()) Add(&degraded, "magnetometer stuck");

  msgs::NavHealth now;
  if (!lost.empty()) {
    now.state = msgs::NavHealthState::kLost;
    now.reason = degraded.empty() ? lost : lost + "; " + degraded;
  } else if (!degraded.empty()) {
    now.state = msgs::NavHealthState::kDegraded;
    now.reason = degraded;
  }
  // A change of state is news; within a state, the reason's numbers tick on quietly.
  const bool changed = now.state != status_.state;
  status_ = std::move(now);
  return changed;
}

}  // namespace boomerang::nav
