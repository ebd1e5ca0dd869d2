#include "provenance.h"

namespace crashfit::report {

nlohmann::json provenance_json(const std::string& version, const std::string& scenario_name,
                               const std::string& scenario_file) {
  return {{"crashfit_version", version}, {"scenario", {{"name", scenario_name}, {"file", scenario_file}}}};
}

nlohmann::json provenance_json(const std::string& version, const std::string& scenario_name,
                               const std::string& scenario_file, const std::string& scenario_sha256) {
  nlohmann::json j = provenance_json(version, scenario_name, scenario_file);
  j["scenario"]["sha256"] = scenario_sha256;
  return j;
}

}  // namespace crashfit::report
