#include "rig/pilot/gamepad.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "rig/base/bad_input.h"

namespace boomerang::rig {

std::vector<JsEvent> DecodeJsEvents(const std::uint8_t* b, std::size_t n) {
  std::vector<JsEvent> events;
  events.reserve(n / kJsEventBytes);
  for (std::size_t i = 0; i + kJsEventBytes <= n; i += kJsEventBytes) {
    JsEvent e;
    e.time_ms = static_cast<std::uint32_t>(b[i]) | static_cast<std::uint32_t>(b[i + 1]) << 8 |
                static_cast<std::uint32_t>(b[i + 2]) << 16 | static_cast<std::uint32_t>(b[i + 3]) << 24;
    e.value = static_cast<std::int16_t>(static_cast<std::uint16_t>(b[i + 4] | b[i + 5] << 8));
    e.type = b[i + 6];
    e.number = b[i + 7];
    events.push_back(e);
  }
  return events;
}

std::string EncodeJsEvents(const std::vector<JsEvent>& events) {
  std::string bytes;
  for (const JsEvent& e : events) {
    const auto v = static_cast<std::uint16_t>(e.value);
    const char record[kJsEventBytes] = {static_cast<char>(e.time_ms & 0xff),
                                        static_cast<char>(e.time_ms >> 8 & 0xff),
                                        static_cast<char>(e.time_ms >> 16 & 0xff),
                                        static_cast<char>(e.time_ms >> 24 & 0xff),
                                        static_cast<char>(v & 0xff),
                                        static_cast<char>(v >> 8),
                                        static_cast<char>(e.type),
                                        static_cast<char>(e.number)};
    bytes.append(record, kJsEventBytes);
  }
  return bytes;
}

void Gamepad::Apply(const JsEvent& e) {
  const std::uint8_t type = e.type & static_cast<std::uint8_t>(~kJsInit);
  const GamepadMapping& m = mapping_;
  if (type == kJsAxis) {
    const double v = std::clamp(e.value / 32767.0, -1.0, 1.0);
    if (e.number == m.roll_axis) frame_.roll = v;
    if (e.number == m.pitch_axis) frame_.pitch = -v;  // forward is up, the axis is positive down
    if (e.number == m.yaw_axis) frame_.yaw = v;
    if (e.number == m.throttle_axis) frame_.throttle = -v;
  } else if (type == kJsButton && e.value != 0) {  // a press (init events report held buttons too)
    if (e.number == m.altitude_button) frame_.mode = msgs::ManualMode::kAltitude;
    if (e.number == m.position_button) frame_.mode = msgs::ManualMode::kPosition;
    if (e.number == m.stabilized_button) frame_.mode = msgs::ManualMode::kStabilized;
    if (e.number == m.return_button) frame_.return_home_switch = true;
  }
}

std::unique_ptr<GamepadPilot> GamepadPilot::Open(const std::string& path, GamepadMapping mapping) {
  std::unique_ptr<GamepadPilot> p(new GamepadPilot(mapping));
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw BadInput(path + ": cannot open the gamepad: " + std::strerror(errno));
  if (S_ISCHR(st.st_mode)) {
    p->fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK);
    if (p->fd_ < 0) throw BadInput(path + ": cannot open the gamepad: " + std::strerror(errno));
    return p;
  }
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw BadInput(path + ": cannot read the recorded gamepad stream");
  if (bytes.size() % kJsEventBytes != 0) {
    throw BadInput(path + ": " + std::to_string(bytes.size()) +
                   " bytes is not a whole number of 8-byte js_event records (linux/joystick.h)");
  }
  p->recording_ = DecodeJsEvents(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return p;
}

GamepadPilot::~GamepadPilot() {
  if (fd_ >= 0) ::close(fd_);
}

msgs::RcFrame GamepadPilot::Transmit(msgs::TimeNs t) {
  if (fd_ >= 0) {
    std::uint8_t buf[64 * kJsEventBytes];
    ssize_t n;
    while ((n = ::read(fd_, buf, sizeof buf)) > 0) {
      for (const JsEvent& e : DecodeJsEvents(buf, static_cast<std::size_t>(n))) pad_.Apply(e);
    }
  } else {
    // The init events first (the pad's state when it was opened), then by time stamp.
    while (next_ < recording_.size()) {
      const JsEvent& e = recording_[next_];
      if (!(e.type & kJsInit)) {
        if (first_ms_ < 0) first_ms_ = e.time_ms;
        const msgs::TimeNs at = (static_cast<std::int64_t>(e.time_ms) - first_ms_) * 1'000'000;
        if (at > t) break;
      }
      pad_.Apply(e);
      ++next_;
    }
  }
  const msgs::RcFrame f = pad_.Frame();
  StickRow row;
  row.t = t;
  row.roll = f.roll;
  row.pitch = f.pitch;
  row.yaw = f.yaw;
  row.throttle = f.throttle;
  row.mode = f.mode;
  row.return_switch = f.return_home_switch;
  if (flown_.empty() || t > flown_.back().t) flown_.push_back(row);
  return f;
}

}  // namespace boomerang::rig
