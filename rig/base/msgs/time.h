#pragma once
// Simulation time. Always integer nanoseconds (never a float accumulated step by step).
#include <cstdint>

namespace boomerang::msgs {

using TimeNs = std::int64_t;

constexpr TimeNs kNsPerSecond = 1'000'000'000;

// Division, not multiplication by 1e-9: whole seconds come out exact.
constexpr double ToSeconds(TimeNs t) { return static_cast<double>(t) / 1e9; }
constexpr TimeNs FromSeconds(double s) { return static_cast<TimeNs>(s * 1e9 + (s >= 0 ? 0.5 : -0.5)); }

}  // namespace boomerang::msgs
