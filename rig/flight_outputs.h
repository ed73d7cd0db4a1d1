#pragma once
// Writes a trial's files into an output folder: summary.json, trajectory.csv,
// trajectory.png, events.jsonl (and vision.csv, timing.csv, pilot.csv where there are any).
#include <nlohmann/json.hpp>
#include <string>

#include "rig/scenario.h"
#include "rig/trial.h"

namespace boomerang::rig {

nlohmann::json SummaryJson(const Scenario& scenario, const TrialResult& result);
// summary.json's `faults`: each injected fault's record (rig/faults/fault_injector.h).
nlohmann::json FaultsJson(const std::vector<FaultRecord>& faults);
void WriteFlightOutputs(const std::string& dir, const Scenario& scenario, const TrialResult& result);

}  // namespace boomerang::rig
