#pragma once
// The world the airframe flies in: gravity, air density, the ground, steady wind and
// low-altitude turbulence.
#include <Eigen/Core>

#include "physics/dryden_turbulence.h"
#include "rig/base/params.h"

namespace boomerang::physics {

// How the steady wind changes with height above the ground (docs/airframe.md, "Wind"):
// the same at every height, the neutral atmospheric surface layer's log law
// V(h) = V_ref ln(h / z0) / ln(h_ref / z0), or the engineering power law
// V(h) = V_ref (h / h_ref)^alpha. Below the roughness length the log law's wind is zero.
enum class WindProfile { kUniform, kLog, kPower };
inline const EnumNames<WindProfile> kWindProfileNames = {
    {"uniform", WindProfile::kUniform}, {"log", WindProfile::kLog}, {"power", WindProfile::kPower}};

// Steady wind. Meteorological convention: direction_from_deg is the compass bearing the
// wind blows FROM (0 = from the north, so the air moves south; 90 = from the east).
// World frame ENU. speed_mps is the wind at reference_height_m (at every height when
// the profile is uniform, the default).
struct WindParams {
  double speed_mps = 0.0;           // m/s, [0, 40]
  double direction_from_deg = 0.0;  // deg, bearing clockwise from north, [0, 360)
  WindProfile profile = WindProfile::kUniform;
  double reference_height_m = 10.0;  // m above the ground, where speed_mps holds (10 m: WMO's anemometer height)
  // Log law: the surface's roughness length z0, m (0.03 open grass and parking lots,
  // 0.1 low crops, 0.5-1 suburbs; WMO/Davenport classes).
  double roughness_m = 0.03;
  // Power law: the exponent alpha (1/7 = 0.143 over open, neutral ground).
  double exponent = 0.143;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("speed_mps", speed_mps, "m/s", Range::Between(0, 40));
    a->Visit("direction_from_deg", direction_from_deg, "deg", Range::Between(0, 360));
    a->Enum("profile", profile, kWindProfileNames);
    a->Visit("reference_height_m", reference_height_m, "m", Range::Between(0.1, 1000));
    a->Visit("roughness_m", roughness_m, "m", Range::Between(1e-4, 5));
    a->Visit("exponent", exponent, "", Range::Between(0, 1));
    a->Check(reference_height_m > roughness_m, "reference_height_m", "must be above roughness_m");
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
// Air velocity of the steady wind in ENU, m/s, at reference_height_m.
Eigen::Vector3d SteadyWind_W(const WindParams& wind);
// The profile's factor at a height above the ground: the wind there is the reference
// wind times this (1 everywhere for the uniform profile; 0 on and below the ground).
double WindProfileFactor(const WindParams& wind, double height_m);

}  // namespace boomerang::physics
