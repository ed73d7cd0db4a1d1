#pragma once
// The International Standard Atmosphere's constants (ISO 2533, U.S. Standard Atmosphere
// 1976), one set for the physics' barometer (physics/sensors/isa.h) and the nav's height
// from pressure (nav/estimation/isa.h): the two models agree because they read the same
// numbers, not two copies that are meant to match.
namespace boomerang::isa {

inline constexpr double kSeaLevelPressurePa = 101325.0;  // p0
inline constexpr double kSeaLevelTemperatureK = 288.15;  // T0
inline constexpr double kLapseRateKPerM = 0.0065;        // L, troposphere
inline constexpr double kGravityMps2 = 9.80665;          // g0
inline constexpr double kMolarMassKgPerMol = 0.0289644;  // M, dry air
// R*, J/(mol K): the 1976 standard's value, with which its tables were computed (CODATA's
// 8.3144598 would move a 1000 m pressure by 0.8 Pa, off the tables).
inline constexpr double kGasConstantJPerMolK = 8.31432;
inline constexpr double kTropopauseM = 11000.0;     // geopotential m
inline constexpr double kEarthRadiusM = 6356766.0;  // r0 of the geopotential conversion
// The troposphere's barometric exponent g0 M / (R* L), about 5.255876.
inline constexpr double kTroposphereExponent =
    kGravityMps2 * kMolarMassKgPerMol / (kGasConstantJPerMolK * kLapseRateKPerM);

}  // namespace boomerang::isa
