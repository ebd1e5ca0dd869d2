#pragma once
// The provenance every JSON output opens with, written once: the crashfit version that made it
// (app/src/version.h) and the scenario it is of, {"crashfit_version": ..., "scenario": {"name", "file"}}
// and, where the output records the file's bytes, "sha256" (geom/sha256.h) beside them.
#include <nlohmann/json.hpp>
#include <string>

namespace crashfit::report {

nlohmann::json provenance_json(const std::string& version, const std::string& scenario_name,
                               const std::string& scenario_file);
nlohmann::json provenance_json(const std::string& version, const std::string& scenario_name,
                               const std::string& scenario_file, const std::string& scenario_sha256);

}  // namespace crashfit::report
