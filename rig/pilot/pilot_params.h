#pragma once
// The scenario's `pilot:` section (docs/pilot.md): who flies the sticks before the jam.
// Without it, nobody: every RC frame is `auto` with the sticks centred and the mission
// flies its route.
#include <string>

#include "rig/base/params.h"

namespace boomerang::rig {

enum class StickInterpolation { kLinear, kStep };

inline const EnumNames<StickInterpolation> kStickInterpolationNames = {{"linear", StickInterpolation::kLinear},
                                                                       {"step", StickInterpolation::kStep}};

struct PilotParams {
  // A scripted pilot: the stick timeline (rig/pilot/stick_timeline.h), a CSV file relative
  // to the scenario. Empty: no pilot.
  std::string timeline;
  StickInterpolation interpolation = StickInterpolation::kLinear;

  bool enabled() const { return !timeline.empty(); }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("timeline", timeline);
    a->Enum("interpolation", interpolation, kStickInterpolationNames);
  }
};

}  // namespace boomerang::rig
