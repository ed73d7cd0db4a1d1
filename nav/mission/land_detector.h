#pragma once
// The land detector (PX4's land_detector, multicopter): run through the descent, it
// tells ground contact, "maybe landed" and landed apart.
//   ground contact: no vertical speed where the ground would stop the vehicle, at the
//                   ground (estimated height and setpoint low) or held up well above
//                   the height setpoint (a slow height loop lags a descending setpoint
//                   by metres in mid-air; the thrust test below tells the two apart);
//                   while it lasts, the collective's cap falls from hover thrust to zero
//   maybe landed:   ground contact with less than half the hover thrust: in the air so
//                   little thrust would make the vehicle fall, so the ground holds it
//   landed:         maybe landed for touchdown_confirm_s
#include <limits>

#include "nav/mission/land_detector_params.h"
#include "rig/base/msgs/estimate.h"
#include "rig/base/msgs/time.h"

namespace boomerang::nav {

struct LandDetection {
  bool ground_contact = false;
  bool maybe_landed = false;
  bool landed = false;
  // Cap on the collective thrust over the hover thrust; +inf: none.
  double max_thrust_ratio = std::numeric_limits<double>::infinity();
};

class LandDetector {
 public:
  explicit LandDetector(const LandDetectorParams& params);

  // At the start of each descent.
  void Reset();
  // One step of the descent: the estimate, the height setpoint the descent ramp has
  // reached, the descent's final height (below the ground), and whether the motors give
  // less than half the hover thrust.
  const LandDetection& Update(const msgs::NavEstimate& est, double height_setpoint_m, double target_z, bool low_thrust,
                              msgs::TimeNs t);

 private:
  LandDetectorParams params_;
  LandDetection out_;
  msgs::TimeNs ground_contact_since_ = -1;
  msgs::TimeNs touchdown_since_ = -1;
};

}  // namespace boomerang::nav
