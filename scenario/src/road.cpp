// [road] (scenario/road.h): the friction outside every zone, the friction zones and the obstacles.
#include <utility>

#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 3> kRoadKeys = {"friction", "zones", "obstacles"};
constexpr std::array<std::string_view, 3> kZoneKeys = {"name", "friction", "polygon"};
constexpr std::array<std::string_view, 2> kObstacleKeys = {"name", "polygon"};

double friction_value(const Table& t, std::string_view key) {
  const double mu = req_number(t, key, "0.75");
  if (!(mu > 0.0 && mu <= 2.0)) {
    fail(key_location(t, key), std::string(key) + " must lie in (0, 2] (a tire-road friction coefficient), got " +
                                   number_text(mu));
  }
  return mu;
}


}  // namespace

RoadDef read_road(const Table& t) {
  check_keys(t, kRoadKeys);
  RoadDef r;
  r.where = table_location(t);
  r.friction = friction_value(t, "friction");
  for (const Table& zt : array_of_tables(t, "zones", "[[road.zones]]", kMaxRoadPolygons)) {
    check_keys(zt, kZoneKeys);
    FrictionZoneDef z;
    z.where = table_location(zt);
    z.name = req_text(zt, "name", "grass verge");
    z.friction = friction_value(zt, "friction");
    z.polygon_W_m = req_polygon(zt, "polygon");
    r.zones.push_back(std::move(z));
  }
  for (const Table& ot : array_of_tables(t, "obstacles", "[[road.obstacles]]", kMaxRoadPolygons)) {
    check_keys(ot, kObstacleKeys);
    ObstacleDef o;
    o.where = table_location(ot);
    o.name = req_text(ot, "name", "utility pole");
    o.polygon_W_m = req_polygon(ot, "polygon");
    r.obstacles.push_back(std::move(o));
  }
  return r;
}

}  // namespace crashfit::scenario::detail
