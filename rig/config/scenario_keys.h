#pragma once
// The scenario YAML, section by section, as the parameter lists describe it: the tables
// of `boomerang params` and docs/parameters.md. LoadScenario (scenario_config.cpp) binds
// the same sections; a test sets every key listed here to the value listed and checks
// that the scenario does not change, so the two cannot drift apart.
#include <optional>
#include <string>
#include <vector>

#include "rig/config/param_table.h"
#include "rig/scenario.h"

namespace boomerang::rig {

// kDocs: the PID blocks once in a table of their own, the world's keys for both types;
// kResolved: every key where it appears, the world's for its own type.
enum class KeyTableMode { kDocs, kResolved };

// One table per section, with the values `s` holds: a default Scenario gives the
// defaults, a loaded one its resolved values.
std::vector<ParamTable> ScenarioKeyTables(Scenario& s, KeyTableMode mode);

// The tables as the Markdown of docs/parameters.md.
std::string ScenarioKeysMarkdown(const std::vector<ParamTable>& tables);

// Every key with its value, one "dotted.key = value" line each (the blocks expanded).
std::string ScenarioKeysText(const std::vector<ParamTable>& tables);

// The range of a scenario key ("environment.wind.speed_mps"), from its parameter list;
// nullopt for a key that is no number.
std::optional<Range> ScenarioKeyRange(const std::string& dotted_key);

}  // namespace boomerang::rig
