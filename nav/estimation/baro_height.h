#pragma once
// Height above the take-off point from static pressure. The reference is the mean
// pressure of the first N samples, taken while the vehicle sits on the ground, so that
// z = 0 at take-off whatever the weather's sea-level pressure or the field elevation.
#include <cstdint>

#include "rig/base/msgs/sensors.h"

namespace boomerang::nav {

class BaroHeight {
 public:
  // reference_samples: how many samples form the take-off reference, >= 1.
  explicit BaroHeight(int reference_samples = 20);

  // Feeds one sample. Until the reference is set it only accumulates; returns true when
  // height_m() is meaningful for this sample (the reference is set).
  bool AddSample(const msgs::BaroSample& sample);

  // Forgets the reference: the next N samples (on the ground!) form a new one.
  void ResetReference();
  // Sets the reference directly (e.g. a pressure handed over by a ground station).
  void SetReferencePressure(double pressure_pa);

  bool has_reference() const { return has_reference_; }
  double reference_pressure_pa() const { return reference_pressure_pa_; }
  // ISA altitude of the reference pressure, m above the standard sea level.
  double reference_altitude_m() const { return reference_altitude_m_; }
  // Height above the take-off point of the last sample (0 until the reference is set).
  double height_m() const { return height_m_; }
  // Height above the take-off point of any pressure (requires the reference).
  double HeightFromPressure(double pressure_pa) const;

 private:
  int reference_samples_;
  int collected_ = 0;
  std::uint64_t pressure_sum_pa_ = 0;  // integer sum: exact, order independent
  bool has_reference_ = false;
  double reference_pressure_pa_ = 0.0;
  double reference_altitude_m_ = 0.0;
  double height_m_ = 0.0;
};

}  // namespace boomerang::nav
