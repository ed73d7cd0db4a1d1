#pragma once
// GNSS receiver: position in the local ENU frame with white plus exponentially correlated
// (Gauss-Markov) error, velocity with white error, and no fix while jammed and for
// reacquisition_s after the jamming ends.
#include <Eigen/Core>
#include <array>

#include "physics/sensors/gauss_markov.h"
#include "physics/truth.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/time.h"
#include "rig/base/params.h"
#include "rig/base/rng.h"

namespace boomerang::physics {

// Defaults: a u-blox NEO-M8N (2.5 m CEP horizontal, 0.05 m/s velocity, 1 s reacquisition,
// up to 10 Hz). 2.5 m CEP is a per-axis sigma of 2.5/1.1774 = 2.12 m, split here into
// 2.0 m correlated and 0.7 m white; the vertical error is taken 1.5 times the horizontal.
// The 600 s correlation time: the dominant GNSS errors (ionospheric delay, orbit and
// clock errors) decorrelate over tens of minutes, so a receiver at rest wanders well
// under a metre in 30 s while spreading over its 2.5 m CEP in hours. (PX4's SITL model
// uses 60 s, which makes a 30 s hover wander ~1.8 m RMS: more than real M8N logs show.)
struct GpsParams {
  // Fix rate, Hz. (0, physics rate]; must divide the physics rate.
  double rate_hz = 10.0;
  // Delay from measurement to delivery, s. [0, 1]. The sensor only reports it (latency_ns());
  // the rig's bus delays the message. Stamps stay at the measurement time.
  double latency_s = 0.05;
  // Horizontal error per axis (east, north), white part, 1-sigma m. >= 0.
  double horizontal_white_sigma_m = 0.7;
  // Horizontal error per axis, Gauss-Markov part, stationary 1-sigma m. >= 0.
  double horizontal_gm_sigma_m = 2.0;
  // Vertical error, white part, 1-sigma m. >= 0.
  double vertical_white_sigma_m = 1.0;
  // Vertical error, Gauss-Markov part, stationary 1-sigma m. >= 0.
  double vertical_gm_sigma_m = 3.0;
  // Correlation time of the Gauss-Markov parts, s. > 0.
  double gm_time_constant_s = 600.0;
  // Velocity error per axis (east, north, up), white, 1-sigma m/s. >= 0.
  double velocity_sigma_mps = 0.05;
  // Time after the jamming ends before the fix returns, s. >= 0. The M8's reacquisition is
  // 1 s; doubled for the receiver to re-track after a jammer, not just a brief blockage.
  double reacquisition_s = 2.0;
  // Satellites reported with a fix. [0, 255].
  int satellites = 12;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
    a->Visit("latency_s", latency_s, "s", Range::Between(0, 1));
    a->Visit("horizontal_white_sigma_m", horizontal_white_sigma_m, "m", Range::NonNegative());
    a->Visit("horizontal_gm_sigma_m", horizontal_gm_sigma_m, "m", Range::NonNegative());
    a->Visit("vertical_white_sigma_m", vertical_white_sigma_m, "m", Range::NonNegative());
    a->Visit("vertical_gm_sigma_m", vertical_gm_sigma_m, "m", Range::NonNegative());
    a->Visit("gm_time_constant_s", gm_time_constant_s, "s", Range::Positive());
    a->Visit("velocity_sigma_mps", velocity_sigma_mps, "m/s", Range::NonNegative());
    a->Visit("reacquisition_s", reacquisition_s, "s", Range::NonNegative());
    a->Visit("satellites", satellites, "", Range::Between(0, 255));
  }
};

class Gps {
 public:
  // Throws std::invalid_argument for a field out of range. Draws the initial correlated
  // error (east, north, up) from its stationary distribution.
  Gps(const GpsParams& params, Rng rng);

  // One fix; call once per 1/rate_hz with whether the jammer covers the receiver now.
  // Reads nine normals per call whatever the jamming (correlated steps e, n, u; white
  // e, n, u; velocity e, n, u), so jamming never shifts the noise that follows. With no
  // fix, position, velocity, accuracies and satellites are zero.
  msgs::GpsFix Sample(const Truth& truth, bool jammed);

  msgs::TimeNs latency_ns() const { return latency_ns_; }
  // The correlated position error now, m (east, north, up): for metrics.
  Eigen::Vector3d correlated_error() const;
  // 1-sigma per axis of the whole position error that a fix reports.
  double horizontal_sigma_m() const { return horizontal_sigma_m_; }
  double vertical_sigma_m() const { return vertical_sigma_m_; }
  const GpsParams& params() const { return params_; }

 private:
  GpsParams params_;
  Rng rng_;
  std::array<GaussMarkov, 3> gm_{};
  msgs::TimeNs latency_ns_ = 0;
  msgs::TimeNs reacquisition_ns_ = 0;
  double horizontal_sigma_m_ = 0.0;
  double vertical_sigma_m_ = 0.0;
  bool lost_ = false;           // jammed at some sample and not yet reacquired
  bool clear_started_ = false;  // while lost_: a clear sample has been seen since the last jammed one
  msgs::TimeNs clear_since_ = 0;
};

}  // namespace boomerang::physics
