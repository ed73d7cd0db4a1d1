#include "physics/sensors/rc_link.h"

namespace boomerang::physics {

RcLink::RcLink(const RcLinkParams& params) : params_(params) { ValidateParams("rc_link", params); }

msgs::RcFrame RcLink::Sample(const Truth& truth, bool jammed, const msgs::RcFrame& transmitter) {
  if (!jammed) held_ = transmitter;
  msgs::RcFrame frame;
  if (!jammed) {
    frame = transmitter;
  } else {
    frame.mode = held_.mode;
    frame.return_home_switch = held_.return_home_switch;
  }
  frame.t_sample = truth.t;
  frame.link_ok = !jammed;
  return frame;
}

}  // namespace boomerang::physics
