#pragma once
// The estimator's initialisation and routing, and its filter's params (nav/estimation/estimator.h).
#include "nav/estimation/eskf_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct EstimatorParams {
  EskfParams eskf;
  double init_duration_s = 1.0;          // s: at-rest IMU window averaged for initialisation
  double init_max_accel_std_mps2 = 1.0;  // restart the window if the specific force scatters more
                                         // (the vehicle was moved); 0 = no check
  double init_mag_timeout_s = 2.0;       // s: after the window plus this long without a mag sample,
                                         // initialise without heading (yaw 0, sigma pi)
  int baro_reference_samples = 20;       // samples averaged into the take-off pressure reference
  double initial_height_m = 0.0;         // m: body-origin height above the ground at rest; z at take-off
  bool use_gps = true;
  bool use_mag = true;
  bool use_baro = true;
  bool gps_height_relative_to_takeoff = true;  // GPS z fused as height above take-off (offset from the
                                               // mean at-rest GPS z, or the first fix's innovation)
  double zupt_sigma_mps = 0.02;                // zero-velocity update noise while SetStationary(true)
  double zupt_period_s = 0.05;                 // s: spacing of those updates

  // The YAML's `estimator:` mapping holds these and the filter's keys side by side.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("init_duration_s", init_duration_s, "s", Range::Between(1e-3, 60));
    a->Visit("init_max_accel_std_mps2", init_max_accel_std_mps2, "m/s^2", Range::NonNegative());
    a->Visit("init_mag_timeout_s", init_mag_timeout_s, "s", Range::NonNegative());
    a->Visit("baro_reference_samples", baro_reference_samples, "", Range::AtLeast(1));
    a->Visit("initial_height_m", initial_height_m, "m", Range::Between(0, 10));
    a->Visit("use_gps", use_gps);
    a->Visit("use_mag", use_mag);
    a->Visit("use_baro", use_baro);
    a->Visit("gps_height_relative_to_takeoff", gps_height_relative_to_takeoff);
    a->Visit("zupt_sigma_mps", zupt_sigma_mps, "m/s", Range::Positive());
    a->Visit("zupt_period_s", zupt_period_s, "s", Range::Positive());
    a->Inline(eskf);
  }
};

}  // namespace boomerang::nav
