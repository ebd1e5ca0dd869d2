#pragma once
// The `crashfit impact` stage: a scenario's [impact] turned into the impulse model's input
// (validate → pre-impact state → impulse), solved, and checked against the vehicles' outlines.
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/impulse.h"
#include "vehicle/inertia.h"
#include "vehicle/outline.h"

namespace crashfit::sim {

struct ImpactStage {
  const scenario::VehicleSpec* vehicle_1 = nullptr;
  const scenario::VehicleSpec* vehicle_2 = nullptr;  // nullptr for an impact with a fixed object
  // The fixed object of the impact (scenario ImpactSpec::object); body 2 of the input is then a
  // BodyType::FixedObstacle at rest, and inertia_2 stays default.
  const scenario::FixedObjectSpec* object = nullptr;
  // With an object: vehicle 1's impulse centroid in its frame B, as used (the file's centroid_1,
  // or the area centroid of the outline's overlap with the object), and where it came from.
  Vec2 r_1P_m = Vec2::Zero();
  std::string point_source;
  // With an object: the outline's penetration into the object at the impact pose (> 0) or gap (< 0).
  std::optional<double> object_penetration_m;
  vehicle::YawInertia inertia_1;
  vehicle::YawInertia inertia_2;
  ImpactInput input;
  ImpactSpec def;
  ImpactResult result;
  std::string normal_source;  // "impact.normal" or how the outlines gave it
  // When motion_2.position is given: the distance between the impact point placed from each
  // vehicle's centroid (0 when vehicle 2 is placed by its centroid).
  double centroid_mismatch_m = 0.0;
  // Distance of the impact point from the overlap of the two outlines (0 inside it); nullopt when
  // the outlines cannot be built (no width or front-bumper position).
  std::optional<double> point_to_overlap_m;
  std::vector<std::string> warnings;
};

// Thresholds of the stage's geometric checks.
struct ImpactStageDef {
  double centroid_mismatch_warn_m = 0.05;  // warn when the two centroids miss each other by more
  double point_overlap_warn_m = 0.01;      // warn when the impact point is this far from the overlap
  double point_outside_error_m = 0.05;     // refuse an impact point this far outside vehicle 1's outline
  double gap_error_m = 0.1;                // refuse outlines this far apart at the impact pose
};
// centroid_mismatch_warn_m = 0.05 m (a few cm is within crush-measurement accuracy);
// point_overlap_warn_m = 0.01 m (rounding of the placement, not a modelling question);
// point_outside_error_m = 0.05 m: the impulse acts on the body's surface or within its crush, as
// vehicle::validate_scenario checks the file's centroids (a fit's impact_offset may move it off);
// gap_error_m = 0.1 m: colliding bodies touch, their undeformed outlines overlapping by the crush;
// a gap up to 0.1 m (the rounding of positions taken from a scene diagram) is a warning, a larger
// one a mistyped position, heading or centroid. ImpactStageDef{} == impact_stage_defaults().
ImpactStageDef impact_stage_defaults();

// The [impact] of a scenario, validated once (make_impact_setup): what the stage reads of it, as
// plain data in SI, so that a fit or a sampler can set the fields a parameter changes (the
// motions' speeds and headings, r_1P, the normal, restitution, friction, the yaw inertias) and run
// the stage again without the scenario. The pointers are into the scenario, which must outlive the
// model; the stage reads only their ids and names (for messages) through them.
struct ImpactSetup {
  const scenario::VehicleSpec* vehicle_1 = nullptr;
  const scenario::VehicleSpec* vehicle_2 = nullptr;  // nullptr for an impact with a fixed object
  const scenario::FixedObjectSpec* object = nullptr;
  // [impact.motion_k]: position, heading, velocity and yaw rate just before the impact. Vehicle 2's
  // position is used only when position_2_given; otherwise it is placed so that its impulse
  // centroid meets vehicle 1's.
  BodyState state_1;
  BodyState state_2;
  bool position_2_given = false;
  Vec2 r_1P_m = Vec2::Zero();  // impulse centroids, each in its vehicle's frame B, from its CG
  Vec2 r_2P_m = Vec2::Zero();
  bool centroid_1_given = true;            // with an object: else the outline's overlap gives the point
  std::optional<double> normal_in_1_rad;   // impact.normal in vehicle 1's frame; else the outlines give it
  vehicle::YawInertia inertia_1;
  vehicle::YawInertia inertia_2;
  ImpactSpec def;  // the impulse model's choices
  // The undeformed outlines, built once. With two vehicles they are optional (the checks against
  // them are then skipped with a warning naming no_outline_reason); with an object outline_1 is
  // required.
  std::optional<vehicle::Outline> outline_1;
  std::optional<vehicle::Outline> outline_2;
  std::string no_outline_reason;
  // For messages: the scenario's file, the lines of [impact] and [impact.motion_1], its display units.
  std::string file;
  int impact_line = 0;
  int motion_1_line = 0;
  units::DisplaySystem display = units::DisplaySystem::US;
};

// Validates the scenario's [impact] (the model, friction, the motions, the vehicles' outlines with
// an object) and returns its model. Throws InputError for what is missing, as run_impact_stage does.
ImpactSetup make_impact_setup(const scenario::Scenario& s);

// The stage from its model: pre-impact state, the checks against the outlines, the contact plane,
// and the impulse. Throws InputError for an impact point outside vehicle 1's outline and outlines
// that do not touch (a fit's parameters can move them so: the fit counts it as a failed evaluation).
ImpactStage run_impact_stage(const ImpactSetup& model, const ImpactStageDef& def);

// run_impact_stage(make_impact_setup(s), def).
// Throws InputError when the scenario lacks what the impulse model needs (model, friction,
// motions, a normal or outlines to derive it), places the impact point outside vehicle 1's outline,
// or places outlines that do not touch. Messages give lengths in the scenario's display units. A physical refusal of the solver (not closing, tensile, energy gain) is the result's
// status; the CLI reports it.
//
// With [impact.object] the impact is of vehicle 1 with the fixed object (sim/fixed_object.h):
// the impact point is centroid_1, or the area centroid of the outline's overlap with the object;
// the normal is impact.normal, or the object's contact normal; the outline must touch the object
// (gap_error_m) and the point lie on vehicle 1 (point_outside_error_m).
ImpactStage run_impact_stage(const scenario::Scenario& s, const ImpactStageDef& def);

// A short name of body k (0: vehicle 1, 1: vehicle 2 or the fixed object) for reports.
std::string body_name(const ImpactStage& st, int k);

// How many vehicles the impact has: 2, or 1 with a fixed object.
inline int vehicle_count(const ImpactStage& st) { return st.object != nullptr ? 1 : 2; }

}  // namespace crashfit::sim
