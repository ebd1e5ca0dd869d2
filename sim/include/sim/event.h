#pragma once
// The whole event as `crashfit simulate` runs it, in named stages: validate → pre-impact state →
// impulse (sim/impact_stage.h) → trajectory to rest of each vehicle (sim/trajectory.h) →
// secondary contacts → residual against the documented rest positions.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/impact_stage.h"
#include "sim/scenario_trajectory.h"
#include "sim/trajectory.h"
#include "vehicle/outline.h"

namespace crashfit::sim {

// One vehicle's trajectory from its post-impact state, and the evidence of its rest.
struct VehicleRun {
  const scenario::VehicleSpec* vehicle = nullptr;
  TrajectoryModel model;
  TrajectoryResult trajectory;
  const scenario::RestEvidence* rest_evidence = nullptr;  // the first documented rest, if any
  // False when EventDef::trajectories skipped this vehicle: `trajectory` is then left at its defaults.
  bool simulated = true;
};

// The first contact after the vehicles separated from the impact: with each other, or with a
// fixed obstacle of the road.
struct SecondaryContact {
  double t_s = 0.0;                  // time after the impact
  Vec2 point_W_m = Vec2::Zero();     // a point of the contact (the first manifold point)
  std::string body_a;                // vehicle id
  std::string body_b;                // the other vehicle's id, or the obstacle's name
};

// A secondary contact that was resolved with a second impulse (EventDef::resolve_secondary_contacts).
struct ResolvedContact {
  SecondaryContact contact;
  ImpactResult impulse;  // the impulse model's result for it (status included)
};

struct EventResult {
  ImpactStage impact;
  // impact.vehicle_1, then impact.vehicle_2; vehicle_1 alone after an impact with a fixed object.
  // That object is an obstacle of the secondary contacts (sim/fixed_object.h contact_polygon_W)
  // once the vehicle has left it: it starts in contact with it.
  std::vector<VehicleRun> vehicles;
  // The first secondary contact found (after the last resolved one, when resolving).
  std::optional<SecondaryContact> secondary_contact;
  std::vector<ResolvedContact> resolved_contacts;
  std::vector<std::string> warnings;
};

// The event validated once (make_event_model): the impact's setup, each moving vehicle's
// trajectory model, the bodies of the secondary contacts and the documented rests, all in SI.
// Evaluating the event under other values (the fit and the posterior: optimizer::set_parameters)
// sets fields on a copy of it (ImpactSetup's motions, centroid, normal and impulse choices; a
// TrajectoryModel's road.mu, yaw inertia and wheel_params) and calls simulate_event() on the copy:
// nothing reads the scenario again. (The selection cuts and the likelihood weighting start from
// given post-impact states, not from an impact, and keep a plan of their own with the trajectory
// models built once, uncertainty/cuts.h.) The pointers are into the scenario, which must outlive
// the model.
struct EventModel {
  ImpactSetup impact;
  int vehicle_count = 2;  // 2, or 1 with a fixed object (vehicle_count(ImpactStage))
  // [0] impact.vehicle_1, [1] impact.vehicle_2 (unused with a fixed object).
  std::array<TrajectoryModel, 2> trajectory;
  std::array<const scenario::RestEvidence*, 2> rest_evidence{};  // the first documented rest, or nullptr
  // The road's obstacles as outlines in W, for the secondary contacts (the impact's own object
  // among them, placed from impact.state_1's position, which no fit parameter moves), and the
  // index of the impact's object among them, or -1.
  std::vector<std::pair<std::string, vehicle::Outline>> obstacles;
  int impact_object = -1;
  // Why the secondary contacts cannot be checked (an outline or obstacle could not be built), or empty.
  std::string no_contact_check_reason;
};

// Validates the scenario's event: the impact (make_impact_setup), the trajectory models
// (trajectory_model_of: wheels, road, [trajectory]) and the obstacles. Throws InputError for what
// is missing.
EventModel make_event_model(const scenario::Scenario& s);

struct EventDef {
  // Resolve each secondary contact with a second impulse from the impulse model (the primary
  // impact's model, restitution and friction cap; the contact plane from the outlines' manifold)
  // and carry on from there; otherwise report the first one only.
  bool resolve_secondary_contacts = false;
  int max_secondary_contacts = 5;  // resolved at most; the next one is reported, not resolved
  // Look for secondary contacts at all. They are found on the paths, so this needs every moving
  // vehicle's TrajectoryDef::record_path; a caller that needs only the rests (a fit without path
  // targets) turns both off.
  bool check_secondary_contacts = true;
  // Which vehicles' trajectories to rest to run: [0] impact.vehicle_1, [1] impact.vehicle_2. A
  // caller that reads only the impact of a vehicle (a fit without a target on its motion after the
  // impact) skips its trajectory (VehicleRun::simulated false). The secondary contacts need both.
  std::array<bool, 2> trajectories{true, true};
};
// check_secondary_contacts = true (the user sees every contact the paths make); trajectories = both;
// resolve_secondary_contacts = false (report only: what PC-Crash calls a post-impact collision is
// a modelling decision the user takes); max_secondary_contacts = 5 (a vehicle pinned against a
// wall would otherwise produce a contact every output interval). EventDef{} == event_defaults().
EventDef event_defaults();

// Runs the event. Throws InputError for missing or invalid input (an impact point a parameter moved
// off the outline included); the impulse model's refusals and the integrator's failures are
// statuses in the result. The second form writes into `out`, reusing its storage: without paths,
// secondary contacts and warnings, a run after the first on a thread allocates nothing.
EventResult simulate_event(const EventModel& model, const EventDef& def = event_defaults());
void simulate_event(const EventModel& model, const EventDef& def, EventResult& out);

// simulate_event(make_event_model(s), def).
EventResult simulate_event(const scenario::Scenario& s, const EventDef& def = event_defaults());

}  // namespace crashfit::sim
