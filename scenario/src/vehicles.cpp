// [[vehicles]], [[vehicles.edrs]] and [vehicles.wheels] (scenario/vehicles.h): each value checked
// where it is read, and the values that constrain each other (mass, axle weights, CG position,
// lengths) checked together.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario/names.h"
#include "sections.h"
#include "vehicle_spec.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 20> kVehicleKeys = {
    "id",         "name",           "weight",           "mass",        "front_axle_weight",
    "rear_axle_weight", "cg_to_front_axle", "length",   "width",       "wheelbase",
    "front_overhang",   "front_bumper_to_cg", "track_front", "track_rear", "cg_height",
    "yaw_inertia",      "edrs",           "wheels",      "outline",     "spec"};
constexpr std::array<std::string_view, 4> kWheelKeys = {"mode", "brake", "steer", "drag"};

// One wheel: "free", "locked", "gone", or { mode = "...", brake = 0.3, steer = "5 deg", drag = 0.1 }.
WheelSpec read_wheel(const Table& wheels, std::string_view name) {
  const toml::node* n = wheels.node->get(name);
  if (n == nullptr) {
    fail_missing(wheels, name, "a wheel state: \"free\", \"locked\", \"gone\", or { mode = \"braked\", brake = 0.3 }");
  }
  WheelSpec w;
  w.where = key_location(wheels, name);
  auto mode_of = [&](const std::string& m, const InputLocation& where) {
    if (const auto mode = parse_name(m, kWheelModes)) return *mode;
    std::vector<std::string> names;
    for (WheelMode mode : kWheelModes) names.emplace_back(scenario::name(mode));
    fail(where, "invalid wheel mode " + quote(m) + ": expected one of " + join_quoted(names));
  };
  if (n->is_string()) {
    w.mode = mode_of(n->as_string()->get(), w.where);
    if (w.mode == WheelMode::Braked) {
      fail(w.where, "a braked wheel needs its brake fraction: write { mode = \"braked\", brake = 0.3 }");
    }
    return w;
  }
  if (!n->is_table()) {
    fail(w.where, "wrong type: expected a wheel state such as \"free\" or { mode = \"braked\", brake = 0.3 }, got " +
                      describe(*n));
  }
  const Table t{n->as_table(), key_path(wheels, name), std::string(name) + " = { ... }", wheels.file};
  check_keys(t, kWheelKeys);
  w.mode = mode_of(req_string(t, "mode", "braked"), key_location(t, "mode"));
  if (t.node->get("brake") != nullptr) {
    if (w.mode != WheelMode::Braked) fail(key_location(t, "brake"), "brake is only read with mode = \"braked\"");
    w.brake_fraction = req_number(t, "brake", "0.3");
    if (!(w.brake_fraction > 0.0 && w.brake_fraction <= 1.0)) {
      fail(key_location(t, "brake"), "brake must lie in (0, 1] (a fraction of the available friction), got " +
                                         number_text(w.brake_fraction));
    }
  } else if (w.mode == WheelMode::Braked) {
    fail_missing(t, "brake", "a bare number in (0, 1] such as 0.3 (a fraction of the available friction)");
  }
  if (auto q = opt_quantity(t, "steer", Dimension::Angle)) {
    if (std::abs(q->si) >= std::numbers::pi / 2) fail(q->where, "steer must lie within ±90 deg, got " + quote(q->text));
    w.steer_rad = q->si;
  }
  if (t.node->get("drag") != nullptr) {
    w.extra_drag = req_number(t, "drag", "0.2");
    if (w.extra_drag < 0.0) fail(key_location(t, "drag"), "drag must be >= 0, got " + number_text(w.extra_drag));
  }
  return w;
}
constexpr std::array<std::string_view, 6> kEdrKeys = {"id", "position", "axes", "mounting_yaw", "dv", "remark"};

EdrSpec read_edr(const Table& t) {
  check_keys(t, kEdrKeys);
  EdrSpec e;
  e.where = table_location(t);
  e.id = req_id(t, "id", "A");
  e.r_BA_m = req_vec2(t, "position", Dimension::Length);
  e.axes = req_enum(t, "axes", kEdrAxes);
  const toml::node* yaw = t.node->get("mounting_yaw");
  if (e.axes == EdrAxes::Module) {
    if (yaw == nullptr) {
      fail(key_location(t, "mounting_yaw"),
           "missing required key \"mounting_yaw\": axes = \"module\" needs the module's mounting yaw (its "
           "x axis measured from the vehicle's x axis towards its y axis), expected " +
               expected_quantity(Dimension::Angle));
    }
    e.mounting_yaw_rad = req_quantity(t, "mounting_yaw", Dimension::Angle).si;
    e.mounting_known = true;
  } else if (yaw != nullptr) {
    // A reading already in vehicle axes is not rotated; the module's orientation still matters to
    // an EDR error model and position uncertainty that act along the module's own axes.
    e.mounting_yaw_rad = req_quantity(t, "mounting_yaw", Dimension::Angle).si;
    e.mounting_known = true;
  }
  if (t.node->get("dv") == nullptr) {
    fail(key_location(t, "dv"), "missing EDR reading: EDR " + quote(e.id) + " needs dv, the recorded Δv, " +
                                    expected_vec2(Dimension::Speed));
  }
  e.dv_reading_mps = req_vec2(t, "dv", Dimension::Speed);
  e.remark = opt_string(t, "remark", "In trunk near impulse").value_or("");
  // x_B = cos·x_m − sin·y_m, y_B = sin·x_m + cos·y_m: the module's axes are B's axes yawed by
  // mounting_yaw; a reading in vehicle axes is taken as it is.
  const double yaw_reading = e.axes == EdrAxes::Module ? e.mounting_yaw_rad : 0.0;
  e.dv_A_B_mps = geom::rotate(geom::rot(yaw_reading), e.dv_reading_mps);
  return e;
}

// Mass, axle weights and the CG position, which constrain each other.
void read_mass_and_cg(const Table& t, VehicleSpec& v, const Quantity& wheelbase) {
  const auto weight = opt_positive_quantity(t, "weight", Dimension::Force, "weight");
  const auto mass = opt_positive_quantity(t, "mass", Dimension::Mass, "mass");
  if (weight && mass) {
    fail(mass->where, "both weight " + quote(weight->text) + " and mass " + quote(mass->text) +
                          " given: give exactly one of them");
  }
  const auto front = opt_positive_quantity(t, "front_axle_weight", Dimension::Force, "front_axle_weight");
  const auto rear = opt_positive_quantity(t, "rear_axle_weight", Dimension::Force, "rear_axle_weight");
  const auto cg = opt_quantity(t, "cg_to_front_axle", Dimension::Length);
  if (front.has_value() != rear.has_value()) {
    const Quantity& given = front ? *front : *rear;
    const std::string missing = front ? "rear_axle_weight" : "front_axle_weight";
    fail(given.where, "axle weights come in pairs: " + given.where.key + " = " + quote(given.text) +
                          " is given but " + missing + " is missing (or give cg_to_front_axle instead)");
  }
  const bool axles = front.has_value();
  if (!weight && !mass && !axles) {
    fail(table_location(t), "missing mass in " + t.header +
                                ": give weight (such as \"2832 lbf\") or mass (such as "
                                "\"1284.6 kg\"), or both axle weights");
  }
  if (axles && cg) {
    fail(cg->where, "both the axle weights and cg_to_front_axle = " + quote(cg->text) +
                        " given: the CG position comes from exactly one of them");
  }
  if (!axles && !cg) {
    fail(table_location(t),
         "missing CG position in " + t.header +
             ": give front_axle_weight and rear_axle_weight (such as \"1806 lbf\" and \"1026 "
             "lbf\"), or cg_to_front_axle (such as \"38.76 in\")");
  }

  if (weight) {
    v.mass_kg = weight->si / geom::kStandardGravity_mps2;
  } else if (mass) {
    v.mass_kg = mass->si;
  } else {
    v.mass_kg = (front->si + rear->si) / geom::kStandardGravity_mps2;
  }

  if (axles) {
    const double sum_N = front->si + rear->si;
    const double mass_from_axles = sum_N / geom::kStandardGravity_mps2;
    if ((weight || mass) && std::abs(mass_from_axles - v.mass_kg) > 0.01 * v.mass_kg) {
      const Quantity& total = weight ? *weight : *mass;
      fail(front->where, "inconsistent axle weights: front_axle_weight " + quote(front->text) +
                             " + rear_axle_weight " + quote(rear->text) + " differ from " +
                             (weight ? "weight " : "mass ") + quote(total.text) + " by " +
                             percent_text(std::abs(mass_from_axles - v.mass_kg) / v.mass_kg) +
                             "; they must agree within 1 %");
    }
    v.front_axle_weight_N = front->si;
    v.rear_axle_weight_N = rear->si;
    v.cg_to_front_axle_m = wheelbase.si * rear->si / sum_N;  // a = WB·W_rear/W
  } else {
    if (!(cg->si >= 0.0 && cg->si <= wheelbase.si)) {
      fail(cg->where, "CG outside the wheelbase: cg_to_front_axle " + quote(cg->text) +
                          " must lie between 0 and the wheelbase " + quote(wheelbase.text));
    }
    v.cg_to_front_axle_m = cg->si;
  }
}


}  // namespace

std::optional<SpecProvenance> fill_from_spec(const Table& t, toml::table& node, const specs::SpecTable& table) {
  if (t.node->get("spec") == nullptr) return std::nullopt;
  check_keys(t, kVehicleKeys);
  const std::string id = req_id(t, "spec", "V162");
  SpecFill fill = spec_fill(table, id, [&](std::string_view k) { return t.node->get(k) != nullptr; }, key_location(t, "spec"));
  for (const auto& [key, text] : fill.values) node.insert(key, text);
  return std::move(fill.provenance);
}

VehicleSpec read_vehicle(const Table& t) {
  check_keys(t, kVehicleKeys);
  VehicleSpec v;
  v.where = table_location(t);
  v.id = req_id(t, "id", "chevy");
  v.name = req_text(t, "name", "1998 Chevrolet Malibu LS");

  const Quantity length = positive_quantity(t, "length", Dimension::Length, "length");
  const Quantity wheelbase = positive_quantity(t, "wheelbase", Dimension::Length, "wheelbase");
  if (!(wheelbase.si < length.si)) {
    fail(wheelbase.where,
         "wheelbase " + quote(wheelbase.text) + " must be shorter than the length " + quote(length.text));
  }
  v.length_m = length.si;
  v.wheelbase_m = wheelbase.si;
  read_mass_and_cg(t, v, wheelbase);

  const auto overhang = opt_positive_quantity(t, "front_overhang", Dimension::Length, "front_overhang");
  const auto fb = opt_positive_quantity(t, "front_bumper_to_cg", Dimension::Length, "front_bumper_to_cg");
  if (overhang && fb) {
    fail(fb->where, "both front_overhang " + quote(overhang->text) + " and front_bumper_to_cg " +
                        quote(fb->text) + " given: give at most one of them");
  }
  if (overhang || fb) {
    const Quantity& given = overhang ? *overhang : *fb;
    const double fb_m = overhang ? overhang->si + v.cg_to_front_axle_m : fb->si;
    if (!(fb_m < length.si)) {
      fail(given.where, "the front bumper is not within the vehicle: front bumper to CG (from " +
                            given.where.key + " " + quote(given.text) + ") must be less than the length " +
                            quote(length.text));
    }
    // The axles lie between the bumpers: a front bumper behind the front axle, or a rear bumper
    // ahead of the rear axle, is a typing error in one of the lengths.
    if (!(fb_m > v.cg_to_front_axle_m)) {
      fail(given.where,
           "front_bumper_to_cg " + quote(given.text) +
               " puts the front bumper behind the front axle: it must exceed the CG-to-front-axle "
               "distance");
    }
    if (!(length.si - fb_m > wheelbase.si - v.cg_to_front_axle_m)) {
      fail(given.where, given.where.key + " " + quote(given.text) + " with length " + quote(length.text) +
                            " puts the rear bumper ahead of the rear axle");
    }
    v.front_bumper_to_cg_m = fb_m;
  }

  const auto width = opt_positive_quantity(t, "width", Dimension::Length, "width");
  if (width) v.width_m = width->si;
  for (const std::string_view key : {"track_front", "track_rear"}) {
    const auto track = opt_positive_quantity(t, key, Dimension::Length, key);
    if (!track) continue;
    if (width && track->si > width->si) {
      fail(track->where,
           std::string(key) + " " + quote(track->text) + " must not exceed the width " + quote(width->text));
    }
    (key == "track_front" ? v.track_front_m : v.track_rear_m) = track->si;
  }
  const auto h = opt_positive_quantity(t, "cg_height", Dimension::Length, "cg_height");
  if (h) v.cg_height_m = h->si;
  if (t.node->get("outline") != nullptr) {
    v.outline_B_m = req_polygon(t, "outline");
    v.outline_where = key_location(t, "outline");
  }

  const toml::node* inertia = t.node->get("yaw_inertia");
  if (inertia == nullptr) {
    fail_missing(t, "yaw_inertia",
                 expected_quantity(Dimension::YawInertia) +
                     ", or the string \"estimate\" to use I = 0.1478·m·OL·WB (MacInnis et al.)");
  }
  if (!(inertia->is_string() && inertia->as_string()->get() == "estimate")) {
    v.yaw_inertia_kgm2 = positive_quantity(t, "yaw_inertia", Dimension::YawInertia, "yaw_inertia").si;
  }

  for (const Table& et : array_of_tables(t, "edrs", "[[vehicles.edrs]]", kMaxEdrsPerVehicle)) {
    EdrSpec e = read_edr(et);
    for (const EdrSpec& other : v.edrs) {
      if (other.id == e.id) {
        fail(key_location(et, "id"), "duplicate EDR id " + quote(e.id) + " in vehicle " + quote(v.id) +
                                         ": already used at line " + std::to_string(other.where.line) +
                                         "; EDR ids must be unique within a vehicle");
      }
    }
    v.edrs.push_back(std::move(e));
  }
  if (auto wt = opt_table(t, "wheels", "[vehicles.wheels]")) {
    check_keys(*wt, kWheelNames);
    std::array<WheelSpec, 4> wheels;
    for (std::size_t i = 0; i < 4; ++i) wheels[i] = read_wheel(*wt, kWheelNames[i]);
    v.wheels = wheels;
  }
  return v;
}

std::string req_vehicle_ref(const Table& t, std::string_view key, const Scenario& s) {
  const std::string id = req_string(t, key, s.vehicles.front().id);
  if (find_vehicle(s, id) != nullptr) return id;
  std::vector<std::string> ids;
  for (const VehicleSpec& v : s.vehicles) ids.push_back(v.id);
  std::string message = "unknown vehicle " + quote(id) +
                        ": expected the id of a [[vehicles]] entry, one of " + join_quoted(ids);
  const std::string suggestion = closest(id, ids);
  if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
  fail(key_location(t, key), message);
}

}  // namespace crashfit::scenario::detail
