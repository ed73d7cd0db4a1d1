#pragma once
// A first-order Gauss-Markov process (an Ornstein-Uhlenbeck process sampled at a fixed
// step): exponentially correlated noise, the usual model of slowly wandering GNSS errors.
#include "rig/base/rng.h"

namespace boomerang::physics {

class GaussMarkov {
 public:
  GaussMarkov() = default;
  // sigma: stationary 1-sigma (>= 0); tau_s: correlation time (> 0); dt_s: step (> 0).
  GaussMarkov(double sigma, double tau_s, double dt_s);

  // Draws the initial value from the stationary distribution (one normal), so the
  // process is stationary from the first sample, not just after a few tau.
  void Start(Rng& rng);
  // x <- phi·x + sigma·√(1 − phi²)·n with phi = exp(−dt/tau): one normal per step.
  double Step(Rng& rng);

  double value() const { return x_; }
  double phi() const { return phi_; }
  double sigma() const { return sigma_; }

 private:
  double sigma_ = 0.0;
  double phi_ = 0.0;
  double drive_sigma_ = 0.0;
  double x_ = 0.0;
};

}  // namespace boomerang::physics
