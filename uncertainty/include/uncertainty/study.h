#pragma once
// What every study of a scenario (the Monte Carlo, the cuts, the likelihood weighting) names in
// its output: the scenario it ran on, by name, file and the SHA-256 of the file's text (so that a
// result names its exact input), the display units the file asks for, and the seed of its random
// streams. Each study's result begins with it.
#include <cstdint>
#include <string>

#include "scenario/scenario.h"
#include "units/units.h"

namespace crashfit::uncertainty {

struct StudyHeader {
  std::string scenario_name;
  std::string scenario_file;
  std::string scenario_sha256;
  units::DisplaySystem display = units::DisplaySystem::US;
  std::uint64_t seed = 0;
};

StudyHeader study_header(const scenario::Scenario& s);

}  // namespace crashfit::uncertainty
