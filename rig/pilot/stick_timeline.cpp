#include "rig/pilot/stick_timeline.h"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rig/base/bad_input.h"

namespace boomerang::rig {

namespace {
// "sticks.csv:12: column 'pitch': ..." (line 0: the file itself).
BadInput Error(const std::string& name, int line, const std::string& column, const std::string& message) {
  std::string where = name;
  if (line > 0) where += ":" + std::to_string(line);
  if (!column.empty()) where += ": column '" + column + "'";
  return BadInput(where + ": " + message);
}

constexpr std::array<const char*, 7> kColumns = {"t_ns", "roll", "pitch", "yaw", "throttle", "mode", "return"};

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto first = cell.find_first_not_of(" \t\r");
    const auto last = cell.find_last_not_of(" \t\r");
    cells.push_back(first == std::string::npos ? std::string() : cell.substr(first, last - first + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool Skipped(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

double Stick(const std::string& cell, const std::string& name, int line, const char* column) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || errno != 0 || !std::isfinite(v)) {
    throw Error(name, line, column, "'" + cell + "' is not a number");
  }
  if (v < -1.0 || v > 1.0) throw Error(name, line, column, "'" + cell + "' is out of range: must be in [-1, 1]");
  return v;
}

msgs::ManualMode Mode(const std::string& cell, const std::string& name, int line) {
  for (msgs::ManualMode m : {msgs::ManualMode::kStabilized, msgs::ManualMode::kAltitude, msgs::ManualMode::kPosition}) {
    if (cell == ManualModeName(m)) return m;
  }
  throw Error(name, line, "mode", "unknown mode '" + cell + "': must be stabilized, altitude or position");
}

double Lerp(double a, double b, double f) { return a + f * (b - a); }
}  // namespace

const char* ManualModeName(msgs::ManualMode mode) {
  switch (mode) {
    case msgs::ManualMode::kAuto:
      return "auto";
    case msgs::ManualMode::kStabilized:
      return "stabilized";
    case msgs::ManualMode::kAltitude:
      return "altitude";
    case msgs::ManualMode::kPosition:
      return "position";
  }
  return "?";
}

StickTimeline StickTimeline::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, 0, "", "cannot open the stick timeline");
  std::ostringstream text;
  text << in.rdbuf();
  return Parse(text.str(), path);
}

StickTimeline StickTimeline::Parse(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header = false;
  std::vector<StickRow> rows;
  while (std::getline(in, line)) {
    ++number;
    if (Skipped(line)) continue;
    const std::vector<std::string> cells = SplitCells(line);
    if (!header) {
      for (std::size_t i = 0; i < kColumns.size(); ++i) {
        if (i >= cells.size() || cells[i] != kColumns[i]) {
          throw Error(name, number, kColumns[i],
                      std::string("missing column '") + kColumns[i] +
                          "': the header must be t_ns,roll,pitch,yaw,throttle,mode,return");
        }
      }
      if (cells.size() > kColumns.size()) {
        throw Error(name, number, cells[kColumns.size()], "unknown column '" + cells[kColumns.size()] + "'");
      }
      header = true;
      continue;
    }
    if (cells.size() != kColumns.size()) {
      const char* column = cells.size() < kColumns.size() ? kColumns[cells.size()] : "";
      throw Error(name, number, column,
                  std::to_string(cells.size()) + " cells where the header has " + std::to_string(kColumns.size()));
    }
    StickRow r;
    char* end = nullptr;
    errno = 0;
    const long long t = std::strtoll(cells[0].c_str(), &end, 10);
    if (cells[0].empty() || *end != '\0' || errno != 0 || t < 0) {
      throw Error(name, number, "t_ns", "'" + cells[0] + "' is not a whole number of nanoseconds >= 0");
    }
    r.t = t;
    if (!rows.empty() && r.t <= rows.back().t) {
      throw Error(name, number, "t_ns",
                  std::to_string(r.t) + " is not after the previous row's " + std::to_string(rows.back().t) +
                      " (times must increase)");
    }
    r.roll = Stick(cells[1], name, number, "roll");
    r.pitch = Stick(cells[2], name, number, "pitch");
    r.yaw = Stick(cells[3], name, number, "yaw");
    r.throttle = Stick(cells[4], name, number, "throttle");
    r.mode = Mode(cells[5], name, number);
    if (cells[6] != "0" && cells[6] != "1") throw Error(name, number, "return", "'" + cells[6] + "' must be 0 or 1");
    r.return_switch = cells[6] == "1";
    rows.push_back(r);
  }
  if (!header)
    throw Error(name, number, "t_ns", "no header: the file must start t_ns,roll,pitch,yaw,throttle,mode,return");
  if (rows.empty()) throw Error(name, number, "t_ns", "no rows after the header");
  return StickTimeline(std::move(rows));
}

StickTimeline StickTimeline::FromRows(std::vector<StickRow> rows) {
  if (rows.empty()) throw std::invalid_argument("StickTimeline: no rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const StickRow& r = rows[i];
    if (i > 0 && r.t <= rows[i - 1].t) throw std::invalid_argument("StickTimeline: times must increase");
    for (double v : {r.roll, r.pitch, r.yaw, r.throttle}) {
      if (!(v >= -1.0 && v <= 1.0)) throw std::invalid_argument("StickTimeline: a stick out of -1..1");
    }
    if (r.mode == msgs::ManualMode::kAuto) throw std::invalid_argument("StickTimeline: a row's mode must be manual");
  }
  return StickTimeline(std::move(rows));
}

msgs::RcFrame StickTimeline::At(msgs::TimeNs t, StickInterpolation interpolation) const {
  // The last row at or before t (the first row before it starts), by bisection.
  std::size_t lo = 0, hi = rows_.size();
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (rows_[mid].t <= t ? lo : hi) = mid;
  }
  const std::size_t i = lo;
  const StickRow& a = rows_[i];
  msgs::RcFrame f;
  f.mode = a.mode;
  f.return_home_switch = a.return_switch;
  f.roll = a.roll;
  f.pitch = a.pitch;
  f.yaw = a.yaw;
  f.throttle = a.throttle;
  if (interpolation == StickInterpolation::kLinear && i + 1 < rows_.size() && t > a.t) {
    const StickRow& b = rows_[i + 1];
    const double k = static_cast<double>(t - a.t) / static_cast<double>(b.t - a.t);
    f.roll = Lerp(a.roll, b.roll, k);
    f.pitch = Lerp(a.pitch, b.pitch, k);
    f.yaw = Lerp(a.yaw, b.yaw, k);
    f.throttle = Lerp(a.throttle, b.throttle, k);
  }
  return f;
}

std::string StickTimeline::Format(const std::vector<StickRow>& rows) {
  std::string text = "t_ns,roll,pitch,yaw,throttle,mode,return\n";
  char line[192];
  for (const StickRow& r : rows) {
    // %.17g: every double reads back as itself.
    std::snprintf(line, sizeof line, "%lld,%.17g,%.17g,%.17g,%.17g,%s,%d\n", static_cast<long long>(r.t), r.roll,
                  r.pitch, r.yaw, r.throttle, ManualModeName(r.mode), r.return_switch ? 1 : 0);
    text += line;
  }
  return text;
}

}  // namespace boomerang::rig
