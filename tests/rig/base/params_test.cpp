// The parameter lists' bottom layer: ranges, and the check that walks a list.
#include "rig/base/params.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

using boomerang::EnumNames;
using boomerang::ParamError;
using boomerang::Range;
using boomerang::ValidateParams;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Colour { kRed, kBlue };
const EnumNames<Colour> kColours = {{"red", Colour::kRed}, {"blue", Colour::kBlue}};

struct Leaf {
  double gain = 1.0;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("gain", gain, "", Range::Positive());
  }
};

struct Toy {
  double rate_hz = 10.0;
  double tilt_rad = 0.5;  // YAML in degrees
  int count = 3;
  double lo = 0.0, hi = 1.0;
  Colour colour = Colour::kRed;
  Leaf leaf;
  Leaf inlined;
  std::vector<Leaf> items{Leaf{}, Leaf{}};
  double derived = 0.5;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", rate_hz, "Hz", Range::Above(0, 100));
    a->Visit("tilt_deg", tilt_rad, "deg", Range::Between(0, 90), boomerang::kRadPerDeg);
    a->Visit("count", count, "", Range::Between(1, 5));
    a->Visit("lo", lo, "", Range::Any());
    a->Visit("hi", hi, "", Range::Any());
    a->Check(lo <= hi, "lo", "must not exceed hi");
    a->Enum("colour", colour, kColours);
    a->Section("leaf", leaf);
    a->Inline(inlined, "in_");
    a->Items("items", items);
    a->Derived("derived", derived, "", Range::Between(0, 1), "elsewhere");
  }
};

std::string ErrorOf(const Toy& t) {
  try {
    ValidateParams("toy", t);
  } catch (const ParamError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("Range: closed, open, infinite and NaN ends", "[params]") {
  CHECK(Range::Positive().Contains(1e-300));
  CHECK_FALSE(Range::Positive().Contains(0.0));
  CHECK(Range::NonNegative().Contains(0.0));
  CHECK(Range::Between(1, 2).Contains(2.0));
  CHECK_FALSE(Range::Below(0, 2).Contains(2.0));
  CHECK_FALSE(Range::Any().Contains(kInf));  // finite unless said otherwise
  CHECK(Range::Any().OrInfinite().Contains(-kInf));
  CHECK(Range::NonNegative().OrInfinite().Contains(kInf));
  CHECK_FALSE(Range::NonNegative().OrInfinite().Contains(-kInf));
  CHECK_FALSE(Range::Any().OrInfinite().Contains(std::nan("")));
  CHECK(Range::Positive().Describe() == "> 0");
  CHECK(Range::AtLeast(1).Describe() == ">= 1");
  CHECK(Range::AtMost(1).Describe() == "<= 1");
  CHECK(Range::Above(0, 4).Describe() == "in (0, 4]");
  CHECK(Range::Below(0, 1.5).Describe() == "in [0, 1.5)");
  CHECK(Range::NonNegative().OrInfinite().Describe() == ">= 0 or infinite");
}

TEST_CASE("ValidateParams walks the list and names the first field out of range", "[params]") {
  CHECK(ErrorOf(Toy{}).empty());
  Toy t;
  t.rate_hz = 0.0;
  CHECK(ErrorOf(t) == "toy.rate_hz = 0: must be in (0, 100]");
  t = {};
  t.tilt_rad = 2.0;  // 114.6 deg: checked in the YAML's unit
  CHECK(ErrorOf(t).find("toy.tilt_deg = 114.59") == 0);
  t = {};
  t.count = 9;
  CHECK(ErrorOf(t) == "toy.count = 9: must be in [1, 5]");
  t = {};
  t.lo = 2.0;
  CHECK(ErrorOf(t) == "toy.lo: must not exceed hi");
  t = {};
  t.colour = static_cast<Colour>(7);
  CHECK(ErrorOf(t) == "toy.colour: holds no value of its enum");
  t = {};
  t.leaf.gain = -1.0;
  CHECK(ErrorOf(t) == "toy.leaf.gain = -1: must be > 0");
  t = {};
  t.inlined.gain = std::nan("");
  CHECK(ErrorOf(t) == "toy.in_gain = nan: must be > 0");
  t = {};
  t.items[1].gain = 0.0;
  CHECK(ErrorOf(t) == "toy.items[1].gain = 0: must be > 0");
  t = {};
  t.derived = 3.0;  // not a YAML key, checked all the same
  CHECK(ErrorOf(t) == "toy.derived = 3: must be in [0, 1]");
}

TEST_CASE("A ParamError is bad input", "[params]") {
  Toy t;
  t.count = 0;
  CHECK_THROWS_AS(ValidateParams("toy", t), boomerang::BadInput);
}
