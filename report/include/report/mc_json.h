#pragma once
// The SI JSON of `crashfit mc` and `crashfit merge` (CONVENTIONS.md keys).
#include <nlohmann/json.hpp>
#include <string>

#include "uncertainty/monte_carlo.h"

namespace crashfit::report {

// `edrs` (one entry per EDR and corridor, each with id, vehicle, corridor, trials, failed {total, by
// reason}, and {best, min, max, p2_5, p50, p97_5} for dv_cg_x_mps, dv_cg_y_mps,
// dv_cg_magnitude_mps, domega_radps, pdof_deg and closing_speed_mps), with the seed, the trials,
// the threads, the corridors, the scenario's name, file and SHA-256, and the crashfit version.
nlohmann::json mc_json(const uncertainty::McResult& r, const std::string& version);

}  // namespace crashfit::report
