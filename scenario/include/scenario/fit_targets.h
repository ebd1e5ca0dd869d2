#pragma once
// [[fit.targets]]: what the fitted event must reproduce, each target with the tolerance that scales
// its residual (and, for `crashfit posterior`, the likelihood's σ where it differs). Plain data in
// SI; the format is in docs/scenario-format.md, optimizer/fit_problem.h computes the residuals.
// Nothing physical defaults: the values start as nullopt and the optimizer refuses them unset.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "scenario/choices.h"
#include "units/input_error.h"

namespace crashfit::scenario {

enum class FitTargetKind {
  Rest,         // the vehicle's documented rest ([[evidence.rest]]): full and/or partial pose
  PathPoint,    // a point the vehicle's CG path must pass (a tire mark)
  ImpactPoint,  // the impact point at a crush profile's centroid or point of maximum crush
  Dv,           // a measured Δv of the vehicle's CG, vehicle frame
  Domega,       // a measured Δω
  Bound,        // a derived quantity kept within [lower, upper]
  Speed,        // a recorded pre-crash speed of the vehicle's CG (an EDR's pre-crash data, a video)
  EdrDv,        // one of the vehicle's EDRs, its Δv corrected to the CG (eqs. 61-105)
};

// The derived quantities a Bound target can hold within limits.
enum class FitBoundQuantity {
  ImpactSpeed,  // the vehicle's pre-impact CG speed, m/s
  Dv,           // |Δv| of the vehicle's CG in the impact, m/s
  Domega,       // Δω of the vehicle in the impact, rad/s (signed)
  TimeToRest,   // s
  PathLength,   // CG path length from impact to rest, m
};

struct FitTargetSpec {
  FitTargetKind kind = FitTargetKind::Rest;
  std::string vehicle;  // every kind: the vehicle the target is about
  // Rest: each component the evidence documents needs its tolerance: position (distance of the
  // CG from the documented one), heading, CG displacement from the impact position, total
  // rotation.
  std::optional<double> tolerance_position_m;
  std::optional<double> tolerance_heading_rad;
  std::optional<double> tolerance_displacement_m;
  std::optional<double> tolerance_rotation_rad;
  std::optional<Eigen::Vector2d> point_W_m;  // PathPoint: earth frame
  std::string crush;                         // ImpactPoint: the label of one of the vehicle's profiles
  CrushPoint point = CrushPoint::Centroid;    // ImpactPoint
  std::optional<Eigen::Vector2d> dv_B_mps;  // Dv: vehicle frame
  std::optional<double> domega_radps;       // Domega
  std::optional<double> speed_mps;          // Speed
  std::string edr;                          // EdrDv: the id of one of the vehicle's [[vehicles.edrs]]
  FitBoundQuantity quantity = FitBoundQuantity::Dv;  // Bound
  std::optional<double> lower;                       // Bound: at least one of the two, SI
  std::optional<double> upper;
  // PathPoint and ImpactPoint: m; Dv: m/s (per component); Domega: rad/s; Bound: the quantity's
  // SI unit (how far outside the limits counts as one tolerance); Speed: m/s; EdrDv: m/s per
  // component, and when absent the Monte Carlo's spread of that EDR's corrected Δv
  // (inference/edr_evidence.h).
  std::optional<double> tolerance;
  // The likelihood's standard deviation of `crashfit posterior`, where it differs from the
  // tolerance (which is the σ otherwise): sigma for the single-tolerance kinds, sigma_position ..
  // sigma_rotation for a rest's components. The fit's objective always uses the tolerance.
  std::optional<double> sigma;
  std::optional<double> sigma_position_m;
  std::optional<double> sigma_heading_rad;
  std::optional<double> sigma_displacement_m;
  std::optional<double> sigma_rotation_rad;
  std::string source;  // optional: the evidence the target comes from, for the reports
  InputLocation where;
};

}  // namespace crashfit::scenario
