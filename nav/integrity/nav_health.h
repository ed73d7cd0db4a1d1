#pragma once
// The nav's watch on its own health (issue 18's integrity monitor; docs/failsafes.md):
// from what the nav itself knows, never the truth, a status of healthy / degraded /
// lost with the reasons, for the mission's failsafes and for whoever records the flight.
//   lost      the horizontal estimate has no support: the filter's own sigma is past
//             lost_sigma_m, or nothing has aided it (no position, no odometry) for
//             lost_after_s in flight;
//   degraded  it still steers, with less to go on: sigma past degraded_sigma_m, no
//             position fix for degraded_after_s in flight, map fixes inconsistent with
//             the filter (their mean NIS past its bound), or a sensor stuck;
//   healthy   otherwise.
#include <cstdint>
#include <string>
#include <vector>

#include "nav/integrity/nav_health_params.h"
#include "nav/integrity/stuck_detector.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

// What the monitor reads each step: the filter's state and running totals.
struct NavHealthInputs {
  msgs::TimeNs t = 0;
  bool flying = false;              // armed and off the ground (the mission says)
  bool gps_trusted = false;         // a GPS fix the nav believes, now
  double horizontal_sigma_m = 0.0;  // the filter's 1-sigma, larger axis
  std::int64_t position_fixes = 0;  // horizontal positions fused so far: GPS, map fixes, resets
  std::int64_t velocity_fixes = 0;  // odometry velocities fused so far
};

class NavHealthMonitor {
 public:
  explicit NavHealthMonitor(const NavHealthParams& params);

  // The sensors as the nav receives them (stuck detection).
  void OnImu(const msgs::ImuSample& imu);
  void OnBaro(const msgs::BaroSample& baro);
  void OnMag(const msgs::MagSample& mag);
  // Each map fix offered to the filter: its NIS (2 dof), refused ones included.
  void OnMapFixNis(double nis);

  // Judges the status; true when it changed (status().reason then says why; it is the
  // reason as of the change).
  bool Update(const NavHealthInputs& in);
  const msgs::NavHealth& status() const { return status_; }
  // The mean NIS of the window's map fixes (0 before any).
  double map_fix_nis_mean() const;

 private:
  // Which checks fail this step (a bit each); the reason text is only written when the
  // state changes, so a steady state allocates nothing.
  enum Check : unsigned {
    kSigmaLost = 1u << 0,
    kSigmaDegraded = 1u << 1,
    kUnaided = 1u << 2,
    kUnfixed = 1u << 3,
    kNisInconsistent = 1u << 4,
    kImuStuck = 1u << 5,
    kBaroStuck = 1u << 6,
    kMagStuck = 1u << 7,
  };
  std::string Reason(unsigned failed, const NavHealthInputs& in) const;

  NavHealthParams params_;
  msgs::NavHealth status_;
  StuckDetector<6> imu_stuck_;
  StuckDetector<1> baro_stuck_;
  StuckDetector<3> mag_stuck_;
  bool flying_ = false;
  std::vector<double> nis_;  // a ring of the last nis_window values
  std::size_t nis_next_ = 0, nis_count_ = 0;
  double nis_sum_ = 0.0;
  std::int64_t position_fixes_ = -1, velocity_fixes_ = -1;
  msgs::TimeNs last_position_t_ = -1, last_aid_t_ = -1;
};

}  // namespace boomerang::nav
