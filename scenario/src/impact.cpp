// [impact] (scenario/impact.h): the two vehicles, or a vehicle and a fixed object, the impulse
// centroids, the impulse model's keys and the pre-impact motions.
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "scenario/names.h"
#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 16> kImpactKeys = {
    "vehicle_1",   "vehicle_2",   "centroid_1",  "centroid_2", "heading_2_in_1", "restitution",
    "at_rest",     "departure_1", "departure_2", "model",      "impulse_ratio",  "friction",
    "normal",      "motion_1",    "motion_2",    "object"};
constexpr std::array<std::string_view, 7> kObjectKeys = {"name", "kind", "line", "center", "diameter", "polygon",
                                                         "obstacle"};
constexpr std::array<std::string_view, 5> kMotionKeys = {"position", "heading", "speed", "velocity", "yaw_rate"};
constexpr std::array<std::string_view, 2> kCrushRefKeys = {"crush", "point"};

// An impulse centroid: a vehicle-frame 2-vector, or { crush = "<label>", point = "max_crush" |
// "centroid" } naming one of the vehicle's crush profiles (checked once the evidence is read).
void read_centroid(const Table& t, std::string_view key, Vec2& r_P, std::optional<CrushReference>& ref) {
  const toml::node* n = t.node->get(key);
  if (n != nullptr && n->is_table()) {
    const Table rt{n->as_table(), key_path(t, key), std::string(key) + " = { crush = ..., point = ... }", t.file};
    check_keys(rt, kCrushRefKeys);
    CrushReference c;
    c.where = key_location(t, key);
    c.label = req_text(rt, "crush", "contact damage only");
    c.point = req_enum(rt, "point", kCrushPoints);
    ref = c;
    return;
  }
  if (n != nullptr && !n->is_array()) {
    fail(key_location(t, key), "wrong type: expected " + expected_vec2(Dimension::Length) +
                                   " or a crush reference { crush = \"<label>\", point = \"max_crush\" }, got " +
                                   describe(*n));
  }
  r_P = req_vec2(t, key, Dimension::Length);
}

MotionSpec read_motion(const Table& t, bool position_required) {
  check_keys(t, kMotionKeys);
  MotionSpec m;
  m.where = table_location(t);
  m.position_W_m = position_required ? req_vec2(t, "position", Dimension::Length)
                                     : opt_vec2(t, "position", Dimension::Length);
  m.heading_rad = req_quantity(t, "heading", Dimension::Angle).si;
  const auto speed = opt_quantity(t, "speed", Dimension::Speed);
  const auto velocity = opt_vec2(t, "velocity", Dimension::Speed);
  if (speed && velocity) {
    fail(key_location(t, "velocity"), "both speed and velocity are given: expected one of them (speed along the "
                                      "heading, or velocity = [X, Y] in the earth frame)");
  }
  if (!speed && !velocity) {
    fail_missing(t, "speed", "a speed along the heading such as \"27 mph\", or velocity = [\"X\", \"Y\"]");
  }
  if (speed) {
    require_non_negative(*speed, "speed");
    m.v_W_mps = speed->si * geom::direction(m.heading_rad);
  } else {
    m.v_W_mps = *velocity;
  }
  m.yaw_rate_radps = req_quantity(t, "yaw_rate", Dimension::AngularRate).si;
  return m;
}


// The impulse model's keys, the same for two vehicles and for a fixed object: restitution, model,
// impulse_ratio, friction, normal.
void read_impulse_model(const Table& t, ImpactSpec& im) {
  im.restitution = req_number(t, "restitution", "0.15");
  if (!(im.restitution >= 0.0 && im.restitution <= 1.0)) {
    fail(key_location(t, "restitution"),
         "restitution must lie in [0, 1], got " + number_text(im.restitution));
  }
  if (t.node->get("model") != nullptr) {
    im.model = req_enum(t, "model", kImpactModels);
  }
  if (t.node->get("impulse_ratio") != nullptr) {
    if (im.model != ImpactModel::GivenRatio) {
      fail(key_location(t, "impulse_ratio"), "impulse_ratio is only read with model = \"ratio\"");
    }
    im.impulse_ratio = req_number(t, "impulse_ratio", "0.3");
  } else if (im.model == ImpactModel::GivenRatio) {
    fail_missing(t, "impulse_ratio", "a bare number P_t/P_n such as 0.3 (model = \"ratio\")");
  }
  if (const toml::node* f = t.node->get("friction")) {
    if (f->is_string() && f->as_string()->get() == "none") {
      im.friction_cap = std::numeric_limits<double>::infinity();
    } else if (f->is_string()) {
      fail(key_location(t, "friction"), "invalid value " + quote(f->as_string()->get()) +
                                            ": expected a bare number >= 0 such as 0.6, or \"none\" for no cap");
    } else {
      const double mu = req_number(t, "friction", "0.6");
      if (mu < 0.0) fail(key_location(t, "friction"), "friction must be >= 0, got " + number_text(mu));
      im.friction_cap = mu;
    }
  }
  if (auto q = opt_quantity(t, "normal", Dimension::Angle)) im.normal_in_1_rad = q->si;
}

// [impact.object]: a wall (two points of its face line), a pole (centre and diameter) or a convex
// polygon (given, or the name of a [[road.obstacles]] entry, resolved once [road] is read).
FixedObjectSpec read_object(const Table& t) {
  check_keys(t, kObjectKeys);
  FixedObjectSpec o;
  o.where = table_location(t);
  o.name = req_text(t, "name", "rigid barrier");
  o.kind = req_enum(t, "kind", kFixedObjectKinds);
  const std::string_view kind = name(o.kind);
  // Each kind reads its own keys; another kind's key is a mistake to point out, not to ignore.
  const std::array<std::pair<std::string_view, FixedObjectKind>, 5> own = {
      {{"line", FixedObjectKind::Wall},
       {"center", FixedObjectKind::Pole},
       {"diameter", FixedObjectKind::Pole},
       {"polygon", FixedObjectKind::Polygon},
       {"obstacle", FixedObjectKind::Polygon}}};
  for (const auto& [k, of] : own) {
    if (t.node->get(k) != nullptr && of != o.kind) {
      fail(key_location(t, k), std::string(k) + " is not read for kind = " + quote(kind) +
                                   ": a wall takes line, a pole center and diameter, a polygon polygon or obstacle");
    }
  }
  switch (o.kind) {
    case FixedObjectKind::Wall: {
      const toml::node* n = t.node->get("line");
      if (n == nullptr) fail_missing(t, "line", "two [x, y] points of the wall's face such as [[\"0 m\", \"0 m\"], [\"0 m\", \"10 m\"]]");
      const toml::array* a = n->as_array();
      if (a == nullptr || a->size() != 2) {
        fail(key_location(t, "line"), "expected two [x, y] points of the wall's face, got " +
                                          (a == nullptr ? describe(*n) : "an array of " + std::to_string(a->size())));
      }
      Vec2 p[2];
      for (std::size_t i = 0; i < 2; ++i) p[i] = req_point(t, (*a)[i], "line", i);
      if ((p[1] - p[0]).norm() < 1e-3) {
        fail(key_location(t, "line"), "the two points of the wall's line are " + number_text((p[1] - p[0]).norm()) +
                                          " m apart: expected two distinct points (at least 1 mm apart)");
      }
      o.a_W_m = p[0];
      o.b_W_m = p[1];
      break;
    }
    case FixedObjectKind::Pole: {
      o.center_W_m = req_vec2(t, "center", Dimension::Length);
      const Quantity d = req_quantity(t, "diameter", Dimension::Length);
      require_positive(d, "diameter");
      o.diameter_m = d.si;
      break;
    }
    case FixedObjectKind::Polygon: {
      const bool given = t.node->get("polygon") != nullptr, named = t.node->get("obstacle") != nullptr;
      if (given == named) {
        fail(key_location(t, given ? "obstacle" : "polygon"),
             given ? "both polygon and obstacle are given: expected one of them"
                   : "missing key: a polygon object needs polygon = [[x, y], ...] (earth frame) or obstacle = \"<name of a "
                     "[[road.obstacles]] entry>\"");
      }
      if (given) o.polygon_W_m = req_polygon(t, "polygon");
      if (named) o.obstacle = req_text(t, "obstacle", "bridge pier");
      break;
    }
  }
  return o;
}

// The keys that name the second vehicle's side of the impact; none of them is read with an object.
constexpr std::array<std::string_view, 7> kSecondVehicleKeys = {"vehicle_2",   "centroid_2",  "heading_2_in_1", "motion_2",
                                                                "departure_1", "departure_2", "at_rest"};

}  // namespace

ImpactSpec read_impact(const Table& t, const Scenario& s) {
  check_keys(t, kImpactKeys);
  ImpactSpec im;
  im.where = table_location(t);
  im.vehicle_1 = req_vehicle_ref(t, "vehicle_1", s);
  if (auto ot = opt_table(t, "object", "[impact.object]")) {
    for (std::string_view k : kSecondVehicleKeys) {
      if (t.node->get(k) != nullptr) {
        fail(key_location(t, k), std::string(k) +
                                     " is not read with [impact.object]: an impact with a fixed object has one vehicle "
                                     "(vehicle_1, centroid_1, motion_1) and the object");
      }
    }
    im.object = read_object(*ot);
    im.centroid_1_given = t.node->get("centroid_1") != nullptr;
    if (im.centroid_1_given) read_centroid(t, "centroid_1", im.r_1P_m, im.centroid_1_crush);
    im.centroids_resolved = !im.centroid_1_crush;
    read_impulse_model(t, im);
    if (auto mt = opt_table(t, "motion_1", "[impact.motion_1]")) im.motion_1 = read_motion(*mt, true);
    return im;
  }
  im.vehicle_2 = req_vehicle_ref(t, "vehicle_2", s);
  if (im.vehicle_1 == im.vehicle_2) {
    fail(key_location(t, "vehicle_2"),
         "vehicle_2 " + quote(im.vehicle_2) +
             " is the same as vehicle_1: an impact needs two different vehicles");
  }
  read_centroid(t, "centroid_1", im.r_1P_m, im.centroid_1_crush);
  read_centroid(t, "centroid_2", im.r_2P_m, im.centroid_2_crush);
  im.centroids_resolved = !im.centroid_1_crush && !im.centroid_2_crush;
  read_impulse_model(t, im);
  if (t.node->get("at_rest") != nullptr) {
    const std::string id = req_vehicle_ref(t, "at_rest", s);
    if (id != im.vehicle_1 && id != im.vehicle_2) {
      fail(key_location(t, "at_rest"), "at_rest " + quote(id) + " is not in the impact: expected vehicle_1 " +
                                           quote(im.vehicle_1) + " or vehicle_2 " + quote(im.vehicle_2));
    }
    im.at_rest = id;
  }
  if (auto q = opt_quantity(t, "departure_1", Dimension::Angle)) im.departure_1_rad = q->si;
  if (auto q = opt_quantity(t, "departure_2", Dimension::Angle)) im.departure_2_rad = q->si;

  if (auto mt = opt_table(t, "motion_1", "[impact.motion_1]")) im.motion_1 = read_motion(*mt, true);
  if (auto mt = opt_table(t, "motion_2", "[impact.motion_2]")) im.motion_2 = read_motion(*mt, false);

  // The relative heading: given, from the two motions, or both (then they must agree).
  const auto given = opt_quantity(t, "heading_2_in_1", Dimension::Angle);
  if (im.motion_1 && im.motion_2) {
    const double derived = im.motion_2->heading_rad - im.motion_1->heading_rad;
    if (given && std::abs(std::remainder(given->si - derived, 2.0 * std::numbers::pi)) > 0.5 * std::numbers::pi / 180.0) {
      fail(key_location(t, "heading_2_in_1"),
           "heading_2_in_1 " + quote(given->text) + " disagrees with the motions' headings (motion_2.heading - "
           "motion_1.heading = " + number_text(derived * 180.0 / std::numbers::pi) + " deg) by more than 0.5 deg");
    }
    im.heading_2_in_1_rad = given ? given->si : derived;
  } else if (given) {
    im.heading_2_in_1_rad = given->si;
  } else {
    fail_missing(t, "heading_2_in_1",
                 expected_quantity(Dimension::Angle) + " (or both [impact.motion_1] and [impact.motion_2] with headings)");
  }
  return im;
}

void check_crush_reference(const std::optional<CrushReference>& ref, const std::string& vehicle, const Scenario& s) {
  if (!ref) return;
  std::vector<std::string> labels;
  for (const auto& c : s.evidence.crush_profiles) {
    if (c.vehicle != vehicle) continue;
    if (c.label == ref->label) return;
    labels.push_back(c.label);
  }
  fail(ref->where, "no crush profile labelled " + quote(ref->label) + " on vehicle " + quote(vehicle) +
                       (labels.empty() ? std::string(": it has no [[evidence.crush]] entries")
                                       : ": expected one of " + join_quoted(labels)));
}

}  // namespace crashfit::scenario::detail
