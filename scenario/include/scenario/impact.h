#pragma once
// [impact] of a scenario file (docs/scenario-format.md): the two vehicles (or the vehicle and a
// fixed object), the impulse centroids, restitution, the impulse model's choices and the pre-impact
// motions, in SI, in the frames of CONVENTIONS.md.
#include <optional>
#include <string>
#include <vector>

#include "geom/frames.h"
#include "scenario/choices.h"
#include "units/input_error.h"

namespace crashfit::scenario {

using geom::Vec2;

struct MotionSpec {
  std::optional<Vec2> position_W_m;  // CG; may be left out for vehicle 2, which is then placed so
                                     // that its impulse centroid coincides with vehicle 1's
  double heading_rad = 0.0;          // ψ, from X towards Y
  Vec2 v_W_mps = Vec2::Zero();       // from `speed` (along the heading) or `velocity` [X, Y]
  double yaw_rate_radps = 0.0;       // positive clockwise seen from above
  InputLocation where;
};

// An impulse centroid taken from one of the vehicle's crush profiles (evidence.crush, by label).
struct CrushReference {
  std::string label;
  CrushPoint point = CrushPoint::MaxCrush;
  InputLocation where;
};

// The kind of a fixed object an impact may be with ([impact.object] kind).
enum class FixedObjectKind {
  Wall,     // "wall": a rigid wall, the infinite line through two points; the vehicle is on its
            // CG's side of it
  Pole,     // "pole": a rigid circle (pole, tree) of given diameter
  Polygon,  // "polygon": a rigid convex polygon, given or a [[road.obstacles]] entry
};

// A fixed object of an impact ([impact.object]): infinite mass and yaw inertia, at rest, never
// moving (sim/impulse.h BodyType::FixedObstacle). Earth frame W; only the fields of its kind are
// read.
struct FixedObjectSpec {
  std::string name;  // e.g. "rigid barrier"; used in the reports
  FixedObjectKind kind = FixedObjectKind::Wall;
  Vec2 a_W_m = Vec2::Zero();       // Wall: two distinct points of the face line
  Vec2 b_W_m = Vec2::Zero();
  Vec2 center_W_m = Vec2::Zero();  // Pole: centre
  double diameter_m = 0.0;         // Pole: diameter > 0
  std::vector<Vec2> polygon_W_m;   // Polygon: >= 3 vertices (the file's or the obstacle's)
  std::string obstacle;            // Polygon: the [[road.obstacles]] name it was taken from, or ""
  InputLocation where;             // the [impact.object] table
};

// The impact: what the paper's closed-form correction needs (eqs. 61-105) and, optionally, what the
// impulse-momentum model needs (pre-impact motion, normal, model).
struct ImpactSpec {
  std::string vehicle_1;  // ids of the two vehicles
  std::string vehicle_2;  // "" when the impact is with a fixed object (`object`)
  // The fixed object the vehicle hits in place of vehicle_2 ([impact.object]); nullopt for an
  // impact of two vehicles. With an object there is no vehicle_2, centroid_2, heading_2_in_1,
  // motion_2, at_rest or departure: the paper's EDR correction (two vehicles) does not apply.
  std::optional<FixedObjectSpec> object;
  // With an object, centroid_1 may be left out: the impact stage then takes the impact point from
  // the overlap of vehicle 1's outline with the object (sim/fixed_object.h) and r_1P_m stays 0 here.
  bool centroid_1_given = true;
  // Impulse centroid P in each vehicle's frame, from its CG. When the file takes it from a crush
  // profile (centroid_k = { crush = "...", point = "..." }), the value is filled by
  // vehicle::resolve_impulse_centroids and centroids_resolved says whether that has happened.
  Vec2 r_1P_m = Vec2::Zero();
  Vec2 r_2P_m = Vec2::Zero();
  std::optional<CrushReference> centroid_1_crush;
  std::optional<CrushReference> centroid_2_crush;
  bool centroids_resolved = true;
  // Vehicle 2's heading minus vehicle 1's (Appendix 2's θ2). Given, or derived from the two
  // motions' headings (and then checked against them when both are given).
  double heading_2_in_1_rad = 0.0;
  double restitution = 0.0;  // ε of eq. (98) / e of the impulse model, dimensionless, in [0, 1]
  // Id of a vehicle (vehicle_1 or vehicle_2) known to be stationary at impact, which resolves the
  // closing-velocity ambiguity of the paper's Appendix 1; nullopt when neither is known to be.
  std::optional<std::string> at_rest;
  // Departure directions (Appendix 1): the direction of vehicle k's CG velocity just after the
  // impact, measured from that vehicle's own x axis at impact towards its y axis.
  std::optional<double> departure_1_rad;
  std::optional<double> departure_2_rad;
  // The impulse model (`crashfit impact`); all optional here, required by that stage.
  std::optional<ImpactModel> model;
  std::optional<double> impulse_ratio;    // P_t/P_n, model "ratio" only
  std::optional<double> friction_cap;     // inter-vehicle friction μ; +inf for `friction = "none"`
  std::optional<double> normal_in_1_rad;  // direction of the normal impulse on vehicle 1, in
                                          // vehicle 1's frame; nullopt: from the outlines' contact
  std::optional<MotionSpec> motion_1;
  std::optional<MotionSpec> motion_2;
  InputLocation where;
};

}  // namespace crashfit::scenario
