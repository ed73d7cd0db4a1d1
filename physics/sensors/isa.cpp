#include "physics/sensors/isa.h"

#include <cmath>

namespace boomerang::physics {

namespace {
using namespace isa;
constexpr double kExponent = kTroposphereExponent;
constexpr double kTropopauseTemperatureK = kSeaLevelTemperatureK - kLapseRateKPerM * kTropopauseM;
// g0·M/(R·T11): the inverse scale height of the isothermal layer, 1/m.
constexpr double kStratosphereRate =
    kGravityMps2 * kMolarMassKgPerMol / (kGasConstantJPerMolK * kTropopauseTemperatureK);

double TroposphereRatio(double h_m) { return std::pow(1.0 - kLapseRateKPerM * h_m / kSeaLevelTemperatureK, kExponent); }
}  // namespace

double GeopotentialFromGeometric(double z_m) { return kEarthRadiusM * z_m / (kEarthRadiusM + z_m); }

double GeometricFromGeopotential(double h_m) { return kEarthRadiusM * h_m / (kEarthRadiusM - h_m); }

double IsaPressureAtGeopotential(double h_m) {
  if (h_m <= kTropopauseM) return kSeaLevelPressurePa * TroposphereRatio(h_m);
  const double p11 = kSeaLevelPressurePa * TroposphereRatio(kTropopauseM);
  return p11 * std::exp(-kStratosphereRate * (h_m - kTropopauseM));
}

double IsaGeopotentialFromPressure(double p_pa) {
  const double p11 = kSeaLevelPressurePa * TroposphereRatio(kTropopauseM);
  if (p_pa >= p11) {
    return kSeaLevelTemperatureK / kLapseRateKPerM * (1.0 - std::pow(p_pa / kSeaLevelPressurePa, 1.0 / kExponent));
  }
  return kTropopauseM - std::log(p_pa / p11) / kStratosphereRate;
}

double IsaPressure(double altitude_m) { return IsaPressureAtGeopotential(GeopotentialFromGeometric(altitude_m)); }

double IsaAltitude(double p_pa) { return GeometricFromGeopotential(IsaGeopotentialFromPressure(p_pa)); }

}  // namespace boomerang::physics
