#pragma once
// Parameter lists. Each *Params struct declares its parameters once, in one list of
// (YAML key, member, unit, range), Drake style (its Serialize(Archive*) with DRAKE_NVP
// is the model):
//
//   struct ImuParams {
//     double rate_hz = 1000.0;  // sample rate
//     ...
//     template <class Archive>
//     void Serialize(Archive* a) {
//       a->Visit("rate_hz", rate_hz, "Hz", Range::Positive());
//       ...
//     }
//   };
//
// Three archives walk the same list:
//   - the rig's YAML binding (rig/config/param_binder.h): reads each key, checks its
//     range, and names the file, the line and the key when one is wrong;
//   - the module's own check of params built in code (ValidateParams, below);
//   - the docs' key tables (`boomerang params`, docs/parameters.md).
// So a key's name, unit and range are written once, and the docs cannot drift from
// the code. The nav still never sees YAML: nothing here knows it.
//
// What an archive offers a list (each archive implements all of it):
//   Visit(key, member, unit, range[, scale])  a number; the YAML value times `scale` is
//                                              the member (degrees in YAML, radians in the
//                                              member: scale kRadPerDeg)
//   Visit(key, bool& / std::string& / std::uint64_t&)   a flag, a text, a seed
//   Visit(key, std::optional<double>&, unit, range)  a number that may be left unset
//   Visit(key, Eigen::Vector2d& / Vector3d&, unit, range)  each element in range
//   Visit(key, std::vector<double>&, unit, range)  a list of numbers, each in range
//   Choice(key, std::string&, choices)        a text that must be one of `choices`
//   Choices(key, std::vector<std::string>&, choices)  a list of such texts
//   Enum(key, E&, names)                      an enum by name (EnumNames<E>)
//   Section(key, P&)                          a nested mapping with P's own list
//   Inline(P&, prefix)                        P's keys in this mapping, named prefix + key
//   Items(key, std::vector<P>&)               a sequence of mappings, each with P's list
//   Required(key, message)                    this mapping must give the key
//   Derived(key, member, unit, range, from)   set by the rig from `from`, not a YAML key;
//                                              still checked and documented
//   Check(ok, key, message)                   a rule across keys (min <= max)
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rig/base/bad_input.h"

namespace boomerang {

inline constexpr double kRadPerDeg = 0.017453292519943295;  // pi / 180

// The values a number may take: an interval, closed unless said otherwise, of finite
// numbers unless OrInfinite() admits the infinite ends (a clamp that may be absent, a time
// that may never come). NaN is never in range.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // (min, ...
  bool max_open = false;  // ..., max)
  bool infinite_ok = false;

  static Range Any() { return {}; }
  static Range AtLeast(double v) { return {v, std::numeric_limits<double>::infinity()}; }
  static Range Positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range AtMost(double v) { return {-std::numeric_limits<double>::infinity(), v}; }
  static Range NonNegative() { return AtLeast(0.0); }
  static Range Between(double lo, double hi) { return {lo, hi}; }
  // (lo, hi]: strictly above lo.
  static Range Above(double lo, double hi) { return {lo, hi, true}; }
  // [lo, hi): strictly below hi.
  static Range Below(double lo, double hi) { return {lo, hi, false, true}; }
  Range OrInfinite() const {
    Range r = *this;
    r.infinite_ok = true;
    return r;
  }

  bool Contains(double v) const {
    if (std::isnan(v)) return false;
    if (std::isinf(v)) return infinite_ok && (v > 0 ? std::isinf(max) : std::isinf(min));
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }

  // "> 0", ">= 1", "in [0, 1]", "in (0, 1.5708)", "any"; "or inf" where infinity is allowed.
  std::string Describe() const {
    std::string s;
    const bool lo = std::isfinite(min), hi = std::isfinite(max);
    if (lo && hi) {
      s = std::string("in ") + (min_open ? "(" : "[") + Text(min) + ", " + Text(max) + (max_open ? ")" : "]");
    } else if (lo) {
      s = (min_open ? "> " : ">= ") + Text(min);
    } else if (hi) {
      s = (max_open ? "< " : "<= ") + Text(max);
    } else {
      s = "any";
    }
    if (infinite_ok) s += (s == "any" ? " (infinite allowed)" : " or infinite");
    return s;
  }

  static std::string Text(double v) {
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
  }
};

// How many elements a YAML list for an Eigen::Vector3d may have: [x, y, z], or [x, y]
// too (z = 0), for a point on the ground that may be raised.
enum class VectorShape { kXyz, kXyOrXyz };

// An enum's names in YAML, in the order they are documented.
template <class E>
using EnumNames = std::vector<std::pair<const char*, E>>;

template <class E>
const char* NameOf(const EnumNames<E>& names, E value) {
  for (const auto& [name, v] : names) {
    if (v == value) return name;
  }
  return "?";
}

template <class E>
std::optional<E> ValueOf(const EnumNames<E>& names, std::string_view name) {
  for (const auto& [n, v] : names) {
    if (name == n) return v;
  }
  return std::nullopt;
}

// A parameter out of range in params built in code (the YAML binding reports the file
// and line instead). The message names the dotted field: "imu.rate_hz = -1: must be > 0".
class ParamError : public BadInput {
 public:
  explicit ParamError(const std::string& message) : BadInput(message) {}
};

// Walks a list and throws ParamError for the first parameter out of range or the first
// rule broken. `component` prefixes the names ("stabiliser" gives "stabiliser.rate_hz").
class ParamValidator {
 public:
  explicit ParamValidator(std::string prefix) : prefix_(std::move(prefix)) {}

  template <class T>
  void Visit(const char* key, T& member, const char* unit, Range range, double scale = 1.0) {
    const double v = static_cast<double>(member) / scale;
    if (!range.Contains(v)) FailValue(key, v, range);
  }
  void Visit(const char* key, std::optional<double>& member, const char*, Range range) {
    if (member && !range.Contains(*member)) FailValue(key, *member, range);
  }
  void Visit(const char*, bool&) {}
  void Visit(const char*, std::string&) {}
  void Visit(const char*, std::uint64_t&) {}
  template <class V>
  void VisitVector(const char* key, V& member, Range range) {
    for (int i = 0; i < static_cast<int>(member.size()); ++i) {
      if (!range.Contains(member[i])) FailValue(std::string(key) + "[" + std::to_string(i) + "]", member[i], range);
    }
  }
  void Visit(const char* key, Eigen::Vector2d& member, const char*, Range range) { VisitVector(key, member, range); }
  void Visit(const char* key, std::vector<double>& member, const char*, Range range) {
    for (std::size_t i = 0; i < member.size(); ++i) {
      if (!range.Contains(member[i])) FailValue(std::string(key) + "[" + std::to_string(i) + "]", member[i], range);
    }
  }
  void Visit(const char* key, Eigen::Vector3d& member, const char*, Range range, VectorShape = VectorShape::kXyz) {
    VisitVector(key, member, range);
  }
  void Choice(const char* key, std::string& member, const std::vector<std::string>& choices) {
    std::string list;
    for (const std::string& c : choices) {
      if (c == member) return;
      list += (list.empty() ? "" : ", ") + c;
    }
    FailRule(key, "'" + member + "' is not one of: " + list);
  }
  void Choices(const char* key, std::vector<std::string>& members, const std::vector<std::string>& choices) {
    for (std::string& m : members) Choice(key, m, choices);
  }
  template <class E>
  void Enum(const char* key, E& member, const EnumNames<E>& names) {
    for (const auto& entry : names) {
      if (entry.second == member) return;
    }
    FailRule(key, "holds no value of its enum");
  }
  template <class P>
  void Section(const char* key, P& sub) {
    ParamValidator v(Join(key));
    sub.Serialize(&v);
  }
  template <class P>
  void Inline(P& sub, const char* prefix = "") {
    ParamValidator v(prefix_, key_prefix_ + prefix);
    sub.Serialize(&v);
  }
  template <class P>
  void Items(const char* key, std::vector<P>& items) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      ParamValidator v(Join(key) + "[" + std::to_string(i) + "]");
      items[i].Serialize(&v);
    }
  }
  void Required(const char*, const char*) {}
  template <class T>
  void Derived(const char* key, T& member, const char* unit, Range range, const char*) {
    Visit(key, member, unit, range);
  }
  void Check(bool ok, const char* key, const char* message) {
    if (!ok) FailRule(key, message);
  }

 private:
  ParamValidator(std::string prefix, std::string key_prefix)
      : prefix_(std::move(prefix)), key_prefix_(std::move(key_prefix)) {}
  std::string Join(const std::string& key) const {
    const std::string k = key_prefix_ + key;
    return prefix_.empty() ? k : prefix_ + "." + k;
  }
  [[noreturn]] void FailValue(const std::string& key, double v, const Range& range) const {
    throw ParamError(Join(key) + " = " + Range::Text(v) + ": must be " + range.Describe());
  }
  [[noreturn]] void FailRule(const std::string& key, const std::string& message) const {
    throw ParamError(Join(key) + ": " + message);
  }

  std::string prefix_;
  std::string key_prefix_;  // Inline's prefix for the keys of this mapping
};

// Throws ParamError naming the first field of `params` out of its list's range.
template <class P>
void ValidateParams(const char* component, const P& params) {
  ParamValidator v(component);
  // Serialize takes the struct by non-const reference (the YAML binding writes through
  // it); the validator only reads.
  const_cast<P&>(params).Serialize(&v);
}

}  // namespace boomerang
