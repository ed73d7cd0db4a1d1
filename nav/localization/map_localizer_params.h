#pragma once
// A map fix: matching, alignment, the gate and the fix's uncertainty
// (nav/localization/map_localizer.h).
#include "nav/localization/feature_matcher_params.h"
#include "nav/localization/ground_alignment_params.h"

namespace boomerang::nav {

struct MapLocalizerParams {
  MatchParams match;          // match.gate_radius_m is the least gate
  AlignmentParams alignment;
  // The gate widens with the prediction's uncertainty: gate_sigmas * sigma + the least
  // gate, capped at max_gate_m. [0, 100] and (0, 500].
  double gate_sigmas = 3.0;
  double max_gate_m = 60.0;
  // Floors of the fix's 1-sigma: what the statistics of the inliers cannot show (map
  // error from the GPS it was built with, attitude error), m and rad. > 0.
  double min_position_sigma_m = 0.7;
  double min_yaw_sigma_rad = 0.01;
  // The inliers' statistical 1-sigma is multiplied by this (their errors are not
  // independent: one attitude error moves them all), >= 1.
  double sigma_inflation = 3.0;
};

}  // namespace boomerang::nav
