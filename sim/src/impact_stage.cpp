#include "sim/impact_stage.h"

#include "geom/polygon.h"
#include "sim/contact.h"
#include "sim/fixed_object.h"
#include "units/units.h"
#include "vehicle/outline.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace crashfit::sim {

namespace {

using scenario::VehicleSpec;

InputLocation key(const scenario::Scenario& s, const scenario::ImpactSpec& imp, const std::string& k) {
  return {s.file, imp.where.line, "impact." + k};
}

BodyState state_of(const scenario::MotionSpec& m, const Vec2& r_W) {
  BodyState st;
  st.r_W_m = r_W;
  st.heading_rad = m.heading_rad;
  st.v_W_mps = m.v_W_mps;
  st.yaw_rate_radps = m.yaw_rate_radps;
  return st;
}

// The impulse model's choices from [impact], the same for two vehicles and for an object.
ImpactSpec impulse_def_of(const scenario::ImpactSpec& imp) {
  ImpactSpec d = impact_defaults();
  d.restitution = imp.restitution;
  d.model = *imp.model;
  if (*imp.model == ImpactModel::GivenRatio) d.impulse_ratio = *imp.impulse_ratio;
  if (imp.friction_cap) d.friction_cap = *imp.friction_cap;
  return d;
}

void require_model(const scenario::Scenario& s, const scenario::ImpactSpec& imp) {
  if (!imp.model) {
    throw InputError(key(s, imp, "model"),
                     "missing key: `crashfit impact` needs impact.model = \"full\", \"ratio\" or \"isotropic\"");
  }
  if (*imp.model != ImpactModel::Isotropic && !imp.friction_cap) {
    throw InputError(key(s, imp, "friction"),
                     "missing key: model \"full\" and \"ratio\" need the inter-vehicle friction, a bare number >= 0 "
                     "such as 0.6, or \"none\" for no cap");
  }
}

// The impact of vehicle 1 with a fixed object: body 2 is a BodyType::FixedObstacle at rest.
ImpactStage run_object_stage(const scenario::Scenario& s, const ImpactStageDef& sdef) {
  const scenario::ImpactSpec& imp = *s.impact;
  ImpactStage out;
  out.vehicle_1 = scenario::find_vehicle(s, imp.vehicle_1);
  out.object = &*imp.object;
  require_model(s, imp);
  if (!imp.motion_1) {
    throw InputError(key(s, imp, "motion_1"),
                     "missing table: `crashfit impact` needs [impact.motion_1] (position, heading, speed or velocity, "
                     "yaw_rate) of " + imp.vehicle_1 + " as it hits " + out.object->name);
  }
  const scenario::MotionSpec& m1 = *imp.motion_1;
  const Vec2 r1_W = *m1.position_W_m;
  const units::DisplaySystem shown = s.display;
  auto length = [&](double m) { return units::format_quantity(m, units::Dimension::Length, shown); };
  auto tolerance = [&](double m) { return units::format_quantity(m, units::body_length_unit(shown), 3); };

  // The outline is needed: it places the contact against the object (there is no second centroid).
  const vehicle::Outline o1 = vehicle::vehicle_outline(*out.vehicle_1);
  const ObjectContact c = object_contact(o1, r1_W, m1.heading_rad, *out.object);
  out.object_penetration_m = -c.separation_m;
  if (!c.in_contact) {
    if (c.separation_m > sdef.gap_error_m) {
      throw InputError({s.file, m1.where.line, "impact.motion_1.position"},
                       "the outline of " + imp.vehicle_1 + " does not touch " + out.object->name + " at the impact pose: " +
                           length(c.separation_m) + " apart (at most " + tolerance(sdef.gap_error_m) +
                           " is taken as the rounding of the position); a vehicle hitting an object overlaps it by its "
                           "crush. Check [impact.motion_1] position and heading, and [impact.object]");
    }
    out.warnings.push_back("the outline of " + imp.vehicle_1 + " does not touch " + out.object->name +
                           " at the impact pose (gap " + length(c.separation_m) + ")");
  }

  Vec2 p_W;
  if (imp.centroid_1_given) {
    out.r_1P_m = imp.r_1P_m;
    p_W = geom::point_to_W(imp.r_1P_m, r1_W, m1.heading_rad);
    out.point_source = "impact.centroid_1";
    const double d1 = geom::distance_to_polygon(vehicle::place(o1, r1_W, m1.heading_rad), p_W);
    if (d1 > sdef.point_outside_error_m) {
      throw InputError(key(s, imp, "centroid_1"),
                       "the impact point (centroid_1 of " + imp.vehicle_1 + ") lies " + length(d1) + " outside " +
                           imp.vehicle_1 + "'s outline: the impulse acts on the body's surface or within its crush (at most " +
                           tolerance(sdef.point_outside_error_m) + " outside)");
    }
    if (c.overlap_centroid_W) {
      out.point_to_overlap_m = geom::distance_to_polygon(c.overlap_W, p_W);
      if (*out.point_to_overlap_m > sdef.point_overlap_warn_m) {
        out.warnings.push_back("the impact point is " + length(*out.point_to_overlap_m) + " from the overlap of " +
                               imp.vehicle_1 + "'s outline with " + out.object->name);
      }
    }
  } else if (c.overlap_centroid_W) {
    p_W = *c.overlap_centroid_W;
    out.r_1P_m = geom::to_B(m1.heading_rad, p_W - r1_W);
    out.point_source = "the area centroid of the outline's overlap with " + out.object->name;
    out.point_to_overlap_m = 0.0;
  } else {
    throw InputError(key(s, imp, "centroid_1"),
                     "missing key: no impact point: give impact.centroid_1 (vehicle 1's frame, from the CG), or place "
                     "the outline so that it overlaps " + out.object->name + " by its crush (it is " +
                         length(c.separation_m) + " away)");
  }

  out.inertia_1 = vehicle::yaw_inertia(*out.vehicle_1);
  out.input.body_1 = {BodyType::Vehicle, out.vehicle_1->mass_kg, out.inertia_1.value_kgm2};
  out.input.state_1 = state_of(m1, r1_W);
  // The object: at rest, its frame placed at the impact point with heading 0 (only its outputs in
  // its own frame B read them: Δv = 0, Δω = 0 for 1/m = 1/I = 0).
  out.input.body_2 = {BodyType::FixedObstacle, kUnset, kUnset};
  out.input.state_2 = {p_W, 0.0, Vec2::Zero(), 0.0};
  out.input.contact.p_W_m = p_W;

  if (imp.normal_in_1_rad) {
    out.input.contact.n_W = geom::to_W(m1.heading_rad, geom::direction(*imp.normal_in_1_rad));
    out.normal_source = "impact.normal";
  } else if (c.normal_W) {
    out.input.contact.n_W = *c.normal_W;
    out.normal_source = "the contact normal of " + out.object->name;
  } else {
    throw InputError(key(s, imp, "normal"),
                     "missing key: no contact normal: give impact.normal (an angle in vehicle 1's frame, e.g. \"180 deg\"), "
                     "or place the outline so that it touches " + out.object->name + " (it is " + length(c.separation_m) +
                         " away)");
  }
  out.def = impulse_def_of(imp);
  out.result = solve_impact(out.input, out.def);
  return out;
}

}  // namespace

ImpactStageDef impact_stage_defaults() { return ImpactStageDef{}; }

std::string body_name(const ImpactStage& st, int k) {
  if (k == 0) return st.vehicle_1->id;
  return st.object != nullptr ? st.object->name : st.vehicle_2->id;
}

ImpactStage run_impact_stage(const scenario::Scenario& s, const ImpactStageDef& sdef) {
  if (!s.impact) {
    throw InputError({s.file, 0, "impact"}, "the impact model needs an [impact] section");
  }
  const scenario::ImpactSpec& imp = *s.impact;
  assert(imp.centroids_resolved && "run vehicle::resolve_impulse_centroids first");
  if (imp.object) return run_object_stage(s, sdef);
  ImpactStage out;
  out.vehicle_1 = scenario::find_vehicle(s, imp.vehicle_1);
  out.vehicle_2 = scenario::find_vehicle(s, imp.vehicle_2);

  // Validate: everything the impulse model reads must be in the file.
  require_model(s, imp);
  if (!imp.motion_1 || !imp.motion_2) {
    throw InputError(key(s, imp, imp.motion_1 ? "motion_2" : "motion_1"),
                     "missing table: `crashfit impact` needs [impact.motion_1] and [impact.motion_2] (position, "
                     "heading, speed or velocity, yaw_rate)");
  }

  // Pre-impact state: vehicle 1 placed by its motion, the impact point from its centroid, and
  // vehicle 2 placed by its motion or so that its centroid meets that point.
  const scenario::MotionSpec& m1 = *imp.motion_1;
  const scenario::MotionSpec& m2 = *imp.motion_2;
  const Vec2 r1_W = *m1.position_W_m;
  const Vec2 p_W = geom::point_to_W(imp.r_1P_m, r1_W, m1.heading_rad);
  Vec2 r2_W;
  const units::DisplaySystem shown = s.display;
  auto length = [&](double m) { return units::format_quantity(m, units::Dimension::Length, shown); };
  auto tolerance = [&](double m) { return units::format_quantity(m, units::body_length_unit(shown), 3); };
  if (m2.position_W_m) {
    r2_W = *m2.position_W_m;
    out.centroid_mismatch_m = (geom::point_to_W(imp.r_2P_m, r2_W, m2.heading_rad) - p_W).norm();
    if (out.centroid_mismatch_m > sdef.centroid_mismatch_warn_m) {
      out.warnings.push_back("the impulse centroids of the two vehicles miss each other by " + length(out.centroid_mismatch_m) +
                             "; the impact point is taken from " + imp.vehicle_1 + "'s centroid_1");
    }
  } else {
    r2_W = p_W - geom::to_W(m2.heading_rad, imp.r_2P_m);
  }

  out.inertia_1 = vehicle::yaw_inertia(*out.vehicle_1);
  out.inertia_2 = vehicle::yaw_inertia(*out.vehicle_2);
  out.input.body_1 = {BodyType::Vehicle, out.vehicle_1->mass_kg, out.inertia_1.value_kgm2};
  out.input.body_2 = {BodyType::Vehicle, out.vehicle_2->mass_kg, out.inertia_2.value_kgm2};
  out.input.state_1 = state_of(m1, r1_W);
  out.input.state_2 = state_of(m2, r2_W);
  out.input.contact.p_W_m = p_W;

  // The outlines at the impact pose: they check the impact point and, without impact.normal, give
  // the contact plane (Box2D's contact manifold, sim/contact.h). Colliding bodies touch: their
  // undeformed outlines overlap by the crush, so a gap between them is refused, and a small one
  // (the rounding of the positions) is a warning.
  std::optional<ContactGeometry> geometry;
  std::string no_outline_reason;
  std::optional<vehicle::Outline> o1, o2;
  try {
    o1 = vehicle::vehicle_outline(*out.vehicle_1);
    o2 = vehicle::vehicle_outline(*out.vehicle_2);
  } catch (const InputError& e) {
    no_outline_reason = e.message();
    out.warnings.push_back("the impact point was not checked against the outlines: " + no_outline_reason);
  }
  if (o1 && o2) {
    geometry = contact_geometry(*o1, r1_W, m1.heading_rad, *o2, r2_W, m2.heading_rad);
    // vehicle::validate_scenario checks the file's centroid_1 on the body; a fit may move it.
    const double d1 = geom::distance_to_polygon(vehicle::place(*o1, r1_W, m1.heading_rad), p_W);
    if (d1 > sdef.point_outside_error_m) {
      throw InputError(key(s, imp, "centroid_1"),
                       "the impact point (centroid_1 of " + imp.vehicle_1 + ") lies " + length(d1) + " outside " +
                           imp.vehicle_1 + "'s outline: the impulse acts on the body's surface or within its crush (at most " +
                           tolerance(sdef.point_outside_error_m) + " outside)");
    }
    out.point_to_overlap_m = distance_to_overlap(*geometry, p_W);
    if (!geometry->in_contact && geometry->separation_m > sdef.gap_error_m) {
      throw InputError(key(s, imp, m2.position_W_m ? "motion_2" : "centroid_2"),
                       "the outlines of " + imp.vehicle_1 + " and " + imp.vehicle_2 + " do not touch at the impact pose: they are " +
                           length(geometry->separation_m) + " apart (at most " + tolerance(sdef.gap_error_m) +
                           " is taken as the rounding of the positions); colliding bodies overlap by their crush. Check " +
                           (m2.position_W_m ? "[impact.motion_2] position, " : "") +
                           "the headings and centroid_1, centroid_2 (each in its own vehicle's frame, from the CG)");
    }
    if (!out.point_to_overlap_m) {
      out.warnings.push_back("the outlines do not touch at the impact pose (gap " + length(geometry->separation_m) + ")");
    } else if (*out.point_to_overlap_m > sdef.point_overlap_warn_m) {
      out.warnings.push_back("the impact point is " + length(*out.point_to_overlap_m) + " from the overlap of the outlines");
    }
  }

  if (imp.normal_in_1_rad) {
    out.input.contact.n_W = geom::to_W(m1.heading_rad, geom::direction(*imp.normal_in_1_rad));
    out.normal_source = "impact.normal";
  } else if (geometry && geometry->normal_W) {
    out.input.contact.n_W = *geometry->normal_W;
    out.normal_source = "the contact manifold of the outlines (Box2D reference face)";
  } else {
    throw InputError(key(s, imp, "normal"),
                     "missing key: no contact normal: give impact.normal (an angle in vehicle 1's frame, e.g. \"-90 deg\"), "
                     "or outlines that touch at the impact pose (" +
                         (geometry ? std::string("they are ") + length(geometry->separation_m) + " apart"
                                   : no_outline_reason) +
                         ")");
  }

  out.def = impulse_def_of(imp);

  out.result = solve_impact(out.input, out.def);
  return out;
}

}  // namespace crashfit::sim
