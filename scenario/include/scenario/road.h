#pragma once
// [road] of a scenario file (docs/scenario-format.md): the tire-road friction, its zones and the
// fixed obstacles, polygons in the earth frame W.
#include <string>
#include <vector>

#include "geom/frames.h"
#include "units/input_error.h"

namespace crashfit::scenario {

using geom::Vec2;

// A region of the road with its own friction (grass, gravel), a polygon in the earth frame.
struct FrictionZoneSpec {
  std::string name;
  double friction = 0.0;              // tire-road μ inside the zone
  std::vector<Vec2> polygon_W_m;      // >= 3 vertices, earth frame
  InputLocation where;
};

// A fixed obstacle (a wall, a pole), a polygon in the earth frame.
struct ObstacleSpec {
  std::string name;
  std::vector<Vec2> polygon_W_m;
  InputLocation where;
};

struct RoadSpec {
  double friction = 0.0;  // tire-road μ outside every zone
  std::vector<FrictionZoneSpec> zones;  // a later zone wins where zones overlap
  std::vector<ObstacleSpec> obstacles;
  InputLocation where;
};

}  // namespace crashfit::scenario
