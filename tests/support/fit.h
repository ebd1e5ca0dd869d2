#pragma once
// Test support for the fit (optimizer/): a [[fit.parameters]] entry as the scenario reader makes
// it, and an impact-point target. Shared by tests/optimizer_fit_test.cpp and
// optimizer_fit_problem_test.cpp.
#include <string>

#include "scenario/scenario.h"

namespace crashfit::test {

// A free parameter: its kind, vehicle and wheel (-1 for none), initial value and bounds (SI), at
// `where` in the file; no crush profile named, a uniform prior.
inline scenario::FitParameterSpec fit_parameter(scenario::FitParameterKind kind, const std::string& vehicle, double initial,
                                               double lower, double upper, int wheel = -1, const InputLocation& where = {}) {
  return {.kind = kind, .vehicle = vehicle, .wheel = wheel, .crush = "", .initial = initial, .lower = lower, .upper = upper,
          .prior = {}, .where = where};
}

// The impact point of `vehicle` at the centroid of its crush profile `crush`, within `tolerance_m`.
inline scenario::FitTargetSpec impact_point_target(const std::string& vehicle, const std::string& crush, double tolerance_m) {
  scenario::FitTargetSpec t;
  t.kind = scenario::FitTargetKind::ImpactPoint;
  t.vehicle = vehicle;
  t.crush = crush;  // the point: CrushPoint::Centroid, the in-class default
  t.tolerance = tolerance_m;
  return t;
}

}  // namespace crashfit::test
