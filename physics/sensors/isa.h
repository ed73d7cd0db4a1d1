#pragma once
// International Standard Atmosphere (ISO 2533 / U.S. Standard Atmosphere 1976), the
// troposphere and the isothermal layer above it: pressure from altitude and back.
// nav/ cannot link physics/, so nav/estimation/isa.h keeps its own copy; the two should use
// the same constants (R* here is the 1976 standard's, which reproduces its tables).
namespace boomerang::physics {

inline constexpr double kIsaSeaLevelPressurePa = 101325.0;  // p0
inline constexpr double kIsaSeaLevelTemperatureK = 288.15;  // T0
inline constexpr double kIsaLapseRateKPerM = 0.0065;        // L, troposphere
inline constexpr double kIsaGravity = 9.80665;              // g0, m/s^2
inline constexpr double kIsaMolarMassKgPerMol = 0.0289644;  // M, dry air
inline constexpr double kIsaGasConstant = 8.31432;          // R*, J/(mol K), as the 1976 standard
inline constexpr double kIsaTropopauseM = 11000.0;          // geopotential m
inline constexpr double kIsaEarthRadiusM = 6356766.0;       // r0 of the geopotential conversion

// Geopotential altitude (what the ISA formulas take) from geometric altitude above mean
// sea level, and back: H = r0·z/(r0 + z). They differ by 0.16 m at 1 km.
double GeopotentialFromGeometric(double z_m);
double GeometricFromGeopotential(double h_m);

// Static pressure, Pa, at geopotential altitude h_m. Valid for -5 km <= h <= 20 km
// (troposphere below 11 km, isothermal at 216.65 K above). 1000 m gives 89 874.6 Pa.
double IsaPressureAtGeopotential(double h_m);
// The inverse: geopotential altitude, m, at pressure p_pa (> 0).
double IsaGeopotentialFromPressure(double p_pa);

// The same with geometric altitude above mean sea level (what a barometer flies at).
double IsaPressure(double altitude_m);
double IsaAltitude(double p_pa);

}  // namespace boomerang::physics
