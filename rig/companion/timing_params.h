#pragma once
// Which timing a flight runs with (docs/timing.md):
//   ideal       one flight stack in one process: the stabiliser on the ESKF's attitude,
//               no link, frames processed in zero time (the rig's original wiring, bit
//               for bit)
//   pc          two computers: a flight controller and a companion on the serial link,
//               the companion's vision taking the time this machine takes (data/compute/pc.yaml)
//   jetson_tx2  the same with a Jetson TX2's compute times (data/compute/jetson_tx2.yaml)
#include <cstdint>
#include <string>

#include "rig/base/params.h"
#include "rig/companion/compute_profile.h"

namespace boomerang::rig {

enum class TimingProfile : std::uint8_t { kIdeal, kPc, kJetsonTx2 };

inline const EnumNames<TimingProfile> kTimingProfileNames = {
    {"ideal", TimingProfile::kIdeal}, {"pc", TimingProfile::kPc}, {"jetson_tx2", TimingProfile::kJetsonTx2}};

struct TimingParams {
  TimingProfile profile = TimingProfile::kIdeal;
  std::string file;                // a compute profile of one's own; default data/compute/<profile>.yaml, built in
  double compute_scale = 1.0;      // every stage's cost times this (sweeps: 1, 2, 4, 8)
  double status_rate_hz = 10.0;    // /drone/status/drone and /drone/status/ros
  double rotation_rate_hz = 10.0;  // /drone/rotation, the FC's attitude for the companion's log
  // /drone/rc forwarded to the companion once a pilot flies (its position mode and its
  // mission need the sticks and the switches): every other 50 Hz RC frame keeps the
  // FC -> companion direction under half the 115200-baud UART (47 % with it).
  double rc_forward_rate_hz = 25.0;
  ComputeProfile compute;  // the profile file's figures; the scenario's keys go on top

  bool two_computers() const { return profile != TimingProfile::kIdeal; }

  template <class Archive>
  void Serialize(Archive* a) {
    a->Enum("profile", profile, kTimingProfileNames);
    a->Visit("file", file);
    a->Visit("compute_scale", compute_scale, "", Range::Between(0, 1000));
    a->Visit("status_rate_hz", status_rate_hz, "Hz", Range::Positive());
    a->Visit("rotation_rate_hz", rotation_rate_hz, "Hz", Range::Positive());
    a->Visit("rc_forward_rate_hz", rc_forward_rate_hz, "Hz", Range::Positive());
    a->Section("compute", compute);
  }
};

}  // namespace boomerang::rig
