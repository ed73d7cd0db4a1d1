#include "rig/config/scenario_keys.h"

#include <sstream>

#include "nav/control/gain_profile.h"

namespace boomerang::rig {

namespace {

// The keys a section holds outside its params' list: read by LoadScenario itself.
void AddRow(ParamTable& t, const std::string& key, const std::string& range, const std::string& value) {
  t.rows.insert(t.rows.begin(), ParamRow{key, "", range, value, Range::Any()});
}

std::string Cell(const std::string& s) { return s.empty() ? " " : s; }

void MarkdownTable(const ParamTable& t, std::ostringstream& out) {
  if (!t.rows.empty()) {
    out << "| key | unit | range | default |\n|---|---|---|---|\n";
    for (const ParamRow& r : t.rows) {
      out << "| `" << r.key << "` | " << Cell(r.unit) << " | " << r.range << " | `" << r.value << "` |\n";
    }
  }
  if (!t.rules.empty()) {
    out << "\nNotes and rules across keys:\n\n";
    for (const ParamRule& r : t.rules) out << "- `" << r.key << "`: " << r.rule << "\n";
  }
  if (!t.derived.empty()) {
    out << "\nSet by the rig, not keys (checked all the same):\n\n| field | unit | range | from |\n|---|---|---|---|\n";
    for (const ParamDerivedRow& r : t.derived) {
      out << "| `" << r.key << "` | " << Cell(r.unit) << " | " << r.range << " | " << r.from << " |\n";
    }
  }
}

}  // namespace

std::vector<ParamTable> ScenarioKeyTables(Scenario& s, KeyTableMode mode) {
  const bool expand_blocks = mode == KeyTableMode::kResolved;
  std::vector<ParamTable> tables;
  auto add = [&](const std::string& section, auto& params) {
    tables.push_back(MakeParamTable(section, params, expand_blocks));
    return &tables.back();
  };
  ParamTable* top = add("", s);
  top->rows.push_back({"trials", "", "a mapping: what `boomerang trials` varies (trials.md); `fly` ignores it",
                       "(none)", Range::Any()});
  AddRow(*add("airframe", s.airframe), "file", "a path, relative to the scenario: its keys come first, these on top",
         s.airframe_file.empty() ? "(none)" : s.airframe_file);
  tables.back().rules.insert(
      tables.back().rules.begin(),
      {"airframe", "a mapping of these keys, or just a path: `airframe: ../airframes/phantom.yaml`"});
  add("home", s.home);
  add("environment", s.environment);
  add("sensors", s.sensors);
  add("jammer", s.jammer)
      ->rules.push_back({"enabled", "giving center_m turns the jammer on unless enabled says otherwise"});
  add("spoofer", s.spoofer)
      ->rules.push_back({"enabled", "giving offset_m turns the spoofer on unless enabled says otherwise"});
  ParamTable control;
  control.section = "control";
  std::string profiles;
  for (const std::string& n : nav::GainProfileNames()) profiles += (profiles.empty() ? "" : ", ") + n;
  control.rows.push_back({"profile", "",
                          "one of: " + profiles + " (the gains the sections below start from, control.md)",
                          s.gain_profile, Range::Any()});
  tables.push_back(control);
  add("control.stabiliser", s.nav.gains.stabiliser);
  add("control.autopilot", s.nav.gains.autopilot);
  add("control.manual", s.nav.manual)
      ->rules.push_back(
          {"sticks", "the pilot's modes (pilot.md), flown by the flight controller and the companion alike"});
  add("estimator", s.nav.estimator);
  add("mission", s.nav.mission);
  add("nav", s.nav);
  add("camera", s.camera)
      ->rules.push_back(
          {"file", "the camera file is read first (default ../cameras/imx219_640x480.yaml), the keys here go on top"});
  // A world holds the keys of its type only.
  const ParamRule world_form{
      "world", "a mapping of these keys (with `file:` to start from a world YAML), or just a path to one"};
  if (mode == KeyTableMode::kResolved) {
    add("world", s.world)->rules.push_back(world_form);
  } else {
    render::WorldParams generated = s.world, orthophoto = s.world;
    generated.type = render::WorldParams::Type::kGenerated;
    orthophoto.type = render::WorldParams::Type::kOrthophoto;
    add("world (type: generated)", generated)->rules.push_back(world_form);
    add("world (type: orthophoto)", orthophoto);
  }
  add("record", s.record);
  add("timing", s.timing)
      ->rules.push_back(
          {"profile",
           "ideal: one stack, zero time (the original wiring); pc, jetson_tx2: two computers on the link, "
           "the compute profile `file` (relative to the scenario) or, without one, data/compute/<profile>.yaml "
           "as built in; the keys here on top (timing.md)"});
  add("link", s.link);
  add("flight_controller", s.flight_controller);
  add("pilot", s.pilot)
      ->rules.push_back({"timeline", "a CSV path, relative to the scenario (pilot.md); read when the scenario loads"});
  return tables;
}

std::string ScenarioKeysMarkdown(const std::vector<ParamTable>& tables) {
  std::ostringstream out;
  std::vector<const ParamTable*> blocks;
  for (const ParamTable& t : tables) {
    out << "\n## " << (t.section.empty() ? "Top level" : "`" + t.section + "`") << "\n\n";
    MarkdownTable(t, out);
    for (const ParamTable& b : t.blocks) {
      bool seen = false;
      for (const ParamTable* p : blocks) seen = seen || p->section == b.section;
      if (!seen) blocks.push_back(&b);
    }
  }
  for (const ParamTable* b : blocks) {
    out << "\n## A " << b->section << "\n\n";
    MarkdownTable(*b, out);
  }
  return out.str();
}

std::string ScenarioKeysText(const std::vector<ParamTable>& tables) {
  std::ostringstream out;
  for (const ParamTable& t : tables) {
    const std::string prefix = t.section.empty() ? "" : t.section + ".";
    for (const ParamRow& r : t.rows) {
      out << prefix << r.key << " = " << r.value << (r.unit.empty() ? "" : "  # " + r.unit) << "\n";
    }
  }
  return out.str();
}

std::optional<Range> ScenarioKeyRange(const std::string& dotted_key) {
  Scenario defaults;
  for (const ParamTable& t : ScenarioKeyTables(defaults, KeyTableMode::kResolved)) {
    for (const ParamRow& r : t.rows) {
      if ((t.section.empty() ? r.key : t.section + "." + r.key) == dotted_key) {
        if (r.range.find("one of") == 0 || r.range == "text" || r.range == "true or false") return std::nullopt;
        return r.limits;
      }
    }
  }
  return std::nullopt;
}

}  // namespace boomerang::rig
