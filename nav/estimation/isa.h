#pragma once
// International Standard Atmosphere, troposphere (0..11 km), as the nav turns barometer
// pressure into height. It cannot link physics/, so it has a model of its own (no
// geopotential conversion: it uses height differences from the take-off reference, which
// that scales by under 0.01 % below 300 m); the constants are the one set in
// rig/base/isa_constants.h that the physics' barometer reads too.
#include "rig/base/isa_constants.h"

namespace boomerang::nav::isa {

// The constants are the bottom layer's, the physics' barometer's too.
using boomerang::isa::kLapseRateKPerM;
using boomerang::isa::kSeaLevelPressurePa;
using boomerang::isa::kSeaLevelTemperatureK;
inline constexpr double kExponent = boomerang::isa::kTroposphereExponent;

// Static pressure (Pa) at a geopotential altitude above mean sea level (m).
double PressureFromAltitude(double altitude_m);
// Inverse of PressureFromAltitude: altitude above mean sea level (m) of a pressure (Pa > 0).
double AltitudeFromPressure(double pressure_pa);

}  // namespace boomerang::nav::isa
