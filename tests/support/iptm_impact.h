#pragma once
// The IPTM 2018 test 3 impact (scenarios/iptm-2018-test3.toml) as the finite-duration collision
// tests use it: the scenario, its impact stage and the finite impact's input, built once per test
// program. Needs CRASHFIT_SOURCE_DIR (tests/CMakeLists.txt) and links crashfit_sim.
#include <stdexcept>
#include <string>

#include "sim/finite_impact.h"
#include "sim/impact_stage.h"
#include "tests/support/iptm.h"

namespace crashfit::test {

struct IptmImpact {
  scenario::Scenario scenario;
  sim::ImpactStage stage;  // points into scenario: built in place, never copied
  sim::FiniteImpactInput input;
  IptmImpact() {
    scenario = iptm_scenario();
    stage = sim::run_impact_stage(scenario, sim::impact_stage_defaults());
    input = sim::finite_impact_input(stage.input, stage.result);
  }
  IptmImpact(const IptmImpact&) = delete;
  IptmImpact& operator=(const IptmImpact&) = delete;

  // EDR `id` of the Chevy (vehicle 1).
  const scenario::EdrSpec& edr(const std::string& id) const {
    for (const auto& e : stage.vehicle_1->edrs)
      if (e.id == id) return e;
    throw std::runtime_error("no EDR " + id);
  }
};

inline const IptmImpact& iptm_impact() {
  static const IptmImpact c;
  return c;
}

// The finite impact of the IPTM case with a given duration and sample period.
inline sim::FiniteImpactResult iptm_finite_impact(double duration_s, double sample_period_s = 1e-4) {
  sim::FiniteImpactDef d = sim::finite_impact_defaults();
  d.duration_s = duration_s;
  d.sample_period_s = sample_period_s;
  return sim::simulate_finite_impact(iptm_impact().input, d);
}

}  // namespace crashfit::test
