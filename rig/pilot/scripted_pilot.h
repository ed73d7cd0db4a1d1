#pragma once
// A scripted pilot: the stick timeline played on the RC transmitter, by sim time. After
// the timeline's last row the pilot lets go: the mode switch goes to auto with the sticks
// centred, and the mission takes the vehicle home (nav/mission/mission.h). The radio
// (physics/sensors/rc_link.h) decides what of it reaches the receiver.
#include <memory>

#include "rig/base/msgs/sensors.h"
#include "rig/pilot/stick_timeline.h"
#include "rig/pilot/transmitter.h"

namespace boomerang::rig {

class ScriptedPilot : public Transmitter {
 public:
  ScriptedPilot(std::shared_ptr<const StickTimeline> timeline, StickInterpolation interpolation)
      : timeline_(std::move(timeline)), interpolation_(interpolation) {}

  // What the transmitter sends at t (t_sample and link_ok are the radio's).
  msgs::RcFrame Transmit(msgs::TimeNs t) override {
    if (t > timeline_->end()) return msgs::RcFrame{};  // let go: auto, centred
    return timeline_->At(t, interpolation_);
  }
  msgs::TimeNs end() const { return timeline_->end(); }

 private:
  std::shared_ptr<const StickTimeline> timeline_;
  StickInterpolation interpolation_;
};

}  // namespace boomerang::rig
