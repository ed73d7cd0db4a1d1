#include "physics/environment.h"

#include <cmath>

namespace boomerang::physics {

namespace {
constexpr double kDegToRad = 0.017453292519943295769;
// ISA sea-level values and the troposphere lapse rate.
constexpr double kSeaLevelPressurePa = 101325.0;
constexpr double kSeaLevelTemperatureK = 288.15;
constexpr double kLapseRateKpm = 0.0065;
constexpr double kGasConstantJpkgK = 287.05287;
constexpr double kStandardGravity = 9.80665;
}  // namespace

double IsaDensity(double altitude_m) {
  const double t = kSeaLevelTemperatureK - kLapseRateKpm * altitude_m;
  const double exponent = kStandardGravity / (kGasConstantJpkgK * kLapseRateKpm);
  const double p = kSeaLevelPressurePa * std::pow(t / kSeaLevelTemperatureK, exponent);
  return p / (kGasConstantJpkgK * t);
}

double AirDensity(const EnvironmentParams& env) {
  return env.isa_density ? IsaDensity(env.ground_altitude_m) : env.air_density_kgpm3;
}

Eigen::Vector3d SteadyWind_W(const WindParams& wind) {
  // A bearing b points along (sin b, cos b) in ENU; the air moves away from where it comes from.
  const double b = wind.direction_from_deg * kDegToRad;
  return Eigen::Vector3d(-wind.speed_mps * std::sin(b), -wind.speed_mps * std::cos(b), 0.0);
}

double WindProfileFactor(const WindParams& wind, double height_m) {
  switch (wind.profile) {
    case WindProfile::kUniform:
      return 1.0;
    case WindProfile::kLog:
      if (height_m <= wind.roughness_m) return 0.0;
      return std::log(height_m / wind.roughness_m) / std::log(wind.reference_height_m / wind.roughness_m);
    case WindProfile::kPower:
      if (height_m <= 0.0) return 0.0;
      return std::pow(height_m / wind.reference_height_m, wind.exponent);
  }
  return 1.0;
}

}  // namespace boomerang::physics
