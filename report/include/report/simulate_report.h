#pragma once
// Output of `crashfit simulate`: each vehicle's rest beside the documented rest (table in display
// units, SI JSON) and each path as CSV.
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "sim/event.h"
#include "units/units.h"

namespace crashfit::report {

std::string simulate_table(const scenario::Scenario& s, const sim::EventResult& e, units::DisplaySystem display);

nlohmann::json simulate_json(const scenario::Scenario& s, const sim::EventResult& e, const std::string& version);

// One path as CSV, SI, a header line naming each column with its unit.
std::string path_csv(const sim::TrajectoryResult& t);

}  // namespace crashfit::report
