#pragma once
// Internal to vehicle/: what the physical checks of vehicle/validation.h share. The messages
// (values as the file writes them, limits in the unit the file wrote the value in), the body of a
// vehicle as far as the file gives it (validation_body.cpp), and the checks of the impact section
// against the others (validation_impact.cpp); validation.cpp checks each vehicle and runs them all.
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "units/units.h"
#include "vehicle/outline.h"
#include "vehicle/validation.h"

namespace crashfit::vehicle::checks {

using scenario::Scenario;
using scenario::VehicleSpec;
using units::Dimension;

// ---------------------------------------------------------------------------------------------
// Messages: values as the file writes them, and limits in the unit the file wrote the value in.

struct Messages {
  const Scenario& s;
  // The file's values, read once, when a message or a unit first needs them.
  mutable std::optional<std::map<std::string, scenario::WrittenValue>> values;

  const scenario::WrittenValue* find(const std::string& key) const {
    if (!values) values = scenario::written_values(s);
    const auto it = values->find(key);
    return it == values->end() ? nullptr : &it->second;
  }
  // The location of `key` (a dotted path), on the value's own line when the file has it.
  InputLocation at(const std::string& key, int fallback_line) const {
    const auto* w = find(key);
    return {s.file, w ? w->line : fallback_line, key};
  }
  // `["-7.80 ft", "-1.50 ft"]`, or the SI value in `unit` for a scenario built in code.
  std::string written(const std::string& key, const std::string& fallback) const {
    const auto* w = find(key);
    return w ? w->text : fallback;
  }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  // The unit `key` is written in when it is one of dimension `d`, else `otherwise`.
  std::string unit(const std::string& key, Dimension d, std::string_view otherwise) const {
    const auto* w = find(key);
    double factor = 0;
    Dimension found = Dimension::Dimensionless;
    if (w && !w->unit.empty() && units::lookup_unit(w->unit, factor, found) && found == d) return w->unit;
    return std::string(otherwise);
  }
  std::string body_unit(const std::string& key) const {
    return unit(key, Dimension::Length, units::body_length_unit(s.display));
  }
  std::string ground_unit(const std::string& key) const {
    return unit(key, Dimension::Length, units::display_unit(Dimension::Length, s.display));
  }
  [[noreturn]] void fail(const InputLocation& where, const std::string& message) const {
    throw InputError(where, message);
  }
};

inline std::string q(double si, const std::string& unit) { return units::format_quantity(si, unit); }
inline std::string num(double si, const std::string& unit) { return units::format_number(units::from_si(si, unit)); }
inline std::string quoted(const std::string& s) { return "\"" + s + "\""; }
// "(-7.8, -1.5 ft)": a point of the vehicle frame in `unit`, for messages.
std::string point_text(const Vec2& p, const std::string& unit);

// ---------------------------------------------------------------------------------------------
// The body of a vehicle

struct Body {
  // The bumpers along x from the CG: exact with the front bumper position, else the widest span
  // the axles allow (front bumper ahead of the front axle, rear bumper behind the rear axle).
  double front_m = 0, rear_m = 0;
  bool x_exact = false;
  std::optional<double> half_width_m;
  std::optional<Outline> outline;  // the polygon, or the rectangle when width and bumper are known
  bool polygon = false;
};

Body body_of(const VehicleSpec& v);

// Signed distances of p from the outline's edge lines, positive inside (the winding of outline.h).
double depth_in(const Outline& o, const Vec2& p);

// Distance of p outside a convex outline (0 inside).
double distance_outside(const Outline& o, const Vec2& p);

// The radius of the largest circle inside a convex outline (the depth of its deepest point): the
// linear programme max t subject to depth of x from every edge line >= t, whose optimum lies where
// three of the constraints meet.
double inradius(const Outline& o);

// "x from -9.437 to 6.397 ft and y from -2.833 to 2.833 ft" (the body as known), for messages.
std::string span_text(const Body& b, const std::string& unit);

// How far p lies outside the body as far as it is known (0 inside or unknown).
double outside_body(const Body& b, const Vec2& p);

// ---------------------------------------------------------------------------------------------
// The impact section against the others (validation_impact.cpp)

// impact.at_rest against [impact.motion_k], [[evidence.impact_speed]] and the fit's speeds (refused),
// and a departure direction beside it (warned: not read).
void check_at_rest(const Messages& m, const Scenario& s, Scenario& out);

// Each documented rest against its vehicle's impact pose: its distance (refused beyond the input
// limit, warned beyond the reach of the fastest post-impact speed), and its position, heading and
// rotation against each other and against the yaw-rate records (warned).
void check_rests(const Messages& m, const Scenario& s, const ValidationDef& def, Scenario& out);

// A Monte Carlo offset box of an EDR position or an impulse centroid that reaches off the body: the
// trials there correct a point the vehicle does not have. Checked at the box's corners (the body
// is convex), rotated into vehicle axes for offsets along the module's axes.
void check_uncertain_positions(const Messages& m, const Scenario& s, const ValidationDef& def, Scenario& out);

}  // namespace crashfit::vehicle::checks
