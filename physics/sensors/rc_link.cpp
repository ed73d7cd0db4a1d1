#include "physics/sensors/rc_link.h"

namespace boomerang::physics {

RcLink::RcLink(const RcLinkParams& params) : params_(params) { ValidateParams("rc_link", params); }

msgs::RcFrame RcLink::Sample(const Truth& truth, bool jammed, bool return_home_switch) {
  if (!jammed) held_switch_ = return_home_switch;
  msgs::RcFrame frame;
  frame.t_sample = truth.t;
  frame.link_ok = !jammed;
  frame.return_home_switch = held_switch_;
  return frame;
}

}  // namespace boomerang::physics
