#pragma once
// What the pilot's RC transmitter sends, asked once per RC frame at the frame's sim time:
// the sticks, the mode switch, the return switch (physics/sensors/rc_link.h decides what
// of it reaches the receiver). A scripted pilot (a stick timeline, the synthetic pilot's
// plan) or a person on a gamepad.
#include "rig/base/msgs/sensors.h"
#include "rig/base/msgs/time.h"

namespace boomerang::rig {

class Transmitter {
 public:
  virtual ~Transmitter() = default;
  // t_sample and link_ok are left to the radio.
  virtual msgs::RcFrame Transmit(msgs::TimeNs t) = 0;
};

}  // namespace boomerang::rig
