#pragma once
// [fit]: what `crashfit fit` may change in a scenario (free parameters, each with an initial value
// and bounds) and what the fitted event must reproduce (targets, each with a tolerance that scales
// its residual). Plain data in SI (m, m/s, rad, rad/s, s); the format is in
// docs/scenario-format.md, and optimizer/fit.h validates and runs it. Nothing physical defaults:
// the numeric fields of parameters and targets start as NaN or nullopt and the optimizer refuses
// them unset. The algorithm settings are optional; what is absent takes the defaults of
// optimizer::fit_options_defaults().
//
// (This header includes no other scenario header but choices.h and fit_targets.h, what the fitted
// event must reproduce: scenario.h includes it.)
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geom/frames.h"
#include "scenario/choices.h"
#include "scenario/fit_targets.h"
#include "units/input_error.h"

namespace crashfit::scenario {

// What a free parameter sets: the scenario's field below (optimizer::apply_parameters, for the
// reports), and the same field of the event model (optimizer::set_parameters, for the evaluations).
enum class FitParameterKind {
  Speed,         // impact.motion_k of `vehicle`: speed along its heading, m/s
  Heading,       // impact.motion_k of `vehicle`: heading ψ, rad; the velocity turns with it
  ImpactOffset,  // impact.centroid_1 moved along vehicle 1's damaged side, m (vehicle 2, placed by
                 // its centroid, follows)
  ContactAngle,  // impact.normal: the normal impulse on vehicle 1, in vehicle 1's frame, rad
  Restitution,   // impact.restitution, dimensionless
  Friction,      // impact.friction: inter-vehicle friction cap, dimensionless
  RoadFriction,  // road.friction (outside every zone), dimensionless
  Brake,         // vehicles[vehicle].wheels[wheel]: mode braked with this fraction of μ·Fz
  Steer,         // vehicles[vehicle].wheels[wheel].steer, rad
  YawInertia,    // vehicles[vehicle].yaw_inertia, kg·m² (eq. 61's I; the impulse model and eq. 67)
};

// The prior of a free parameter for `crashfit posterior` (inference/event_posterior.h). Every
// prior is confined to the parameter's bounds: uniform over them unless the file gives a normal
// (truncated to the bounds) or a triangular (on the bounds, with its mode), as [uncertainty] does.
using FitPriorKind = DistributionKind;  // scenario/choices.h

struct FitPriorSpec {
  FitPriorKind kind = FitPriorKind::Uniform;
  double mean = geom::kUnset;  // Normal, SI
  double sd = geom::kUnset;    // Normal, SI, > 0
  double mode = geom::kUnset;  // Triangular, SI, within the bounds
  std::string source;          // required for Normal and Triangular: where the prior comes from
};

// The wheel index of a Brake or Steer parameter that sets both front wheels (wheel = "front").
inline constexpr int kFitFrontWheels = 4;

struct FitParameterSpec {
  FitParameterKind kind = FitParameterKind::Speed;
  std::string vehicle;  // Speed, Heading, Brake, Steer: a vehicle of the impact
  // Brake, Steer: index into kWheelNames (front_left .. rear_right), or kFitFrontWheels for both
  // front wheels together (their steering linkage: one steer angle for the pair).
  int wheel = -1;
  // ImpactOffset: the label of vehicle 1's crush profile whose side gives the direction of the
  // shift (along x for a left or right side, along y for the front or rear). Empty: the profile
  // impact.centroid_1 is taken from, else the profile of an impact_point target on vehicle 1.
  std::string crush;
  double initial = geom::kUnset;  // SI
  double lower = geom::kUnset;
  double upper = geom::kUnset;
  FitPriorSpec prior;  // prior, prior_mean, prior_sd, prior_mode, prior_source
  InputLocation where;
};

enum class FitGlobalAlgorithm {
  DirectL,  // NLopt GN_DIRECT_L: deterministic DIRECT-L (Gablonsky & Kelley)
  Crs2Lm,   // NLopt GN_CRS2_LM: controlled random search with local mutation (Kaelo & Ali)
  Mlsl,     // NLopt G_MLSL_LDS: multi-level single linkage, low-discrepancy starts, local stage inside
  None,     // no global stage: the local stage starts from the initial values
};
enum class FitLocalAlgorithm {
  Bobyqa,  // NLopt LN_BOBYQA (Powell): quadratic models in a trust region
  Sbplx,   // NLopt LN_SBPLX (Rowan's Subplex): Nelder-Mead on subspaces, robust to noise
};
// How a parameter's profile is scanned: the other free parameters re-optimised locally at each
// value, or held at their best values.
enum class FitProfileMode { Reoptimize, Fixed, None };

// A named variant of the fit ([fit.variants.NAME]): the base configuration with more free
// parameters and/or more targets, e.g. a target from laboratory instruments that a real case lacks.
// `crashfit fit --variant NAME` runs it; optimizer::fit_configuration() merges it.
struct FitVariantSpec {
  std::string name;
  std::string description;  // what the variant adds and why, for the reports
  std::vector<FitParameterSpec> parameters;
  std::vector<FitTargetSpec> targets;
  InputLocation where;  // the [fit.variants.NAME] table
};

struct FitSpec {
  std::string description;  // optional: what evidence the configuration uses, for the reports
  // Empty for the [fit] section as written; the name of the variant merged into it by
  // optimizer::fit_configuration().
  std::string variant;
  std::optional<FitGlobalAlgorithm> global;
  std::optional<FitLocalAlgorithm> local;
  std::optional<int> max_evaluations;   // total for the global and local stages
  std::optional<double> time_budget_s;  // wall time for the global and local stages
  std::optional<double> global_share;   // share of max_evaluations given to the global stage
  std::optional<int> multistart;        // MLSL: starting points per iteration
  std::optional<FitProfileMode> profile;
  std::optional<int> profile_evaluations;  // budget of each profile's local re-optimisation
  std::vector<FitParameterSpec> parameters;
  std::vector<FitTargetSpec> targets;
  std::vector<FitVariantSpec> variants;
  InputLocation where;  // the [fit] table
};

}  // namespace crashfit::scenario
