#pragma once
// The whole event as `crashfit simulate` runs it, in named stages: validate → pre-impact state →
// impulse (sim/impact_stage.h) → trajectory to rest of each vehicle (sim/trajectory.h) →
// secondary contacts → residual against the documented rest positions.
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/impact_stage.h"
#include "sim/scenario_trajectory.h"
#include "sim/trajectory.h"

namespace crashfit::sim {

// One vehicle's trajectory from its post-impact state, and the evidence of its rest.
struct VehicleRun {
  const scenario::VehicleSpec* vehicle = nullptr;
  TrajectoryModel model;
  TrajectoryResult trajectory;
  const scenario::RestEvidence* rest_evidence = nullptr;  // the first documented rest, if any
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

struct EventDef {
  // Resolve each secondary contact with a second impulse from the impulse model (the primary
  // impact's model, restitution and friction cap; the contact plane from the outlines' manifold)
  // and carry on from there; otherwise report the first one only.
  bool resolve_secondary_contacts = false;
  int max_secondary_contacts = 5;  // resolved at most; the next one is reported, not resolved
};
// resolve_secondary_contacts = false (report only: what PC-Crash calls a post-impact collision is
// a modelling decision the user takes); max_secondary_contacts = 5 (a vehicle pinned against a
// wall would otherwise produce a contact every output interval). EventDef{} == event_defaults().
EventDef event_defaults();

// Runs the event. Throws InputError for missing or invalid input; the impulse model's refusals and
// the integrator's failures are statuses in the result.
EventResult simulate_event(const scenario::Scenario& s, const EventDef& def = event_defaults());

}  // namespace crashfit::sim
