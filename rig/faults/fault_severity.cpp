#include "rig/faults/fault_severity.h"

namespace boomerang::rig {

namespace {
// Full scale of the additive types, by component: {noise sigma, bias, drift per second,
// scale error, delay s}. Chosen as the size at which each fault is plainly a failure of
// a MEMS part of the Phantom class (docs/faults.md gives the reasoning per row).
struct AdditiveScale {
  double sigma, bias, drift_rate, scale_error, delay_s;
};
AdditiveScale ScaleOf(FaultComponent c) {
  switch (c) {
    case FaultComponent::kGyro:
      return {0.5, 0.2, 0.005, 0.5, 0.05};  // rad/s
    case FaultComponent::kAccel:
      return {5.0, 2.0, 0.05, 0.5, 0.05};  // m/s^2
    case FaultComponent::kMag:
      return {20e-6, 50e-6, 1e-6, 0.5, 1.0};  // T (Earth's field is about 50 uT)
    case FaultComponent::kBaro:
      return {100.0, 200.0, 2.0, 0.005, 2.0};  // Pa (12 Pa a metre near the ground)
    case FaultComponent::kGps:
      return {20.0, 50.0, 1.0, 0.0, 2.0};  // m (position)
    case FaultComponent::kRc:
      return {0.0, 0.0, 0.0, 0.0, 1.0};
    case FaultComponent::kCamera:
      return {64.0, 0.0, 0.0, 0.0, 0.5};  // DN of 255
    case FaultComponent::kLink:
      return {0.0, 0.0, 0.0, 0.0, 0.5};
    case FaultComponent::kMotor:
      break;
  }
  return {0.0, 0.0, 0.0, 0.0, 0.0};
}
constexpr double kFogFullScalePx = 10.0;
constexpr double kOverexposedFullScale = 7.0;
}  // namespace

double FullScale(FaultComponent component, FaultType type) {
  const AdditiveScale s = ScaleOf(component);
  switch (type) {
    case FaultType::kNoise:
      return s.sigma;
    case FaultType::kBias:
      return s.bias;
    case FaultType::kDrift:
      return s.drift_rate;
    case FaultType::kScale:
      return s.scale_error;
    case FaultType::kDelay:
      return s.delay_s;
    case FaultType::kIntermittent:
      return 1.0;
    case FaultType::kDark:
      return 1.0;
    case FaultType::kOverexposed:
      return kOverexposedFullScale;
    case FaultType::kFog:
      return kFogFullScalePx;
    case FaultType::kThrustLoss:
      return 1.0;
    case FaultType::kOff:
    case FaultType::kStuck:
    case FaultType::kFrozen:
      break;
  }
  return 0.0;
}

double Noticeable(FaultComponent c) {
  switch (c) {
    case FaultComponent::kGyro:
      return 0.01;  // rad/s (noise 0.003 a sample)
    case FaultComponent::kAccel:
      return 0.2;  // m/s^2 (0.09)
    case FaultComponent::kMag:
      return 2e-6;  // T (0.5 uT)
    case FaultComponent::kBaro:
      return 12.0;  // Pa: a metre (3 Pa)
    case FaultComponent::kGps:
      return 1.0;  // m (0.3 m)
    case FaultComponent::kRc:
    case FaultComponent::kCamera:
    case FaultComponent::kMotor:
    case FaultComponent::kLink:
      break;
  }
  return 0.0;
}

double FaultSize(const FaultParams& f) {
  const double scaled = f.severity * FullScale(f.component, f.type);
  auto own = [&](const std::optional<double>& key, double fallback) { return key ? *key : fallback; };
  switch (f.type) {
    case FaultType::kNoise:
      return own(f.sigma, scaled);
    case FaultType::kBias:
      return own(f.bias, scaled);
    case FaultType::kDrift:
      return own(f.drift_rate, scaled);
    case FaultType::kScale:
      return own(f.scale_error, scaled);
    case FaultType::kDelay:
      return own(f.delay_s, scaled);
    case FaultType::kIntermittent:
      return own(f.dropout_probability, scaled);
    case FaultType::kDark:
      return own(f.gain, 1.0 - scaled);
    case FaultType::kOverexposed:
      return own(f.gain, 1.0 + scaled);
    case FaultType::kFog:
      return own(f.blur_sigma_px, scaled);
    case FaultType::kThrustLoss:
      return own(f.thrust_loss, scaled);
    case FaultType::kOff:
    case FaultType::kStuck:
    case FaultType::kFrozen:
      break;
  }
  return 1.0;
}

}  // namespace boomerang::rig
