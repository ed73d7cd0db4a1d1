#pragma once
// One injected fault (issue 18; docs/faults.md): PX4's `failure <component> <type>` as
// scenario data. A scenario's `faults:` is a list of these; each acts from start_s for
// duration_s on what one sensor (or motor, or the link) hands on, never on the truth.
//
// `severity` in [0, 1] sets the type's size from the full-scale figure of its component
// (rig/faults/fault_severity.h); a type's own key (sigma, bias, ...) overrides it.
#include <limits>
#include <optional>
#include <string>

#include "rig/base/params.h"

namespace boomerang::rig {

enum class FaultComponent { kGyro, kAccel, kMag, kBaro, kGps, kRc, kCamera, kMotor, kLink };
inline const EnumNames<FaultComponent> kFaultComponentNames = {
    {"gyro", FaultComponent::kGyro},     {"accel", FaultComponent::kAccel}, {"mag", FaultComponent::kMag},
    {"baro", FaultComponent::kBaro},     {"gps", FaultComponent::kGps},     {"rc", FaultComponent::kRc},
    {"camera", FaultComponent::kCamera}, {"motor", FaultComponent::kMotor}, {"link", FaultComponent::kLink}};

enum class FaultType {
  kOff,           // the sensor stops publishing (the motor stops; the link carries nothing)
  kStuck,         // the reading freezes at its last value (the camera: see kFrozen)
  kNoise,         // a burst of extra white noise, sigma
  kBias,          // a step of constant bias
  kDrift,         // a bias growing at drift_rate from the start
  kScale,         // the reading times (1 + scale_error)
  kDelay,         // every message handed on delay_s late (with its own old time stamp)
  kIntermittent,  // each message lost with dropout_probability
  kFrozen,        // the camera: the same frame again and again
  kDark,          // the camera: the image times gain (< 1)
  kOverexposed,   // the camera: the image times gain (> 1), clipped white
  kFog,           // the camera: a Gaussian blur of blur_sigma_px (lens fog)
  kThrustLoss,    // a motor: its thrust and drag torque times (1 - thrust_loss)
};
inline const EnumNames<FaultType> kFaultTypeNames = {{"off", FaultType::kOff},
                                                     {"stuck", FaultType::kStuck},
                                                     {"noise", FaultType::kNoise},
                                                     {"bias", FaultType::kBias},
                                                     {"drift", FaultType::kDrift},
                                                     {"scale", FaultType::kScale},
                                                     {"delay", FaultType::kDelay},
                                                     {"intermittent", FaultType::kIntermittent},
                                                     {"frozen", FaultType::kFrozen},
                                                     {"dark", FaultType::kDark},
                                                     {"overexposed", FaultType::kOverexposed},
                                                     {"fog", FaultType::kFog},
                                                     {"thrust_loss", FaultType::kThrustLoss}};

// Which axis of a three-axis sensor (gyro, accel, mag; for the GPS east, north, up) a
// bias, drift, scale or stuck fault takes; `all` takes the three.
enum class FaultAxis { kAll, kX, kY, kZ };
inline const EnumNames<FaultAxis> kFaultAxisNames = {
    {"all", FaultAxis::kAll}, {"x", FaultAxis::kX}, {"y", FaultAxis::kY}, {"z", FaultAxis::kZ}};

// Whether a component has a type (the table in docs/faults.md).
bool FaultTypeApplies(FaultComponent component, FaultType type);
// "gyro.bias", "motor2.thrust_loss": the default name of a fault in events.
std::string DefaultFaultName(FaultComponent component, FaultType type, int motor);

struct FaultParams {
  std::string name;  // in events.jsonl and the summary; default component.type
  FaultComponent component = FaultComponent::kGyro;
  FaultType type = FaultType::kOff;
  double start_s = 0.0;                                         // sim time it begins, s
  double duration_s = std::numeric_limits<double>::infinity();  // .inf (the default): never ends
  double severity = 1.0;                                        // 0 harmless ... 1 the full-scale figure
  int motor = 0;                                                // a motor fault's motor (airframe.h's order)
  FaultAxis axis = FaultAxis::kAll;
  // The type's own sizes, in the component's unit (docs/faults.md); unset: from severity.
  std::optional<double> sigma;                // noise: rad/s, m/s^2, T, Pa, m; the camera's DN
  std::optional<double> bias;                 // bias: rad/s, m/s^2, T, Pa, m
  std::optional<double> drift_rate;           // drift: the bias's growth per second
  std::optional<double> scale_error;          // scale: the factor is 1 + scale_error
  std::optional<double> delay_s;              // delay, s
  std::optional<double> dropout_probability;  // intermittent: per message
  std::optional<double> gain;                 // dark (< 1), overexposed (> 1)
  std::optional<double> blur_sigma_px;        // fog, px
  std::optional<double> thrust_loss;          // thrust_loss: fraction of the motor's thrust gone

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("name", name);
    a->Enum("component", component, kFaultComponentNames);
    a->Required("component", "a fault needs component: gyro, accel, mag, baro, gps, rc, camera, motor or link");
    a->Enum("type", type, kFaultTypeNames);
    a->Required("type",
                "a fault needs type: off, stuck, noise, bias, drift, scale, delay, intermittent, frozen, dark, "
                "overexposed, fog or thrust_loss");
    a->Check(FaultTypeApplies(component, type), "type", "this component has no such fault (docs/faults.md's table)");
    a->Visit("start_s", start_s, "s", Range::Between(0, 1e9));
    a->Visit("duration_s", duration_s, "s", Range::Positive().OrInfinite());
    a->Visit("severity", severity, "", Range::Between(0, 1));
    a->Visit("motor", motor, "", Range::Between(0, 7));
    a->Check(motor == 0 || component == FaultComponent::kMotor, "motor", "only a motor fault names a motor");
    a->Enum("axis", axis, kFaultAxisNames);
    const bool three_axis = component == FaultComponent::kGyro || component == FaultComponent::kAccel ||
                            component == FaultComponent::kMag || component == FaultComponent::kGps;
    a->Check(axis == FaultAxis::kAll || three_axis, "axis", "only a gyro, accel, mag or gps fault takes an axis");
    const auto own = [&](const char* key, std::optional<double>& member, const char* unit, Range range, bool belongs,
                         const char* only) {
      a->Visit(key, member, unit, range);
      a->Check(!member.has_value() || belongs, key, only);
    };
    own("sigma", sigma, "component unit", Range::NonNegative(), type == FaultType::kNoise,
        "only a noise fault takes it");
    own("bias", bias, "component unit", Range::Any(), type == FaultType::kBias, "only a bias fault takes it");
    own("drift_rate", drift_rate, "component unit/s", Range::Any(), type == FaultType::kDrift,
        "only a drift fault takes it");
    own("scale_error", scale_error, "", Range::Between(-1, 10), type == FaultType::kScale,
        "only a scale fault takes it");
    own("delay_s", delay_s, "s", Range::Between(0, 10), type == FaultType::kDelay, "only a delay fault takes it");
    own("dropout_probability", dropout_probability, "", Range::Between(0, 1), type == FaultType::kIntermittent,
        "only an intermittent fault takes it");
    own("gain", gain, "", Range::Between(0, 100), type == FaultType::kDark || type == FaultType::kOverexposed,
        "only a dark or overexposed fault takes it");
    own("blur_sigma_px", blur_sigma_px, "px", Range::Between(0, 100), type == FaultType::kFog,
        "only a fog fault takes it");
    own("thrust_loss", thrust_loss, "", Range::Between(0, 1), type == FaultType::kThrustLoss,
        "only a thrust_loss fault takes it");
  }
};

}  // namespace boomerang::rig
