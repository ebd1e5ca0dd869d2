#include "sim/rest_difference.h"

#include "geom/angle.h"

namespace crashfit::sim {

RestDifference rest_difference(const TrajectoryResult& r, const scenario::RestEvidence& e) {
  RestDifference d;
  if (e.position_W_m) d.offset_W_m = Vec2(r.rest_position_W_m - *e.position_W_m);
  if (e.heading_rad) d.heading_rad = geom::wrap_angle(r.rest_heading_rad - *e.heading_rad);
  if (e.cg_displacement_m) d.displacement_m = r.cg_displacement_m - *e.cg_displacement_m;
  if (e.rotation_rad) d.rotation_rad = r.total_rotation_rad - *e.rotation_rad;
  return d;
}

}  // namespace crashfit::sim
