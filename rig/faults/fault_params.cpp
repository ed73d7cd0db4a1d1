#include "rig/faults/fault_params.h"

namespace boomerang::rig {

bool FaultTypeApplies(FaultComponent c, FaultType t) {
  using T = FaultType;
  switch (c) {
    case FaultComponent::kGyro:
    case FaultComponent::kAccel:
    case FaultComponent::kMag:
    case FaultComponent::kBaro:
      return t == T::kOff || t == T::kStuck || t == T::kNoise || t == T::kBias || t == T::kDrift || t == T::kScale ||
             t == T::kDelay || t == T::kIntermittent;
    case FaultComponent::kGps:
      return t == T::kOff || t == T::kStuck || t == T::kNoise || t == T::kBias || t == T::kDrift || t == T::kDelay ||
             t == T::kIntermittent;
    case FaultComponent::kRc:
    case FaultComponent::kLink:
      return t == T::kOff || t == T::kDelay || t == T::kIntermittent;
    case FaultComponent::kCamera:
      return t == T::kOff || t == T::kNoise || t == T::kDelay || t == T::kIntermittent || t == T::kFrozen ||
             t == T::kDark || t == T::kOverexposed || t == T::kFog;
    case FaultComponent::kMotor:
      return t == T::kOff || t == T::kThrustLoss;
  }
  return false;
}

std::string DefaultFaultName(FaultComponent component, FaultType type, int motor) {
  std::string name = NameOf(kFaultComponentNames, component);
  if (component == FaultComponent::kMotor) name += std::to_string(motor);
  return name + "." + NameOf(kFaultTypeNames, type);
}

}  // namespace boomerang::rig
