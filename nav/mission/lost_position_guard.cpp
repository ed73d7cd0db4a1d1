#include "nav/mission/lost_position_guard.h"

namespace boomerang::nav {

LostPositionGuard::LostPositionGuard(const LostPositionGuardParams& params)
    : params_((ValidateParams("mission.lost", params), params)) {}

LostAction LostPositionGuard::Update(msgs::NavHealthState health, msgs::NavState mode, msgs::TimeNs t,
                                     bool camera_usable) {
  if (!params_.enabled || landed_) return LostAction::kNone;
  const bool flying_to_a_target =
      mode == msgs::NavState::kTakeoff || mode == msgs::NavState::kOutbound || mode == msgs::NavState::kReturn;
  if (!flying_to_a_target) {
    lost_since_ = -1;
    return LostAction::kNone;
  }
  const bool lost = health == msgs::NavHealthState::kLost;
  if (lost && !camera_usable) {
    landed_ = true;
    return LostAction::kLandBlind;
  }
  if (lost_since_ < 0) {
    if (!lost) return LostAction::kNone;
    lost_since_ = t;
    return LostAction::kClimb;
  }
  if (!lost) {
    lost_since_ = -1;
    return LostAction::kResume;
  }
  if (msgs::ToSeconds(t - lost_since_) < params_.reacquire_s) return LostAction::kNone;
  landed_ = true;
  return LostAction::kLand;
}

}  // namespace boomerang::nav
