#pragma once
// International Standard Atmosphere (ISO 2533 / U.S. Standard Atmosphere 1976), the
// troposphere and the isothermal layer above it: pressure from altitude and back. The
// constants are the bottom layer's (rig/base/isa_constants.h), which the nav's simpler
// model (nav/estimation/isa.h) reads too.
#include "rig/base/isa_constants.h"

namespace boomerang::physics {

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
