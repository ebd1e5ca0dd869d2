#pragma once
// Output of `crashfit correct`: a table in display units and JSON in SI (CONVENTIONS.md keys).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "edr/scenario_correction.h"
#include "scenario/scenario.h"
#include "units/units.h"

namespace crashfit::report {

// Warnings a reader must see beside the numbers (near-singular R, singular R).
std::vector<std::string> correction_warnings(const edr::ScenarioCorrection& c, const edr::CorrectionDef& def);

// The human-readable report: inputs, the correction of each EDR (the paper's Appendix 2 and Tables
// 5 and 7 layout), the accelerometer beside each EDR (Table 6), the closing speed beside the
// documented impact speed (Table 8), and the R0 geometry.
std::string correct_table(const scenario::Scenario& s, const edr::ScenarioCorrection& c,
                          const edr::CorrectionDef& def, units::DisplaySystem display);

// The same in SI JSON.
nlohmann::json correct_json(const scenario::Scenario& s, const edr::ScenarioCorrection& c,
                            const edr::CorrectionDef& def, const std::string& version);

}  // namespace crashfit::report
