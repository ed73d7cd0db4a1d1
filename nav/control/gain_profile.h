#pragma once
// Gain profiles: a complete set of stabiliser and point-to-point autopilot parameters.
//   "paper": Tables 1 and 2 of the paper, verbatim, run the way Unity ran them
//            (50 Hz FixedUpdate, per-step sums and differences, degrees). See docs/control.md.
//   "tuned": our own SI gains for the Phantom-class airframe, attitude at 250 Hz.
#include <string>
#include <vector>

#include "nav/control/ptp_autopilot_params.h"
#include "nav/control/stabiliser_params.h"

namespace boomerang::nav {

struct GainProfile {
  std::string name;
  StabiliserParams stabiliser;
  PtpAutopilotParams autopilot;
};

GainProfile PaperGains();
GainProfile TunedGains();
// "paper" or "tuned"; throws std::invalid_argument for any other name.
GainProfile GainProfileByName(const std::string& name);
std::vector<std::string> GainProfileNames();

}  // namespace boomerang::nav
