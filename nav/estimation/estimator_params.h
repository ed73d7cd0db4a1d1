#pragma once
// The estimator's initialisation and routing, and its filter's params (nav/estimation/estimator.h).
#include "nav/estimation/eskf_params.h"

namespace boomerang::nav {

struct EstimatorParams {
  EskfParams eskf;
  double init_duration_s = 1.0;           // (0, 60]: at-rest IMU window averaged for initialisation
  double init_max_accel_std_mps2 = 1.0;   // >= 0: restart the window if the specific force scatters more
                                          // (the vehicle was moved); 0 = no check
  double init_mag_timeout_s = 2.0;        // >= 0: after the window plus this long without a mag sample,
                                          // initialise without heading (yaw 0, sigma pi)
  int baro_reference_samples = 20;        // >= 1: samples averaged into the take-off pressure reference
  double initial_height_m = 0.0;          // [0, 10]: body-origin height above the ground at rest; z at take-off
  bool use_gps = true;
  bool use_mag = true;
  bool use_baro = true;
  bool gps_height_relative_to_takeoff = true;  // GPS z fused as height above take-off (offset from the
                                               // mean at-rest GPS z, or the first fix's innovation)
  double zupt_sigma_mps = 0.02;           // > 0: zero-velocity update noise while SetStationary(true)
  double zupt_period_s = 0.05;            // > 0: spacing of those updates
};

}  // namespace boomerang::nav
