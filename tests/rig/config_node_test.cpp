#include "rig/config/config_node.h"

#include <catch2/catch.hpp>

using boomerang::Range;
using boomerang::rig::ConfigError;
using boomerang::rig::ConfigNode;

namespace {
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("ConfigNode binds values and keeps defaults", "[config]") {
  auto root = ConfigNode::FromString("mass_kg: 1.5\nname: x\nflag: true\nv: [1, 2, 3]\n", "t.yaml");
  double mass = 0, missing = 4.0;
  std::string name;
  bool flag = false;
  Eigen::Vector3d v;
  root.Get("mass_kg", mass, Range::Positive());
  root.Get("missing", missing);
  root.Get("name", name);
  root.Get("flag", flag);
  root.Get("v", v);
  root.Finish();
  CHECK(mass == 1.5);
  CHECK(missing == 4.0);
  CHECK(name == "x");
  CHECK(flag);
  CHECK(v == Eigen::Vector3d(1, 2, 3));
}

TEST_CASE("ConfigNode errors name file, line and key", "[config]") {
  SECTION("unknown key") {
    auto root = ConfigNode::FromString("a: 1\nphysics:\n  bogus: 2\n", "s.yaml");
    auto physics = root.Child("physics");
    double a = 0;
    root.Get("a", a);
    root.Finish();
    const auto msg = ErrorOf([&] { physics.Finish(); });
    CHECK(msg == "s.yaml:3: key 'physics.bogus': unknown key");
  }
  SECTION("wrong type") {
    auto root = ConfigNode::FromString("a: 1\nmass_kg: heavy\n", "s.yaml");
    double m = 0;
    CHECK(ErrorOf([&] { root.Get("mass_kg", m); }) == "s.yaml:2: key 'mass_kg': expected a number, got 'heavy'");
  }
  SECTION("out of range") {
    auto root = ConfigNode::FromString("mass_kg: -1\n", "s.yaml");
    double m = 0;
    CHECK(ErrorOf([&] { root.Get("mass_kg", m, Range::Positive()); }) ==
          "s.yaml:1: key 'mass_kg': value -1 out of range: must be > 0");
  }
  SECTION("integer expected") {
    auto root = ConfigNode::FromString("rate_hz: 1.5\n", "s.yaml");
    int r = 0;
    CHECK_THAT(ErrorOf([&] { root.Get("rate_hz", r); }),
               Catch::Contains("s.yaml:1: key 'rate_hz': expected an integer"));
  }
  SECTION("broken YAML") {
    CHECK_THAT(ErrorOf([] { ConfigNode::FromString("a: [1, 2\nb: 3\n", "b.yaml"); }),
               Catch::StartsWith("b.yaml:") && Catch::Contains("YAML syntax error"));
  }
  SECTION("missing file") {
    CHECK(ErrorOf([] { ConfigNode::LoadFile("/nonexistent/x.yaml"); }) == "/nonexistent/x.yaml: cannot open file");
  }
  SECTION("choice") {
    auto root = ConfigNode::FromString("profile: fancy\n", "s.yaml");
    std::string p = "paper";
    CHECK(ErrorOf([&] {
            root.GetChoice("profile", p, {"paper", "tuned"});
          }) == "s.yaml:1: key 'profile': 'fancy' is not one of: paper, tuned");
  }
}

TEST_CASE("ApplyOverride sets nested keys", "[config]") {
  auto root = ConfigNode::FromString("wind:\n  speed_mps: 1\n", "s.yaml");
  boomerang::rig::ApplyOverride(root.yaml(), "wind.speed_mps=4.5");
  boomerang::rig::ApplyOverride(root.yaml(), "gains.profile=paper");
  auto wind = root.Child("wind");
  double s = 0;
  wind.Get("speed_mps", s);
  CHECK(s == 4.5);
  std::string p;
  auto gains = root.Child("gains");
  gains.Get("profile", p);
  CHECK(p == "paper");
  CHECK_THROWS_AS(boomerang::rig::ApplyOverride(root.yaml(), "novalue"), ConfigError);
}

TEST_CASE("A key given twice in one mapping is an error naming both lines", "[config]") {
  // yaml-cpp keeps both pairs and finds the first, so the second would be ignored.
  CHECK(ErrorOf([] { ConfigNode::FromString("a: 1\nb: 2\na: 3\n", "t.yaml"); }) ==
        "t.yaml:3: key 'a': given twice in one mapping, at lines 1 and 3 (YAML keys must be unique)");
  // In a nested mapping, in a flow mapping, and in a mapping inside a sequence.
  CHECK(ErrorOf([] { ConfigNode::FromString("s:\n  x: 1\n  x: 2\n", "t.yaml"); }).find("t.yaml:3: key 'x'") == 0);
  CHECK(ErrorOf([] { ConfigNode::FromString("s: {x: 1, y: 2, x: 3}\n", "t.yaml"); }).find("key 'x': given twice") !=
        std::string::npos);
  CHECK(ErrorOf([] { ConfigNode::FromString("r:\n  - {p: 1}\n  - {p: 2, p: 3}\n", "t.yaml"); }).find("key 'p'") !=
        std::string::npos);
  // The same key in two different mappings is fine.
  CHECK(ErrorOf([] { ConfigNode::FromString("s: {x: 1}\nt: {x: 2}\n", "t.yaml"); }).empty());
}
