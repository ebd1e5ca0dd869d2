#pragma once
// Output of `crashfit impact`: the post-impact state of both vehicles as a table in display units
// and as SI JSON, with the simulated Δv set beside the scenario's measurements.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "edr/scenario_correction.h"
#include "scenario/scenario.h"
#include "sim/impact_stage.h"
#include "units/units.h"

namespace crashfit::report {

// `edrs` (the paper's correction of the same scenario, when it has EDRs) is shown beside the
// simulated Δv of the EDRs' vehicle.
std::string impact_table(const scenario::Scenario& s, const sim::ImpactStage& st,
                         const std::optional<edr::ScenarioCorrection>& edrs, units::DisplaySystem display);

nlohmann::json impact_json(const scenario::Scenario& s, const sim::ImpactStage& st,
                           const std::optional<edr::ScenarioCorrection>& edrs, const std::string& version);

}  // namespace crashfit::report
