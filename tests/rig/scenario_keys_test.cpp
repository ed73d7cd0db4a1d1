// The key tables of `boomerang params` (rig/config/scenario_keys.h) against LoadScenario:
// every key they list is a key the loader takes, and setting each to the value listed
// leaves the scenario as it was, so the docs and the binding cannot drift apart.
#include "rig/config/scenario_keys.h"

#include <catch2/catch.hpp>

#include "rig/config/scenario_config.h"

using namespace boomerang;

namespace {

std::string ScenarioPath(const std::string& name) {
  return std::string(BOOMERANG_SOURCE_DIR) + "/data/scenarios/" + name + ".yaml";
}

// "section.key=value" for every row a --set can reach: not the route's or the faults' items (no index
// syntax), nor the placeholders of the top level, nor a world given as a file name.
std::vector<std::string> EveryKeyAsListed(const std::vector<rig::ParamTable>& tables, bool world_is_mapping) {
  std::vector<std::string> overrides;
  for (const rig::ParamTable& t : tables) {
    if (t.section == "world" && !world_is_mapping) continue;
    for (const rig::ParamRow& r : t.rows) {
      if (r.key.find('[') != std::string::npos || r.key == "trials" || r.key == "route" || r.key == "faults") continue;
      if (t.section == "airframe" && r.key == "file" && r.value == "(none)") continue;
      overrides.push_back((t.section.empty() ? "" : t.section + ".") + r.key + "=" + r.value);
    }
  }
  return overrides;
}

}  // namespace

TEST_CASE("Every key the tables list is taken at the value they list, and changes nothing", "[scenario][params]") {
  for (const char* name : {"hover", "return_home_generated", "return_home_autzen", "ptp_step"}) {
    INFO("scenario " << name);
    rig::Scenario s = rig::LoadScenario(ScenarioPath(name));
    const std::string before = rig::ScenarioKeysText(rig::ScenarioKeyTables(s, rig::KeyTableMode::kResolved));
    const std::vector<std::string> overrides =
        EveryKeyAsListed(rig::ScenarioKeyTables(s, rig::KeyTableMode::kResolved), false);
    REQUIRE(overrides.size() > 300);
    rig::Scenario again = rig::LoadScenario(ScenarioPath(name), overrides);
    const std::string after = rig::ScenarioKeysText(rig::ScenarioKeyTables(again, rig::KeyTableMode::kResolved));
    CHECK(after == before);
  }
}

TEST_CASE("The docs' tables cover every section and document the PID block once", "[scenario][params]") {
  rig::Scenario defaults;
  const std::vector<rig::ParamTable> tables = rig::ScenarioKeyTables(defaults, rig::KeyTableMode::kDocs);
  std::vector<std::string> sections;
  for (const rig::ParamTable& t : tables) sections.push_back(t.section);
  for (const char* s : {"", "airframe", "home", "environment", "sensors", "jammer", "spoofer", "control",
                        "control.stabiliser", "control.autopilot", "estimator", "mission", "nav", "camera",
                        "world (type: generated)", "world (type: orthophoto)", "record"}) {
    INFO(s);
    CHECK(std::find(sections.begin(), sections.end(), s) != sections.end());
  }
  const std::string md = rig::ScenarioKeysMarkdown(tables);
  CHECK(md.find("## A PID block") != std::string::npos);
  CHECK(md.find("| `roll_rate` |   | a PID block |") != std::string::npos);
  // A key carries its YAML unit and range: degrees for a radian member.
  CHECK(md.find("| `max_tilt_deg` | deg | in [1e-06, 89.999] | `34.37746770784939` |") != std::string::npos);
}

TEST_CASE("The defaults of every params list pass their own checks", "[scenario][params]") {
  rig::Scenario s;
  // The scenario's sections, as built in code: ValidateParams throws for the first field out of range.
  CHECK_NOTHROW(ValidateParams("airframe", s.airframe));
  CHECK_NOTHROW(ValidateParams("environment", s.environment));
  CHECK_NOTHROW(ValidateParams("sensors", s.sensors));
  CHECK_NOTHROW(ValidateParams("jammer", s.jammer));
  CHECK_NOTHROW(ValidateParams("spoofer", s.spoofer));
  CHECK_NOTHROW(ValidateParams("stabiliser", s.nav.gains.stabiliser));
  CHECK_NOTHROW(ValidateParams("autopilot", s.nav.gains.autopilot));
  CHECK_NOTHROW(ValidateParams("estimator", s.nav.estimator));
  CHECK_NOTHROW(ValidateParams("mission", s.nav.mission));
  CHECK_NOTHROW(ValidateParams("nav", s.nav));
  CHECK_NOTHROW(ValidateParams("camera", s.camera));
  CHECK_NOTHROW(ValidateParams("world", s.world));
  CHECK_NOTHROW(ValidateParams("record", s.record));
  CHECK_NOTHROW(ValidateParams("scenario", s));
  // And a loaded camera scenario's nav, camera model included.
  rig::Scenario rh = rig::LoadScenario(ScenarioPath("return_home_generated"));
  REQUIRE(rh.nav.vision.enabled);
  CHECK_NOTHROW(ValidateParams("nav", rh.nav));
}
