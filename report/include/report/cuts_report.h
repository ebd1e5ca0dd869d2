#pragma once
// Output of `crashfit cuts` and of `crashfit mc --cuts` / `--weight likelihood`: the selection
// cuts' bounds on |Δv1|, |Δω1| and |Δω2|, the acceptance fraction and the failed simulations, and
// the likelihood-weighted posterior of the closing speed. Tables in display units; JSON in SI
// (CONVENTIONS.md keys; an unbounded limit is null).
#include <nlohmann/json.hpp>
#include <string>

#include "uncertainty/cuts.h"
#include "units/units.h"

namespace crashfit::report {

std::string cuts_table(const uncertainty::CutsResult& r, units::DisplaySystem display, const std::string& version);
nlohmann::json cuts_json(const uncertainty::CutsResult& r, const std::string& version);

// The Monte Carlo's acceptance under the cuts (Figures 24-25): per EDR and corridor, the trials
// kept by the cut among the trials that did not fail.
std::string mc_cut_summary(const uncertainty::McResult& r, units::DisplaySystem display);
nlohmann::json mc_cut_acceptance_json(const uncertainty::McResult& r);

std::string weighted_table(const uncertainty::WeightedResult& r, units::DisplaySystem display,
                           const std::string& version);
nlohmann::json weighted_json(const uncertainty::WeightedResult& r, const std::string& version);

}  // namespace crashfit::report
