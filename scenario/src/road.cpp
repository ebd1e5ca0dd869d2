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

RoadSpec read_road(const Table& t) {
  check_keys(t, kRoadKeys);
  RoadSpec r;
  r.where = table_location(t);
  r.friction = friction_value(t, "friction");
  read_each(t, "zones", "[[road.zones]]", kMaxRoadPolygons, kZoneKeys, r.zones, [&](const Table& zt, FrictionZoneSpec& z) {
    z.name = req_text(zt, "name", "grass verge");
    z.friction = friction_value(zt, "friction");
    z.polygon_W_m = req_polygon(zt, "polygon");
  });
  read_each(t, "obstacles", "[[road.obstacles]]", kMaxRoadPolygons, kObstacleKeys, r.obstacles, [&](const Table& ot, ObstacleSpec& o) {
    o.name = req_text(ot, "name", "utility pole");
    o.polygon_W_m = req_polygon(ot, "polygon");
  });
  return r;
}

}  // namespace crashfit::scenario::detail
