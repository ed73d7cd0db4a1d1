#pragma once
// A person on a gamepad (issue 19, live flying; docs/pilot.md): the Linux joystick
// interface's events (linux/joystick.h `struct js_event`, read from /dev/input/js*) to
// the RC transmitter's sticks and switches, and the frames flown recorded as a stick
// timeline that replays the flight bit for bit.
//
// Mapping (GamepadMapping, an Xbox-style pad in Mode 2): left stick x yaw, left stick y
// throttle, right stick x roll, right stick y pitch (the js y axes are positive down, so
// both are inverted: up is climb and forward); buttons A altitude, B position, X
// stabilized (the mode stays where the last press put it, altitude at first), Y the
// return switch (a press turns it on; it stays on). An axis is value / 32767, clamped.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rig/base/msgs/sensors.h"
#include "rig/pilot/stick_timeline.h"
#include "rig/pilot/transmitter.h"

namespace boomerang::rig {

// struct js_event: time (ms, the driver's clock), value, type, number; 8 bytes.
struct JsEvent {
  std::uint32_t time_ms = 0;
  std::int16_t value = 0;
  std::uint8_t type = 0;
  std::uint8_t number = 0;
};
inline constexpr std::uint8_t kJsButton = 0x01;
inline constexpr std::uint8_t kJsAxis = 0x02;
inline constexpr std::uint8_t kJsInit = 0x80;  // the state on open, before any real event
inline constexpr int kJsEventBytes = 8;

// Whole 8-byte records, little-endian (the kernel's byte order on x86 and ARM); a
// trailing partial record is left out.
std::vector<JsEvent> DecodeJsEvents(const std::uint8_t* bytes, std::size_t n);
// The bytes of events (a recorded stream's file).
std::string EncodeJsEvents(const std::vector<JsEvent>& events);

struct GamepadMapping {
  int yaw_axis = 0, throttle_axis = 1, roll_axis = 3, pitch_axis = 4;
  int altitude_button = 0, position_button = 1, stabilized_button = 2, return_button = 3;
};

// The pad's state, as the events leave it.
class Gamepad {
 public:
  explicit Gamepad(GamepadMapping mapping = {}) : mapping_(mapping) {}
  void Apply(const JsEvent& e);
  // The transmitter's frame (t_sample, link_ok: the radio's).
  msgs::RcFrame Frame() const { return frame_; }

 private:
  GamepadMapping mapping_;
  msgs::RcFrame frame_ = [] {
    msgs::RcFrame f;
    f.mode = msgs::ManualMode::kAltitude;
    return f;
  }();
};

// The gamepad as a transmitter, from a joystick device (its events applied as they come:
// fly with --realtime, so sim time keeps pace with the hand) or from a recorded stream
// (a file of js_event records, applied when their time stamp, counted from the first
// non-init event, is at or before the frame's sim time). Every frame sent is recorded.
class GamepadPilot : public Transmitter {
 public:
  // Opens `path`: a character device is read live (non-blocking), anything else is a
  // recording. Throws BadInput naming the path when it cannot be opened or read.
  static std::unique_ptr<GamepadPilot> Open(const std::string& path, GamepadMapping mapping = {});
  ~GamepadPilot() override;

  msgs::RcFrame Transmit(msgs::TimeNs t) override;
  // What was sent, one row per frame: `pilot: {timeline: ..., interpolation: step}` (or
  // linear: the rows fall on the frames' times) flies it again bit for bit.
  const std::vector<StickRow>& flown() const { return flown_; }
  bool live() const { return fd_ >= 0; }

 private:
  GamepadPilot(GamepadMapping mapping) : pad_(mapping) {}
  Gamepad pad_;
  int fd_ = -1;                     // the device, live
  std::vector<JsEvent> recording_;  // or the recorded stream
  std::size_t next_ = 0;
  std::int64_t first_ms_ = -1;
  std::vector<StickRow> flown_;
};

}  // namespace boomerang::rig
