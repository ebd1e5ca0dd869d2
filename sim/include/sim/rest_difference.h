#pragma once
// A simulated rest against a documented one, component by component: the one comparison of rest
// and evidence that the fit's residuals, the cuts' selection and the reports' tables all use.
#include <optional>

#include "scenario/evidence.h"
#include "sim/trajectory.h"

namespace crashfit::sim {

// Simulated minus documented, for each component the evidence documents (nullopt otherwise).
struct RestDifference {
  std::optional<Vec2> offset_W_m;        // the rest CG's position (earth frame); its norm is the distance
  std::optional<double> heading_rad;     // wrapped to (−π, π]: a heading is an angle modulo a full turn
  std::optional<double> displacement_m;  // the CG's straight-line displacement from its position at impact
  std::optional<double> rotation_rad;    // the total rotation, unwrapped (CONVENTIONS.md)
};

RestDifference rest_difference(const TrajectoryResult& r, const scenario::RestEvidence& e);

}  // namespace crashfit::sim
