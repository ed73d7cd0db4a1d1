#pragma once
// The world the airframe flies in: gravity, air density, the ground, steady wind and
// low-altitude turbulence.
#include <Eigen/Core>

#include "physics/dryden_turbulence.h"
#include "rig/base/params.h"

namespace boomerang::physics {

// Steady wind, the same at every height. Meteorological convention: direction_from_deg
// is the compass bearing the wind blows FROM (0 = from the north, so the air moves
// south; 90 = from the east). World frame ENU.
struct WindParams {
  double speed_mps = 0.0;           // m/s, [0, 40]
  double direction_from_deg = 0.0;  // deg, bearing clockwise from north, [0, 360)

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("speed_mps", speed_mps, "m/s", Range::Between(0, 40));
    a->Visit("direction_from_deg", direction_from_deg, "deg", Range::Between(0, 360));
  }
};

struct EnvironmentParams {
  double gravity_mps2 = 9.80665;     // m/s^2, standard gravity; > 0
  double air_density_kgpm3 = 1.225;  // kg/m^3, used unless isa_density; > 0
  // Take the density from the ISA troposphere at ground_altitude_m instead. The density
  // is held at the ground value for the whole flight (it falls ~1 % per 100 m).
  bool isa_density = false;
  double ground_altitude_m = 0.0;  // m above mean sea level of the ground plane, [-400, 11000]
  double ground_friction = 1.0;    // friction coefficient of the ground, [0, 10]
  WindParams wind;
  TurbulenceParams turbulence;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("gravity_mps2", gravity_mps2, "m/s^2", Range::Positive());
    a->Visit("air_density_kgpm3", air_density_kgpm3, "kg/m^3", Range::Positive());
    a->Visit("isa_density", isa_density);
    a->Visit("ground_altitude_m", ground_altitude_m, "m", Range::Between(-400, 11000));
    a->Visit("ground_friction", ground_friction, "", Range::Between(0, 10));
    a->Section("wind", wind);
    a->Section("turbulence", turbulence);
  }
};

// ISA (1976) troposphere density at a geopotential altitude, kg/m^3 (1.225 at 0 m).
double IsaDensity(double altitude_m);
// The density the world uses.
double AirDensity(const EnvironmentParams& env);
// Air velocity of the steady wind in ENU, m/s.
Eigen::Vector3d SteadyWind_W(const WindParams& wind);

}  // namespace boomerang::physics
