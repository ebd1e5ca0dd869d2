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

InputLocation key(const ImpactSetup& m, const std::string& k) { return {m.file, m.impact_line, "impact." + k}; }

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
  const InputLocation at{s.file, imp.where.line, ""};
  if (!imp.model) {
    throw InputError({at.file, at.line, "impact.model"},
                     "missing key: `crashfit impact` needs impact.model = \"full\", \"ratio\" or \"isotropic\"");
  }
  if (*imp.model != ImpactModel::Isotropic && !imp.friction_cap) {
    throw InputError({at.file, at.line, "impact.friction"},
                     "missing key: model \"full\" and \"ratio\" need the inter-vehicle friction, a bare number >= 0 "
                     "such as 0.6, or \"none\" for no cap");
  }
}

// Refuses an impact point more than sdef.point_outside_error_m outside vehicle 1's outline: the
// impulse acts on the body's surface or within its crush. The distance is taken in vehicle 1's
// frame, where the point is r_1P (no placed copy of the outline).
void require_point_on_outline(const ImpactSetup& m, const vehicle::Outline& o1, const ImpactStageDef& sdef) {
  const double d1 = geom::distance_to_polygon(o1.vertices_B_m, m.r_1P_m);
  if (d1 > sdef.point_outside_error_m) {
    const std::string& id_1 = m.vehicle_1->id;
    throw InputError(key(m, "centroid_1"),
                     "the impact point (centroid_1 of " + id_1 + ") lies " +
                         units::format_quantity(d1, units::Dimension::Length, m.display) + " outside " + id_1 +
                         "'s outline: the impulse acts on the body's surface or within its crush (at most " +
                         units::format_quantity(sdef.point_outside_error_m, units::body_length_unit(m.display), 3) +
                         " outside)");
  }
}

// The impact of vehicle 1 with a fixed object: body 2 is a BodyType::FixedObstacle at rest.
ImpactStage run_object_stage(const ImpactSetup& m, const ImpactStageDef& sdef) {
  ImpactStage out;
  out.vehicle_1 = m.vehicle_1;
  out.object = m.object;
  const std::string& id_1 = m.vehicle_1->id;
  const Vec2 r1_W = m.state_1.r_W_m;
  const double psi_1 = m.state_1.heading_rad;
  auto length = [&](double d) { return units::format_quantity(d, units::Dimension::Length, m.display); };
  auto tolerance = [&](double d) { return units::format_quantity(d, units::body_length_unit(m.display), 3); };

  // The outline is needed: it places the contact against the object (there is no second centroid).
  const vehicle::Outline& o1 = *m.outline_1;
  const ObjectContact c = object_contact(o1, r1_W, psi_1, *out.object);
  out.object_penetration_m = -c.separation_m;
  if (!c.in_contact) {
    if (c.separation_m > sdef.gap_error_m) {
      throw InputError({m.file, m.motion_1_line, "impact.motion_1.position"},
                       "the outline of " + id_1 + " does not touch " + out.object->name + " at the impact pose: " +
                           length(c.separation_m) + " apart (at most " + tolerance(sdef.gap_error_m) +
                           " is taken as the rounding of the position); a vehicle hitting an object overlaps it by its "
                           "crush. Check [impact.motion_1] position and heading, and [impact.object]");
    }
    out.warnings.push_back("the outline of " + id_1 + " does not touch " + out.object->name +
                           " at the impact pose (gap " + length(c.separation_m) + ")");
  }

  Vec2 p_W;
  if (m.centroid_1_given) {
    out.r_1P_m = m.r_1P_m;
    p_W = geom::point_to_W(m.r_1P_m, r1_W, psi_1);
    out.point_source = "impact.centroid_1";
    require_point_on_outline(m, o1, sdef);
    if (c.overlap_centroid_W) {
      out.point_to_overlap_m = geom::distance_to_polygon(c.overlap_W, p_W);
      if (*out.point_to_overlap_m > sdef.point_overlap_warn_m) {
        out.warnings.push_back("the impact point is " + length(*out.point_to_overlap_m) + " from the overlap of " + id_1 +
                               "'s outline with " + out.object->name);
      }
    }
  } else if (c.overlap_centroid_W) {
    p_W = *c.overlap_centroid_W;
    out.r_1P_m = geom::to_B(psi_1, p_W - r1_W);
    out.point_source = "the area centroid of the outline's overlap with " + out.object->name;
    out.point_to_overlap_m = 0.0;
  } else {
    throw InputError(key(m, "centroid_1"),
                     "missing key: no impact point: give impact.centroid_1 (vehicle 1's frame, from the CG), or place "
                     "the outline so that it overlaps " + out.object->name + " by its crush (it is " +
                         length(c.separation_m) + " away)");
  }

  out.inertia_1 = m.inertia_1;
  out.input.body_1 = {BodyType::Vehicle, out.vehicle_1->mass_kg, m.inertia_1.value_kgm2};
  out.input.state_1 = m.state_1;
  // The object: at rest, its frame placed at the impact point with heading 0 (only its outputs in
  // its own frame B read them: Δv = 0, Δω = 0 for 1/m = 1/I = 0).
  out.input.body_2 = {BodyType::FixedObstacle, kUnset, kUnset};
  out.input.state_2 = {p_W, 0.0, Vec2::Zero(), 0.0};
  out.input.contact.p_W_m = p_W;

  if (m.normal_in_1_rad) {
    out.input.contact.n_W = geom::to_W(psi_1, geom::direction(*m.normal_in_1_rad));
    out.normal_source = "impact.normal";
  } else if (c.normal_W) {
    out.input.contact.n_W = *c.normal_W;
    out.normal_source = "the contact normal of " + out.object->name;
  } else {
    throw InputError(key(m, "normal"),
                     "missing key: no contact normal: give impact.normal (an angle in vehicle 1's frame, e.g. \"180 deg\"), "
                     "or place the outline so that it touches " + out.object->name + " (it is " + length(c.separation_m) +
                         " away)");
  }
  out.def = m.def;
  out.result = solve_impact(out.input, out.def);
  return out;
}

}  // namespace

ImpactStageDef impact_stage_defaults() { return ImpactStageDef{}; }

std::string body_name(const ImpactStage& st, int k) {
  if (k == 0) return st.vehicle_1->id;
  return st.object != nullptr ? st.object->name : st.vehicle_2->id;
}

ImpactSetup make_impact_setup(const scenario::Scenario& s) {
  if (!s.impact) {
    throw InputError({s.file, 0, "impact"}, "the impact model needs an [impact] section");
  }
  const scenario::ImpactSpec& imp = *s.impact;
  assert(imp.centroids_resolved && "run vehicle::resolve_impulse_centroids first");
  ImpactSetup m;
  m.file = s.file;
  m.impact_line = imp.where.line;
  m.display = s.display;
  m.vehicle_1 = scenario::find_vehicle(s, imp.vehicle_1);
  if (imp.object) {
    m.object = &*imp.object;
    require_model(s, imp);
    if (!imp.motion_1) {
      throw InputError(key(m, "motion_1"),
                       "missing table: `crashfit impact` needs [impact.motion_1] (position, heading, speed or velocity, "
                       "yaw_rate) of " + imp.vehicle_1 + " as it hits " + m.object->name);
    }
    m.outline_1 = vehicle::vehicle_outline(*m.vehicle_1);
  } else {
    m.vehicle_2 = scenario::find_vehicle(s, imp.vehicle_2);
    // Validate: everything the impulse model reads must be in the file.
    require_model(s, imp);
    if (!imp.motion_1 || !imp.motion_2) {
      throw InputError(key(m, imp.motion_1 ? "motion_2" : "motion_1"),
                       "missing table: `crashfit impact` needs [impact.motion_1] and [impact.motion_2] (position, "
                       "heading, speed or velocity, yaw_rate)");
    }
    m.position_2_given = imp.motion_2->position_W_m.has_value();
    m.state_2 = state_of(*imp.motion_2, imp.motion_2->position_W_m.value_or(Vec2::Zero()));
    m.r_2P_m = imp.r_2P_m;
    m.inertia_2 = vehicle::yaw_inertia(*m.vehicle_2);
    try {
      m.outline_1 = vehicle::vehicle_outline(*m.vehicle_1);
      m.outline_2 = vehicle::vehicle_outline(*m.vehicle_2);
    } catch (const InputError& e) {
      m.outline_1.reset();
      m.no_outline_reason = e.message();
    }
  }
  m.motion_1_line = imp.motion_1->where.line;
  m.state_1 = state_of(*imp.motion_1, *imp.motion_1->position_W_m);
  m.r_1P_m = imp.r_1P_m;
  m.centroid_1_given = imp.centroid_1_given;
  m.normal_in_1_rad = imp.normal_in_1_rad;
  m.inertia_1 = vehicle::yaw_inertia(*m.vehicle_1);
  m.def = impulse_def_of(imp);
  return m;
}

ImpactStage run_impact_stage(const scenario::Scenario& s, const ImpactStageDef& sdef) {
  return run_impact_stage(make_impact_setup(s), sdef);
}

ImpactStage run_impact_stage(const ImpactSetup& m, const ImpactStageDef& sdef) {
  if (m.object != nullptr) return run_object_stage(m, sdef);
  ImpactStage out;
  out.vehicle_1 = m.vehicle_1;
  out.vehicle_2 = m.vehicle_2;
  const std::string& id_1 = m.vehicle_1->id;
  const std::string& id_2 = m.vehicle_2->id;

  // Pre-impact state: vehicle 1 placed by its motion, the impact point from its centroid, and
  // vehicle 2 placed by its motion or so that its centroid meets that point.
  const Vec2 r1_W = m.state_1.r_W_m;
  const double psi_1 = m.state_1.heading_rad;
  const double psi_2 = m.state_2.heading_rad;
  const Vec2 p_W = geom::point_to_W(m.r_1P_m, r1_W, psi_1);
  Vec2 r2_W;
  auto length = [&](double d) { return units::format_quantity(d, units::Dimension::Length, m.display); };
  auto tolerance = [&](double d) { return units::format_quantity(d, units::body_length_unit(m.display), 3); };
  if (m.position_2_given) {
    r2_W = m.state_2.r_W_m;
    out.centroid_mismatch_m = (geom::point_to_W(m.r_2P_m, r2_W, psi_2) - p_W).norm();
    if (out.centroid_mismatch_m > sdef.centroid_mismatch_warn_m) {
      out.warnings.push_back("the impulse centroids of the two vehicles miss each other by " + length(out.centroid_mismatch_m) +
                             "; the impact point is taken from " + id_1 + "'s centroid_1");
    }
  } else {
    r2_W = p_W - geom::to_W(psi_2, m.r_2P_m);
  }

  out.inertia_1 = m.inertia_1;
  out.inertia_2 = m.inertia_2;
  out.input.body_1 = {BodyType::Vehicle, m.vehicle_1->mass_kg, m.inertia_1.value_kgm2};
  out.input.body_2 = {BodyType::Vehicle, m.vehicle_2->mass_kg, m.inertia_2.value_kgm2};
  out.input.state_1 = m.state_1;
  out.input.state_2 = m.state_2;
  out.input.state_2.r_W_m = r2_W;
  out.input.contact.p_W_m = p_W;

  // The outlines at the impact pose: they check the impact point and, without impact.normal, give
  // the contact plane (Box2D's contact manifold, sim/contact.h). Colliding bodies touch: their
  // undeformed outlines overlap by the crush, so a gap between them is refused, and a small one
  // (the rounding of the positions) is a warning.
  std::optional<ContactGeometry> geometry;
  if (!m.outline_1) out.warnings.push_back("the impact point was not checked against the outlines: " + m.no_outline_reason);
  if (m.outline_1) {
    const vehicle::Outline& o1 = *m.outline_1;
    geometry = contact_geometry(o1, r1_W, psi_1, *m.outline_2, r2_W, psi_2);
    // vehicle::validate_scenario checks the file's centroid_1 on the body; a fit may move it.
    require_point_on_outline(m, o1, sdef);
    out.point_to_overlap_m = distance_to_overlap(*geometry, p_W);
    if (!geometry->in_contact && geometry->separation_m > sdef.gap_error_m) {
      throw InputError(key(m, m.position_2_given ? "motion_2" : "centroid_2"),
                       "the outlines of " + id_1 + " and " + id_2 + " do not touch at the impact pose: they are " +
                           length(geometry->separation_m) + " apart (at most " + tolerance(sdef.gap_error_m) +
                           " is taken as the rounding of the positions); colliding bodies overlap by their crush. Check " +
                           (m.position_2_given ? "[impact.motion_2] position, " : "") +
                           "the headings and centroid_1, centroid_2 (each in its own vehicle's frame, from the CG)");
    }
    if (!out.point_to_overlap_m) {
      out.warnings.push_back("the outlines do not touch at the impact pose (gap " + length(geometry->separation_m) + ")");
    } else if (*out.point_to_overlap_m > sdef.point_overlap_warn_m) {
      out.warnings.push_back("the impact point is " + length(*out.point_to_overlap_m) + " from the overlap of the outlines");
    }
  }

  if (m.normal_in_1_rad) {
    out.input.contact.n_W = geom::to_W(psi_1, geom::direction(*m.normal_in_1_rad));
    out.normal_source = "impact.normal";
  } else if (geometry && geometry->normal_W) {
    out.input.contact.n_W = *geometry->normal_W;
    out.normal_source = "the contact manifold of the outlines (Box2D reference face)";
  } else {
    throw InputError(key(m, "normal"),
                     "missing key: no contact normal: give impact.normal (an angle in vehicle 1's frame, e.g. \"-90 deg\"), "
                     "or outlines that touch at the impact pose (" +
                         (geometry ? std::string("they are ") + length(geometry->separation_m) + " apart"
                                   : m.no_outline_reason) +
                         ")");
  }

  out.def = m.def;
  out.result = solve_impact(out.input, out.def);
  return out;
}

}  // namespace crashfit::sim
