#pragma once
// The radio-control link: it carries what the pilot's transmitter sends (the sticks, the
// mode switch, the return-home switch; with no pilot, `auto` with the sticks centred). The
// link is up unless the jammer covers the vehicle; while it is down the receiver holds the
// last switch positions it received (a "hold" failsafe) with the sticks centred, and
// link_ok tells the autopilot.
#include "physics/truth.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/params.h"

namespace boomerang::physics {

// Defaults: a classic 50 Hz (20 ms frame) PPM/PWM receiver.
struct RcLinkParams {
  // Frame rate, Hz. (0, physics rate]; must divide the physics rate.
  double rate_hz = 50.0;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
  }
};

class RcLink {
 public:
  // Throws std::invalid_argument for a field out of range. No noise, so no Rng.
  explicit RcLink(const RcLinkParams& params);

  // One frame of what `transmitter` sends; call once per 1/rate_hz. link_ok = !jammed.
  msgs::RcFrame Sample(const Truth& truth, bool jammed, const msgs::RcFrame& transmitter);

  const RcLinkParams& params() const { return params_; }

 private:
  RcLinkParams params_;
  msgs::RcFrame held_;  // the switches last received over a working link
};

}  // namespace boomerang::physics
