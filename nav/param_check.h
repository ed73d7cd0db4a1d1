#pragma once
// Range checks for the nav components' Params (controllers, filter): the YAML binding
// checks first and names the file and line; these guard Params built in code.
#include <cmath>
#include <stdexcept>
#include <string>

namespace boomerang::nav {

// Throws std::invalid_argument "<component>.<field> is out of range" unless ok.
inline void RequireParam(bool ok, const char* component, const char* field) {
  if (!ok) throw std::invalid_argument(std::string(component) + "." + field + " is out of range");
}

inline bool PositiveFinite(double v) { return std::isfinite(v) && v > 0.0; }
inline bool NonNegativeFinite(double v) { return std::isfinite(v) && v >= 0.0; }

}  // namespace boomerang::nav
