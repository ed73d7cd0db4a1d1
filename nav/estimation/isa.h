#pragma once
// International Standard Atmosphere, troposphere (0..11 km). The nav keeps its own copy
// because it must not link physics: the two agree by using the same exact constants.
namespace boomerang::nav::isa {

inline constexpr double kSeaLevelPressurePa = 101325.0;
inline constexpr double kSeaLevelTemperatureK = 288.15;
inline constexpr double kLapseRateKPerM = 0.0065;          // L
inline constexpr double kStandardGravityMps2 = 9.80665;    // g0
inline constexpr double kMolarMassKgPerMol = 0.0289644;    // M, dry air
inline constexpr double kGasConstantJPerMolK = 8.3144598;  // R, universal
// The barometric exponent g0 M / (R L), about 5.2559.
inline constexpr double kExponent =
    kStandardGravityMps2 * kMolarMassKgPerMol / (kGasConstantJPerMolK * kLapseRateKPerM);

// Static pressure (Pa) at a geopotential altitude above mean sea level (m).
double PressureFromAltitude(double altitude_m);
// Inverse of PressureFromAltitude: altitude above mean sea level (m) of a pressure (Pa > 0).
double AltitudeFromPressure(double pressure_pa);

}  // namespace boomerang::nav::isa
