#pragma once
// The scenario's faults at work (issue 18; docs/faults.md): between each sensor model and
// its topic, the faults active on that component change or withhold the message, in the
// order the scenario lists them; a motor fault weakens the motor in the physics. Each
// fault draws from its own stream (seed, "fault.<index>"), so adding one never changes
// the noise of the sensors or of another fault. With no faults every call is a no-op.
//
// The injector also keeps each fault's record for the trial's outputs: when it started
// and ended, and when the nav (by its health, or a failsafe's decision) first showed it
// had noticed something since the start.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "rig/base/msgs/image.h"
#include "rig/base/msgs/nav_report.h"
#include "rig/base/msgs/sensors.h"
#include "rig/base/rng.h"
#include "rig/faults/delay_ring.h"
#include "rig/faults/fault_params.h"

namespace boomerang::rig {

// The sensors' sample rates: a delay of d s is round(d x rate) samples.
struct FaultRates {
  double imu_hz = 1000.0, mag_hz = 100.0, baro_hz = 50.0, gps_hz = 10.0, rc_hz = 50.0, camera_hz = 10.0;
};

// What became of one fault in a flight (summary.json's `faults`, results.jsonl).
struct FaultRecord {
  std::string name;
  FaultComponent component = FaultComponent::kGyro;
  FaultType type = FaultType::kOff;
  int motor = 0;
  double severity = 0.0;
  double size = 0.0;     // FaultSize: what it acted with, in its key's unit
  double start_s = 0.0;  // as scheduled
  double end_s = -1.0;   // when it ended; -1 while (or if) it never did
  bool started = false;  // the flight lasted until its start
  // When it first changed what the nav got (a reading off by Noticeable(), a message
  // withheld, a frame altered, a motor weakened); -1: never (latent all along, like a
  // GPS fault after the jam or a gyro's scale error on a flight that never turned).
  double effective_at_s = -1.0;
  double detected_at_s = -1.0;  // the nav's first sign of it after that (-1: none)
  std::string detected_by;      // what that sign was
};

// A fault starting or ending, for events.jsonl.
struct FaultEvent {
  msgs::TimeNs t = 0;
  std::string fault;
  std::string what;  // "start", "end"
};

class FaultInjector {
 public:
  FaultInjector(const std::vector<FaultParams>& faults, std::uint64_t seed, const FaultRates& rates);

  bool empty() const { return faults_.empty(); }
  // Starts and ends the faults whose time has come; call once a tick, before the sensors.
  void Update(msgs::TimeNs t);

  // Each changes the message in place; false: the message is not handed on (off,
  // intermittent, or a delay still filling).
  bool Imu(msgs::ImuSample* m);
  bool Mag(msgs::MagSample* m);
  bool Baro(msgs::BaroSample* m);
  bool Gps(msgs::GpsFix* m);
  bool Rc(msgs::RcFrame* m);
  // Whether the camera takes the frame due at t (off, intermittent).
  bool CameraTakes(msgs::TimeNs t);
  // The frame the nav gets instead of `in` (dark, overexposed, fog, noise, frozen,
  // delay), or `in` itself; false while a delay fills. The pixels may live in the
  // injector's buffers until the next call (like the camera task's own).
  bool Image(const msgs::Image& in, msgs::Image* out);
  // Thrust (and drag torque) factor of each motor now: 1 healthy.
  double MotorFactor(int motor) const;
  // The link faults (two computers) now: off; a message lost (one draw per message);
  // the extra delay, s.
  bool LinkDown() const;
  bool LinkDrops();
  double LinkDelay_s() const;

  // What the nav shows at t: the integrity monitor's failing checks (msgs::NavCheck
  // bits) and, the step a failsafe decides to land, its reason (else null). A fault is
  // detected at the first check that fails after it took effect and was not failing
  // then, or at a failsafe's decision, whichever comes first.
  void ObserveNav(msgs::TimeNs t, std::uint32_t checks, const char* failsafe);

  const std::vector<FaultRecord>& records() const { return records_; }
  const std::vector<FaultEvent>& events() const { return events_; }

 private:
  struct Active {
    FaultParams p;
    std::size_t index = 0;  // in records_
    double size = 0.0;
    double noticeable = 0.0;
    msgs::TimeNs start = 0, end = 0;
    Rng rng{0};
    bool on = false, ended = false;
    // stuck: the frozen reading, taken from the first message of the fault
    bool held = false;
    msgs::ImuSample imu_held;
    msgs::MagSample mag_held;
    msgs::BaroSample baro_held;
    msgs::GpsFix gps_held;
    // delay
    DelayRing<msgs::ImuSample> imu_delay;
    DelayRing<msgs::MagSample> mag_delay;
    DelayRing<msgs::BaroSample> baro_delay;
    DelayRing<msgs::GpsFix> gps_delay;
    DelayRing<msgs::RcFrame> rc_delay;
    std::vector<cv::Mat> frames;  // a camera delay's ring, or the frozen frame
    std::size_t frame_next = 0, frame_count = 0;
  };
  // The axes a three-axis fault takes (a mask of x, y, z).
  static Eigen::Vector3d AxisMask(FaultAxis axis);
  // Additive and multiplicative types on a three-axis reading; t for drift.
  void Apply3(Active& a, Eigen::Vector3d* v, msgs::TimeNs t);
  double Additive(Active& a, double v, msgs::TimeNs t);
  bool Drops(Active& a);
  // Off, or an intermittent fault's dropout (its one draw): the message is withheld,
  // and the fault acted if the message carried anything (`counts`).
  bool Withholds(Active& a, msgs::TimeNs t, bool counts = true);
  // A delay's ring handing back its old message, or null while it fills (withheld).
  template <class Msg>
  const Msg* Delayed(Active& a, DelayRing<Msg>& ring, const Msg& m, bool counts = true);
  // The fault changed what the nav gets at t (its first time is its record's effect).
  void Acted(const Active& a, msgs::TimeNs t);
  // ... if the three-axis reading moved by more than it notices.
  void ActedIf(const Active& a, const Eigen::Vector3d& before, const Eigen::Vector3d& after, msgs::TimeNs t);
  bool Frame(Active& a, const cv::Mat& in, cv::Mat* out);

  std::vector<Active> faults_;
  std::vector<FaultRecord> records_;
  std::vector<FaultEvent> events_;
  std::vector<std::uint32_t> baseline_checks_;  // per fault: the checks failing at its start
  std::vector<bool> baseline_taken_;
  cv::Mat scratch_[2];  // the altered frames, alternately
  int scratch_next_ = 0;
};

}  // namespace boomerang::rig
