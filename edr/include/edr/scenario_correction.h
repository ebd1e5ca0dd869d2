#pragma once
// The `crashfit correct` stage: every EDR of a scenario corrected to its vehicle's CG with the
// paper's closed form (edr/correction.h), with the context a report needs (which inertia was used,
// how the closing direction was known, the R0 geometry of each EDR-carrying vehicle).
#include <optional>
#include <string>
#include <vector>

#include "edr/correction.h"
#include "scenario/scenario.h"
#include "vehicle/inertia.h"

namespace crashfit::edr {

struct EdrCorrection {
  const scenario::VehicleSpec* vehicle = nullptr;  // carries the EDR ("vehicle 1" of the equations)
  const scenario::VehicleSpec* other = nullptr;    // the other vehicle of the impact
  const scenario::EdrSpec* edr = nullptr;
  CorrectionInput input;
  CorrectionResult result;
  // The closing speed (closing_speed with the scenario's ClosingKnowledge): along the closing
  // direction when a vehicle was at rest (Appendix 2), else |v1 − v2| from Appendix 1's pre-impact
  // speeds with a departure direction; nullopt when neither is given or the geometry degenerates.
  std::optional<double> closing_speed_mps;
  std::optional<Vec2> r0_point_m;  // from this EDR's corrected Δv (eqs. 113-117)
  // Appendix 1's pre-impact speeds of impact.vehicle_1 and impact.vehicle_2 (in that order,
  // whichever vehicle carries the EDR), when a vehicle at rest or a departure direction is known.
  std::optional<PreImpactSpeeds> pre_impact_speeds;
};

// The R0 geometry of one EDR-carrying vehicle, with the Δv its R0 point was computed from.
struct VehicleR0 {
  const scenario::VehicleSpec* vehicle = nullptr;
  R0Line line;
  std::optional<Vec2> point_m;
  std::string point_basis;  // e.g. "accelerometer cg-global" or "EDR A"
};

struct ScenarioCorrection {
  vehicle::YawInertia inertia_1;  // of impact.vehicle_1 and impact.vehicle_2
  vehicle::YawInertia inertia_2;
  std::string closing_direction_basis;  // how the closing direction is known, or why it is not
  std::string pre_impact_basis;         // how Appendix 1's ambiguity was resolved, or why it was not
  std::vector<EdrCorrection> edrs;
  std::vector<VehicleR0> r0;  // one per vehicle that carries a corrected EDR
};

// The impact as the correction sees it, in the impact's own roles (impact.vehicle_1 and
// impact.vehicle_2): what a Monte Carlo perturbs before the values are mapped onto one EDR.
struct ImpactInputs {
  BodyParams body_1;  // impact.vehicle_1: mass, yaw inertia (vehicle::yaw_inertia), impulse centroid
  BodyParams body_2;  // impact.vehicle_2
  double heading_2_in_1_rad = 0;  // ψ2 − ψ1 of the impact's vehicles
  double restitution = 0;
};

// Which vehicle of the impact was at rest (impact.at_rest), which fixes the closing direction.
enum class AtRest { Unknown, Vehicle1, Vehicle2 };

// The scenario's best values. Throws InputError, as correct_scenario does, when there is no
// [impact] or it names an unknown vehicle. Precondition: the centroids are resolved.
ImpactInputs impact_inputs(const scenario::Scenario& s);
AtRest at_rest_role(const scenario::ImpactSpec& imp);

// The CorrectionInput for one EDR at r_A with reading dv_A (vehicle axes): the EDR's vehicle is
// "vehicle 1" of the equations, so an EDR on impact.vehicle_2 swaps the two bodies and the
// relative heading changes sign. Allocation-free; inline, as the Monte Carlo's trial calls it.
inline CorrectionInput edr_correction_input(const ImpactInputs& imp, bool on_vehicle_1, const Vec2& r_BA_m,
                                            const Vec2& dv_A_mps) {
  CorrectionInput in;
  in.body_1 = on_vehicle_1 ? imp.body_1 : imp.body_2;
  in.body_2 = on_vehicle_1 ? imp.body_2 : imp.body_1;
  in.heading_2_in_1_rad = on_vehicle_1 ? imp.heading_2_in_1_rad : -imp.heading_2_in_1_rad;
  in.restitution = imp.restitution;
  in.r_BA_m = r_BA_m;
  in.dv_1A_mps = dv_A_mps;
  return in;
}
// The same with the scenario's best values for EDR `e` of vehicle `v` (which must be in the impact).
CorrectionInput edr_correction_input(const scenario::Scenario& s, const scenario::VehicleSpec& v,
                                     const scenario::EdrSpec& e);

// Appendix 1/2: with one vehicle at rest the closing velocity lies along the mover's heading (no
// sideslip at impact). The unit vector, in the EDR vehicle's frame; nullopt when at_rest is
// unknown. Allocation-free.
std::optional<Vec2> closing_direction(AtRest at_rest, double heading_2_in_1_rad, bool on_vehicle_1);
// The same with rot_2_in_1 = geom::rot(heading_2_in_1_rad) given (bit for bit the same result).
std::optional<Vec2> closing_direction(AtRest at_rest, const geom::Rot& rot_2_in_1, bool on_vehicle_1);

// The closing speed along a known closing direction (Appendix 2, closing_speed_along), nullopt
// when the direction is unknown or perpendicular to Δv̂1.
std::optional<double> closing_speed(const Corrected& k, const std::optional<Vec2>& closing_dir);

// What resolves Appendix 1's closing-velocity ambiguity: a vehicle at rest (impact.at_rest), or
// the departure direction of vehicle 1 or 2 (impact.departure_k, from that vehicle's own x axis).
struct ClosingKnowledge {
  AtRest at_rest = AtRest::Unknown;
  std::optional<double> departure_1_rad;
  std::optional<double> departure_2_rad;
  bool known() const { return at_rest != AtRest::Unknown || departure_1_rad || departure_2_rad; }
};
ClosingKnowledge closing_knowledge(const scenario::ImpactSpec& imp);

// Appendix 1's pre-impact speeds of impact.vehicle_1 and impact.vehicle_2, along their headings,
// from the correction `k` of an EDR on vehicle 1 (on_vehicle_1) or vehicle 2; at_rest first, then
// a departure direction. nullopt when nothing resolves the ambiguity or the geometry is degenerate
// (speeds_one_at_rest, speeds_known_departure). Allocation-free.
std::optional<PreImpactSpeeds> pre_impact_speeds(const ClosingKnowledge& c, double heading_2_in_1_rad, const Corrected& k,
                                                 bool on_vehicle_1);

// The closing speed |v_rel,i| = |v_1i − v_2i|: with a vehicle at rest along the mover's heading
// (Appendix 2, closing_speed_along with closing_direction); with a departure direction from
// Appendix 1's two pre-impact speeds along the headings, |v1·x̂1 − v2·x̂2| with x̂1 = (1, 0) and
// x̂2 = (cos θ2, sin θ2) in vehicle 1's frame. The two agree when both apply (the mover's speed).
// nullopt when c is unknown or the geometry degenerate. Allocation-free.
std::optional<double> closing_speed(const ClosingKnowledge& c, double heading_2_in_1_rad, const Corrected& k,
                                    bool on_vehicle_1);
// The same with rot_2_in_1 = geom::rot(heading_2_in_1_rad) given, as the Monte Carlo's trial has it
// from its correction (bit for bit the same result).
std::optional<double> closing_speed(const ClosingKnowledge& c, double heading_2_in_1_rad, const geom::Rot& rot_2_in_1,
                                    const Corrected& k, bool on_vehicle_1);

// Corrects all EDRs of the scenario, or only the one with id `only_edr`. Throws InputError when the
// scenario has no [impact], no EDRs, an EDR on a vehicle outside the impact, or no EDR named
// `only_edr`. A singular R is not thrown: it is the result's status, so the other EDRs still
// report; the CLI turns it into the error message and exit code.
ScenarioCorrection correct_scenario(const scenario::Scenario& s, const std::optional<std::string>& only_edr,
                                    const CorrectionDef& def);

}  // namespace crashfit::edr
