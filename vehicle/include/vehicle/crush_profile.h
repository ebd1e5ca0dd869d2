#pragma once
// Where the impulse acts, from a measured crush profile: the point of maximum crush and the
// centroid of the crushed area, both in the vehicle frame (the paper's Table 2; the issue's
// "impulse centroid" choices).
#include <Eigen/Core>

#include "scenario/scenario.h"

namespace crashfit::vehicle {

struct CrushGeometry {
  Eigen::Vector2d max_crush_B_m = Eigen::Vector2d::Zero();  // the deepest station, on the crushed surface
  Eigen::Vector2d centroid_B_m = Eigen::Vector2d::Zero();   // area centroid of the crushed region
  double area_m2 = 0.0;                                      // crushed plan-view area
};

// The crushed region lies between the undamaged surface (y = ±W/2 for a side, x = front or rear
// bumper for an end) and the crushed surface, which is taken as piecewise linear between the n
// equally spaced stations C1..Cn (C1 at D − L/2). Throws InputError (naming the profile) if the
// vehicle lacks the dimension the side needs: the width for a side, the front-bumper position for
// an end.
CrushGeometry crush_geometry(const scenario::CrushProfileEvidence& profile,
                             const scenario::VehicleSpec& vehicle);

// The point of g that `point` names.
Eigen::Vector2d crush_point(const CrushGeometry& g, scenario::CrushPoint point);

// Fills impact.r_1P_m / r_2P_m for centroids the file takes from a crush profile
// (centroid_k = { crush = "...", point = "max_crush" | "centroid" }) and sets
// centroids_resolved. Every stage that uses the impulse centroids runs on a resolved scenario.
void resolve_impulse_centroids(scenario::Scenario& s);

}  // namespace crashfit::vehicle
