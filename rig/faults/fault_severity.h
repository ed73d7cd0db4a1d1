#pragma once
// What a fault's severity means (docs/faults.md): each type's size at severity 1, per
// component, in the component's unit; the size is severity times it, linear, so 0 is
// harmless and a trials run can vary one number for every fault. A fault's own key
// (sigma, bias, ...) replaces the product.
#include "rig/faults/fault_params.h"

namespace boomerang::rig {

// The full-scale figure (severity 1) of a type on a component, in the unit of the
// type's own key; 0 for a type that has no size (off, stuck, frozen).
double FullScale(FaultComponent component, FaultType type);

// The size this fault acts with: its own key if given, else severity x FullScale;
// dark's gain is 1 - severity, overexposed's 1 + severity x 7 (eight times the light
// at 1), intermittent's probability the severity itself, off's and stuck's 1.
double FaultSize(const FaultParams& fault);

// The smallest change of a component's reading that counts as the fault acting (about
// three times the sensor's noise a sample: a fault under it is latent, like a gyro's
// scale error while nothing turns), in the component's unit; 0: any change counts
// (the RC, the camera, a motor, the link).
double Noticeable(FaultComponent component);

}  // namespace boomerang::rig
