#pragma once
// The partial result of a Monte Carlo shard (`crashfit mc --shard K/N`), the file `crashfit merge`
// reads back: every trial statistic with its histogram, so that the merged shards are exactly the
// single run (uncertainty/monte_carlo.h, merge_shards). A data format, not a report: the writer, the
// reader with its input checks, and the SI JSON of the study's configuration (inputs, corridors,
// selection cut), which `crashfit mc --json` writes the same way (report/mc_json.h).
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "uncertainty/monte_carlo.h"
#include "units/units.h"

namespace crashfit::uncertainty {

// A shard's partial result (histograms included), and back. The reader throws InputError naming
// `file` and the key when the text is not a partial result of this crashfit version.
nlohmann::json mc_partial_json(const McResult& r, const std::string& version);
McResult mc_from_partial_json(const nlohmann::json& j, const std::string& file, const std::string& version);

// The names the JSON gives a distribution ("uniform", "normal", "triangular") and an input's kind
// ("heading_2_in_1", "restitution", "centroid_1", "centroid_2", "yaw_inertia", "mass",
// "edr_position"), and the dimension of an input's offsets (Length for positions).
std::string distribution_name(scenario::DistributionKind k);
const char* input_kind_name(scenario::UncertainTarget k);
units::Dimension input_dimension(scenario::UncertainTarget k);

// The study's configuration in SI: a corridor {model, threshold_mps, offset_mps, lower_fraction,
// upper_fraction, components}; an input {target, kind, vehicle, edr, components, distribution,
// lo<sfx>, hi<sfx>, sigma<sfx>, truncate_sigma, relative, axes, basis} with <sfx> naming the
// offsets' SI unit (_m, _rad, _kg, _kgm2, "" or _fraction when relative); the selection cut's
// bounds {lo, hi} (null for ±inf), or null when there is no cut.
nlohmann::json corridor_json(const scenario::CorridorSpec& c);
nlohmann::json input_json(const scenario::UncertainInput& u);
nlohmann::json cut_json(const SelectionCut& c);

}  // namespace crashfit::uncertainty
