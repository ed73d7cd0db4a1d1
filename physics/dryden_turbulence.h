#pragma once
// Low-altitude Dryden turbulence (MIL-F-8785C, below 1000 ft) as three first-order
// Gauss-Markov processes, one per gust component, each discretised exactly:
//   z[k+1] = phi z[k] + sqrt(1 - phi^2) n[k],  phi = exp(-V dt / L),  n ~ N(0, 1)
//   gust = sigma * z
// so each component is stationary with standard deviation sigma and autocorrelation
// exp(-V tau / L) for any dt. For u this is exactly the Dryden form; the Dryden v and w
// spectra are second order, and the first-order process keeps their sigma and scale
// length L but not their high-frequency roll-off. V is the speed at which the frozen
// field moves past the vehicle (Taylor's hypothesis): the airspeed against the mean wind.
#include <Eigen/Core>

#include "rig/base/params.h"
#include "rig/base/rng.h"

namespace boomerang::physics {

struct TurbulenceParams {
  bool enabled = false;
  // m/s, wind speed at 20 ft (6.1 m) that sets the intensity: sigma_w = 0.1 w20. Light
  // turbulence is w20 = 15 knots (7.7 m/s), moderate 30 knots, severe 45 knots. [0, 40]
  double w20_mps = 0.0;
  // m/s, floor on V: when hovering in still air the field would otherwise freeze. > 0
  double min_airspeed_mps = 1.0;
  // s, how often the height- and airspeed-dependent coefficients are recomputed (they
  // cost a few exp/pow; the filter itself runs every step). >= 0 (0 = every step)
  double refresh_period_s = 0.01;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("enabled", enabled);
    a->Visit("w20_mps", w20_mps, "m/s", Range::Between(0, 40));
    a->Visit("min_airspeed_mps", min_airspeed_mps, "m/s", Range::Positive());
    a->Visit("refresh_period_s", refresh_period_s, "s", Range::NonNegative());
  }
};

// Intensities (m/s) and scale lengths (m) of the three components.
struct DrydenScales {
  double sigma_u_mps = 0.0;
  double sigma_v_mps = 0.0;
  double sigma_w_mps = 0.0;
  double length_u_m = 0.0;
  double length_v_m = 0.0;
  double length_w_m = 0.0;
};

// MIL-F-8785C low altitude, h in feet clamped to [10, 1000]:
//   sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4,
//   L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2.
DrydenScales LowAltitudeDrydenScales(double height_m, double w20_mps);

class DrydenTurbulence {
 public:
  // wind_from_deg orients the gust axes: u along the mean wind (downwind), v horizontal
  // and 90 degrees to the left of u, w up. The state starts drawn from its stationary law.
  DrydenTurbulence(const TurbulenceParams& params, double dt_s, double wind_from_deg, Rng rng);

  // Advances one step and returns the gust air velocity in the world frame (ENU), m/s.
  // height_m: above the ground; airspeed_mps: the vehicle's speed against the mean wind.
  // Both are read only on the steps where refresh_due(), so a caller may skip working
  // them out on the others.
  const Eigen::Vector3d& Step(double height_m, double airspeed_mps);
  // True when the next Step recomputes the height- and airspeed-dependent coefficients.
  bool refresh_due() const { return ticks_to_refresh_ == 0; }

  const Eigen::Vector3d& gust_W() const { return gust_W_; }
  const Eigen::Vector3d& gust_uvw() const { return gust_uvw_; }  // (u, v, w), m/s
  const DrydenScales& scales() const { return scales_; }

 private:
  void Refresh(double height_m, double airspeed_mps);

  TurbulenceParams params_;
  double dt_s_;
  Eigen::Vector3d downwind_W_;  // unit vectors of the gust axes in ENU
  Eigen::Vector3d left_W_;
  Rng rng_;
  int refresh_ticks_;
  int ticks_to_refresh_ = 0;
  DrydenScales scales_;
  Eigen::Vector3d sigma_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d phi_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d drive_ = Eigen::Vector3d::Zero();  // sqrt(1 - phi^2)
  Eigen::Vector3d z_ = Eigen::Vector3d::Zero();      // unit-variance state
  Eigen::Vector3d gust_uvw_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d gust_W_ = Eigen::Vector3d::Zero();
};

}  // namespace boomerang::physics
