#pragma once
// Static-pressure barometer: ISA pressure at the vehicle's altitude above mean sea level,
// plus a constant offset, a slow random-walk drift and white noise, reported as whole
// pascals (UInt32, as /drone/barometer in the paper's Table 3).
#include "physics/truth.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/params.h"
#include "rig/base/rng.h"

namespace boomerang::physics {

// Defaults: a TE MS5611 at its highest oversampling (OSR 4096: 0.012 mbar RMS resolution,
// 9 ms per conversion, so 50 Hz with the temperature conversion between).
struct BarometerParams {
  // Sample rate, Hz. (0, physics rate]; must divide the physics rate.
  double rate_hz = 50.0;
  // Altitude above mean sea level of the scenario origin (world z = 0), m. [-500, 9000].
  // Eugene, Oregon is about 130 m.
  double ground_altitude_m = 0.0;
  // White noise, 1-sigma per sample, Pa. >= 0. MS5611 at OSR 4096: 1.2 Pa. The output is then
  // rounded to whole Pa, which adds 1/12 Pa^2 of variance.
  double noise_sigma_pa = 1.2;
  // Drift as a bias random walk, Pa/√s. >= 0. Not a datasheet figure (the MS5611's long-term
  // stability is -1 mbar/year): it stands for weather and thermal drift, 0.2 Pa/√s ≈ 5 Pa
  // (0.4 m) in 10 min.
  double bias_rw_density = 0.2;
  // Constant pressure offset, Pa (any finite value): the part's absolute error (MS5611
  // ±150 Pa at 25 °C) or a non-standard sea-level pressure. 0: an ISA day, a perfect part.
  double offset_pa = 0.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
    a->Derived("ground_altitude_m", ground_altitude_m, "m", Range::Between(-400, 11000),
               "environment.ground_altitude_m");
    a->Visit("noise_sigma_pa", noise_sigma_pa, "Pa", Range::NonNegative());
    a->Visit("bias_rw_density", bias_rw_density, "Pa/sqrt(s)", Range::NonNegative());
    a->Visit("offset_pa", offset_pa, "Pa", Range::Between(-1e5, 1e5));
  }
};

class Barometer {
 public:
  // Throws std::invalid_argument for a field out of range.
  Barometer(const BarometerParams& params, Rng rng);

  // One sample at altitude ground_altitude_m + truth.p_WB.z(); call once per 1/rate_hz.
  // Reads two normals per sample: the drift step, then the white noise.
  msgs::BaroSample Sample(const Truth& truth);

  // The pressure error in the last sample before noise and rounding (offset + drift), Pa.
  double bias_pa() const { return params_.offset_pa + drift_pa_; }
  const BarometerParams& params() const { return params_; }

 private:
  BarometerParams params_;
  Rng rng_;
  double drift_step_pa_ = 0.0;  // per-sample random-walk sigma
  double drift_pa_ = 0.0;
};

}  // namespace boomerang::physics
