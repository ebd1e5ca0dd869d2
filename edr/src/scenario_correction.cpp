#include "edr/scenario_correction.h"

#include <cassert>
#include <cmath>

namespace crashfit::edr {

namespace {

using scenario::Scenario;
using scenario::VehicleSpec;

using geom::direction;

BodyParams body(const VehicleSpec& v, const vehicle::YawInertia& inertia, const Vec2& r_P) {
  return {v.mass_kg, inertia.value_kgm2, r_P};
}

// The R0 point of a vehicle is best taken from a laboratory accelerometer at its CG (the truth the
// paper's Figures 27-32 use), else from the first EDR that corrected cleanly.
VehicleR0 vehicle_r0(const Scenario& s, const VehicleSpec& v, const BodyParams& b,
                     const std::vector<EdrCorrection>& edrs) {
  const double k_sq = b.yaw_inertia_kgm2 / b.mass_kg;
  VehicleR0 out{&v, r0_line(b.r_P_m, k_sq), std::nullopt, "no corrected Δv on this vehicle"};
  const scenario::AccelerometerEvidence* best = nullptr;
  for (const auto& a : s.evidence.accelerometers) {
    if (a.vehicle != v.id || a.r_BA_m.norm() > 0.01) continue;
    if (!best || (best->frame != scenario::AccelFrame::Global && a.frame == scenario::AccelFrame::Global)) best = &a;
  }
  if (best) {
    out.point_m = r0_point(best->dv_mps, b.r_P_m, k_sq);
    out.point_basis = "accelerometer " + best->id;
    return out;
  }
  for (const auto& e : edrs) {
    if (e.vehicle == &v && e.result.corrected) {
      out.point_m = e.r0_point_m;
      out.point_basis = "EDR " + e.edr->id;
      return out;
    }
  }
  return out;
}

}  // namespace

ClosingKnowledge closing_knowledge(const scenario::ImpactSpec& imp) {
  return {at_rest_role(imp), imp.departure_1_rad, imp.departure_2_rad};
}

// Appendix 1 in impact.vehicle_1's frame: x̂1 = (1, 0), x̂2 = (cos θ2, sin θ2), the pre-impact
// velocities along the headings. `k` is the correction of an EDR on vehicle_1 (on_vehicle_1) or
// vehicle_2.
std::optional<PreImpactSpeeds> pre_impact_speeds(const ClosingKnowledge& c, double th, const Corrected& k,
                                                 bool on_vehicle_1) {
  // Vehicle_1's Δv in its own frame: directly, or the momentum partner of vehicle_2's EDR.
  const Vec2 dv_1 = on_vehicle_1 ? k.dv_1_mps : k.dv_2_mps;
  const double dv_1_mag = on_vehicle_1 ? k.dv_1_mag_mps : k.dv_2_mag_mps;
  const double dv_2_mag = on_vehicle_1 ? k.dv_2_mag_mps : k.dv_1_mag_mps;
  ClosingAmbiguity g;
  g.C_mps = k.closing_speed_pdof_mps;
  g.dv_1_hat = dv_1 / dv_1_mag;
  g.dv_2_hat = -g.dv_1_hat;  // eq. (102)
  g.v_1i_hat = Vec2(1.0, 0.0);
  g.v_2i_hat = direction(th);
  g.dv_1_mag_mps = dv_1_mag;
  g.dv_2_mag_mps = dv_2_mag;
  if (c.at_rest != AtRest::Unknown) return speeds_one_at_rest(g, c.at_rest == AtRest::Vehicle1 ? 1 : 2);
  if (c.departure_1_rad) return speeds_known_departure(g, 1, direction(*c.departure_1_rad));
  if (c.departure_2_rad) return speeds_known_departure(g, 2, direction(th + *c.departure_2_rad));
  return std::nullopt;
}

std::optional<double> closing_speed(const ClosingKnowledge& c, double th, const Corrected& k, bool on_vehicle_1) {
  return closing_speed(c, th, geom::rot(th), k, on_vehicle_1);
}

// x̂2 = (cos θ2, sin θ2) = direction(θ2) is rot_2_in_1's first column.
std::optional<double> closing_speed(const ClosingKnowledge& c, double th, const geom::Rot& rot_2_in_1,
                                    const Corrected& k, bool on_vehicle_1) {
  if (c.at_rest != AtRest::Unknown) return closing_speed(k, closing_direction(c.at_rest, rot_2_in_1, on_vehicle_1));
  const auto v = pre_impact_speeds(c, th, k, on_vehicle_1);
  if (!v) return std::nullopt;
  return (v->speed_1_mps * Vec2(1.0, 0.0) - v->speed_2_mps * Vec2(rot_2_in_1.c, rot_2_in_1.s)).norm();
}

namespace {

[[noreturn]] void throw_no_impact(const Scenario& s) {
  throw InputError({s.file, 0, "impact"},
                   "the EDR correction needs an [impact] section (vehicle_1, vehicle_2, centroid_1, centroid_2, "
                   "heading_2_in_1, restitution)");
}

}  // namespace

ImpactInputs impact_inputs(const Scenario& s) {
  if (!s.impact) throw_no_impact(s);
  const scenario::ImpactSpec& imp = *s.impact;
  assert(imp.centroids_resolved && "run vehicle::resolve_impulse_centroids first");
  if (imp.object) {
    throw InputError({s.file, imp.where.line, "impact.object"},
                     "the paper's EDR correction (eqs. 61-105) is a model of two vehicles, and this impact is with the "
                     "fixed object " + imp.object->name + ": use `crashfit impact`, `simulate`, `fit` or `report`");
  }
  const VehicleSpec* v1 = scenario::find_vehicle(s, imp.vehicle_1);
  const VehicleSpec* v2 = scenario::find_vehicle(s, imp.vehicle_2);
  if (!v1 || !v2) throw InputError(imp.where, "impact refers to an unknown vehicle");
  ImpactInputs in;
  in.body_1 = body(*v1, vehicle::yaw_inertia(*v1), imp.r_1P_m);
  in.body_2 = body(*v2, vehicle::yaw_inertia(*v2), imp.r_2P_m);
  in.heading_2_in_1_rad = imp.heading_2_in_1_rad;
  in.restitution = imp.restitution;
  return in;
}

AtRest at_rest_role(const scenario::ImpactSpec& imp) {
  if (!imp.at_rest) return AtRest::Unknown;
  return *imp.at_rest == imp.vehicle_1 ? AtRest::Vehicle1 : AtRest::Vehicle2;
}

CorrectionInput edr_correction_input(const Scenario& s, const VehicleSpec& v, const scenario::EdrSpec& e) {
  const ImpactInputs imp = impact_inputs(s);
  if (v.id != s.impact->vehicle_1 && v.id != s.impact->vehicle_2) {
    throw InputError(e.where, "EDR \"" + e.id + "\" is on vehicle \"" + v.id + "\", which is not in the impact");
  }
  return edr_correction_input(imp, v.id == s.impact->vehicle_1, e.r_BA_m, e.dv_A_B_mps);
}

// Appendix 1/2: in vehicle 1's frame the closing velocity v_rel = v1 − v2 is along −x̂2 =
// −(cos θ2, sin θ2) when vehicle 1 is at rest, and +x̂1 when vehicle 2 is. For an EDR on vehicle 2
// the direction is rotated into vehicle 2's frame (a vector's components rotate by −θ2).
std::optional<Vec2> closing_direction(AtRest at_rest, double heading_2_in_1_rad, bool on_vehicle_1) {
  return closing_direction(at_rest, geom::rot(heading_2_in_1_rad), on_vehicle_1);
}

std::optional<Vec2> closing_direction(AtRest at_rest, const geom::Rot& rot_2_in_1, bool on_vehicle_1) {
  if (at_rest == AtRest::Unknown) return std::nullopt;
  Vec2 dir = at_rest == AtRest::Vehicle1 ? Vec2(-rot_2_in_1.c, -rot_2_in_1.s) : Vec2(1.0, 0.0);
  if (!on_vehicle_1) dir = geom::unrotate(rot_2_in_1, dir);
  return dir;
}

// Δv̂1 is Δv1 itself: closing_speed_along takes the cosine between directions of any length.
std::optional<double> closing_speed(const Corrected& k, const std::optional<Vec2>& closing_dir) {
  if (!closing_dir) return std::nullopt;
  return closing_speed_along(k.closing_speed_pdof_mps, k.dv_1_mps, *closing_dir);
}

ScenarioCorrection correct_scenario(const Scenario& s, const std::optional<std::string>& only_edr,
                                    const CorrectionDef& def) {
  InputLocation file_only{s.file, 0, ""};
  const ImpactInputs bodies = impact_inputs(s);  // throws without [impact] or with unknown vehicles
  const scenario::ImpactSpec& imp = *s.impact;
  const VehicleSpec* v1 = scenario::find_vehicle(s, imp.vehicle_1);
  const VehicleSpec* v2 = scenario::find_vehicle(s, imp.vehicle_2);

  ScenarioCorrection out;
  out.inertia_1 = vehicle::yaw_inertia(*v1);
  out.inertia_2 = vehicle::yaw_inertia(*v2);
  const BodyParams& b1 = bodies.body_1;
  const BodyParams& b2 = bodies.body_2;

  // Appendix 1/2: with one vehicle at rest, the closing velocity v_rel = v1 − v2 is along the
  // mover's velocity, taken along its heading (no sideslip at impact): closing_direction().
  const ClosingKnowledge knowledge = closing_knowledge(imp);
  const AtRest at_rest = knowledge.at_rest;
  if (at_rest == AtRest::Unknown && knowledge.known()) {
    out.closing_direction_basis =
        "from both pre-impact speeds along the headings (Appendix 1 with " +
        (knowledge.departure_1_rad ? v1->id : v2->id) + "'s departure direction): |v1 - v2|";
  } else if (at_rest == AtRest::Unknown) {
    out.closing_direction_basis =
        "unknown: the scenario gives neither the vehicle at rest (impact.at_rest) nor a departure direction "
        "(impact.departure_1, departure_2), so only the closing-velocity component along the PDOF is given";
  } else if (at_rest == AtRest::Vehicle1) {
    out.closing_direction_basis = v1->id + " at rest; " + v2->id + " moving along its heading";
  } else {
    out.closing_direction_basis = v2->id + " at rest; " + v1->id + " moving along its heading";
  }

  // Appendix 1 needs the pre-impact velocity directions; they are taken along the headings.
  if (imp.at_rest) {
    out.pre_impact_basis = *imp.at_rest + " at rest (Appendix 1: x = C/A or y = C/B)";
  } else if (imp.departure_1_rad) {
    out.pre_impact_basis = v1->id + "'s departure direction (Appendix 1, law of sines)";
  } else if (imp.departure_2_rad) {
    out.pre_impact_basis = v2->id + "'s departure direction (Appendix 1, law of sines)";
  } else {
    out.pre_impact_basis =
        "unresolved: give impact.at_rest or a departure direction (impact.departure_1 / departure_2)";
  }

  bool found = false;
  for (const VehicleSpec& v : s.vehicles) {
    for (const scenario::EdrSpec& e : v.edrs) {
      if (only_edr && e.id != *only_edr) continue;
      found = true;
      const bool is_1 = v.id == v1->id;
      if (!is_1 && v.id != v2->id) {
        throw InputError(e.where, "EDR \"" + e.id + "\" is on vehicle \"" + v.id +
                                      "\", which is not in the impact (impact.vehicle_1 = \"" + v1->id +
                                      "\", impact.vehicle_2 = \"" + v2->id + "\")");
      }
      EdrCorrection c;
      c.vehicle = &v;
      c.other = is_1 ? v2 : v1;
      c.edr = &e;
      // The equations call the EDR's vehicle "1"; an EDR on impact.vehicle_2 swaps the roles, and
      // the relative heading changes sign.
      c.input = edr_correction_input(bodies, is_1, e.r_BA_m, e.dv_A_B_mps);
      c.result = correct(c.input, def);
      if (c.result.corrected) {
        const Corrected& k = *c.result.corrected;
        const double k_sq = c.input.body_1.yaw_inertia_kgm2 / c.input.body_1.mass_kg;
        c.r0_point_m = r0_point(k.dv_1_mps, c.input.body_1.r_P_m, k_sq);
        c.closing_speed_mps = closing_speed(knowledge, imp.heading_2_in_1_rad, k, is_1);
        c.pre_impact_speeds = pre_impact_speeds(knowledge, imp.heading_2_in_1_rad, k, is_1);
      }
      out.edrs.push_back(c);
    }
  }
  if (!found) {
    if (only_edr) throw InputError(file_only, "no EDR has the id \"" + *only_edr + "\" (--edr)");
    throw InputError({s.file, 0, "vehicles.edrs"}, "the scenario has no EDRs to correct");
  }
  for (const VehicleSpec* v : {v1, v2}) {
    for (const auto& e : out.edrs) {
      if (e.vehicle == v) {
        out.r0.push_back(vehicle_r0(s, *v, v == v1 ? b1 : b2, out.edrs));
        break;
      }
    }
  }
  return out;
}

}  // namespace crashfit::edr
