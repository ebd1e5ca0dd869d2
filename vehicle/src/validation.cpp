#include "vehicle/validation.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "units/units.h"
#include "validation_body.h"
#include "vehicle/crush_profile.h"
#include "vehicle/inertia.h"
#include "vehicle/outline.h"

namespace crashfit::vehicle {

namespace {

using namespace checks;
using scenario::Side;

// ---------------------------------------------------------------------------------------------
// Vehicles

void check_vehicle(const Messages& m, const VehicleSpec& v, const ValidationDef& def, Scenario& s) {
  const std::string& path = v.where.key;
  const std::string L = m.ground_unit(path + ".length");
  if (v.length_m > def.max_length_m) {
    m.fail(m.at(path + ".length", v.where.line),
           "vehicle " + quoted(v.id) + ": length " + m.written(path + ".length", q(v.length_m, L)) +
               " is longer than any road vehicle (at most " + q(def.max_length_m, L) + "; a road train, the longest, is " +
               q(53.5, L) + "): check the unit");
  }
  if (v.width_m && !(*v.width_m < v.length_m)) {
    m.fail(m.at(path + ".width", v.where.line),
           "vehicle " + quoted(v.id) + ": width " + m.written(path + ".width", q(*v.width_m, L)) +
               " is not less than the length " + m.written(path + ".length", q(v.length_m, L)) +
               ": a road vehicle is longer than it is wide; check the two values and their units");
  }
  if (v.cg_height_m) {
    const std::string key = path + ".cg_height";
    const std::string H = m.body_unit(key), h = m.written(key, q(*v.cg_height_m, H));
    if (v.width_m && !(*v.cg_height_m < *v.width_m)) {
      m.fail(m.at(key, v.where.line),
             "vehicle " + quoted(v.id) + ": cg_height " + h + " is not below the width " +
                 m.written(path + ".width", q(*v.width_m, H)) +
                 ": a CG as high as the vehicle is wide lies above the roof of any road vehicle (a car's is about 0.3 "
                 "times its width, a loaded truck's at most about 0.9); check the unit");
    }
    if (*v.cg_height_m > def.max_cg_height_m) {
      m.fail(m.at(key, v.where.line), "vehicle " + quoted(v.id) + ": cg_height " + h + " is above " +
                                          q(def.max_cg_height_m, H) +
                                          ", higher than the CG of any road vehicle (at most about " + q(4.3, H) +
                                          " tall, its CG below mid-height); check the unit");
    }
    if (*v.cg_height_m < def.min_cg_height_warning_m) {
      s.warnings.push_back({m.at(key, v.where.line),
                            "vehicle " + quoted(v.id) + ": cg_height " + h + " is below " + q(def.min_cg_height_warning_m, H) +
                                ", lower than the axles of a road vehicle (a car's CG is about " + q(0.5, H) + " high); check the unit"});
    }
  }

  // Radius of gyration k = sqrt(I/m). Along the length the mass lies between the bumpers, so its
  // variance about the CG is at most front·rear <= (L/2)² (Bhatia & Davis, 2000); k >= L/2 puts
  // the mass at the bumpers.
  const YawInertia inertia = yaw_inertia(v);
  const std::string ikey = path + ".yaw_inertia";
  const double k = std::sqrt(inertia.value_kgm2 / v.mass_kg);
  const double estimate = macinnis_yaw_inertia(v.mass_kg, v.length_m, v.wheelbase_m);
  if (inertia.source == InertiaSource::Given) {
    const std::string I = m.unit(ikey, Dimension::YawInertia, units::display_unit(Dimension::YawInertia, s.display));
    const std::string Lk = m.body_unit(path + ".length");
    if (!(k < v.length_m / 2.0)) {
      m.fail(m.at(ikey, v.where.line),
             "vehicle " + quoted(v.id) + ": yaw_inertia " + m.written(ikey, q(inertia.value_kgm2, I)) +
                 " gives a radius of gyration sqrt(I/m) of " + q(k, Lk) + ", at least half the length " +
                 m.written(path + ".length", q(v.length_m, Lk)) + " (" + q(v.length_m / 2.0, Lk) + ")" +
                 ": that needs all the mass at the bumpers; a vehicle's is about 0.3 times its length (MacInnis et al. "
                 "estimate " + q(estimate, I) + " from I = 0.1478·m·OL·WB); check the value, its unit and the mass");
    }
    const double ratio = inertia.value_kgm2 / estimate;
    if (ratio > def.inertia_ratio_warning || ratio < 1.0 / def.inertia_ratio_warning) {
      s.warnings.push_back({m.at(ikey, v.where.line),
                            "vehicle " + quoted(v.id) + ": yaw_inertia " + m.written(ikey, q(inertia.value_kgm2, I)) + " is " +
                                units::format_number(ratio, 3) + " times the MacInnis et al. estimate " +
                                q(estimate, I) + " (I = 0.1478·m·OL·WB, within about 10 % of measured cars); check the "
                                "value and its unit"});
    }
  }

  if (v.width_m) {
    // The range of road vehicles' mass per plan area (ValidationDef), as a range of this
    // vehicle's mass, or weight, in the unit the file gives it in.
    const double area = v.length_m * *v.width_m, density = v.mass_kg / area;
    if (density < def.min_areal_density_kgm2 || density > def.max_areal_density_kgm2) {
      const bool mass_given = m.has(path + ".mass");
      const std::string key = path + (mass_given ? ".mass" : ".weight");
      const double g = mass_given ? 1.0 : geom::kStandardGravity_mps2;  // a weight is m·g
      const std::string U =
          m.unit(key, mass_given ? Dimension::Mass : Dimension::Force,
                 units::display_unit(mass_given ? Dimension::Mass : Dimension::Force, s.display));
      s.warnings.push_back({m.at(key, v.where.line),
                            "vehicle " + quoted(v.id) + ": " + (mass_given ? "mass " : "weight ") +
                                m.written(key, q(v.mass_kg * g, U)) + " is outside " +
                                num(def.min_areal_density_kgm2 * area * g, U) + " to " + q(def.max_areal_density_kgm2 * area * g, U) +
                                ", the range of road vehicles of its plan area (length times width), from a cyclist to a "
                                "loaded truck; check the value and its unit"});
    }
  }
}

// An EDR or accelerometer position must lie on the vehicle.
void check_on_body(const Messages& m, const VehicleSpec& v, const Body& b, const Vec2& r_m, const std::string& what,
                   const std::string& key, int line, const ValidationDef& def) {
  const double out = outside_body(b, r_m);
  if (!(out > def.on_body_tolerance_m)) return;
  const std::string U = m.ground_unit(key);
  m.fail(m.at(key, line), what + " at " + m.written(key, point_text(r_m, U)) +
                              " lies outside vehicle " + quoted(v.id) + ": " + q(out, U) + " beyond its body, which spans " +
                              span_text(b, U) +
                              "; a position on a vehicle is measured from its CG, x forward and y to the right");
}

// ---------------------------------------------------------------------------------------------
// Crush profiles (the paper's Table 2: stations over L centred at D, depths inward from a datum)

struct CrushSide {
  double along_min = 0, along_max = 0;  // the body along the side (x for left and right, y for the ends)
  bool along_known = false;
  double across = 0;  // the body's extent across, from the datum to the opposite side
  std::string along_name, across_name;  // "length", "width" (for messages)
};

void check_crush(const Messages& m, const scenario::CrushProfileEvidence& p, const VehicleSpec& v, const Body& b,
                 const ValidationDef& def, Scenario& out) {
  const std::string& path = p.where.key;
  const std::string side = std::string(scenario::side_name(p.side));
  const bool lateral = p.side == Side::Left || p.side == Side::Right;
  const std::string who = "crush profile " + quoted(p.label) + " (side = " + quoted(side) + ") of vehicle " + quoted(v.id);
  const std::string vpath = v.where.key;
  if (lateral && !v.width_m) {
    m.fail(m.at(path + ".side", p.where.line),
           who + " needs the vehicle's width: its depths are measured inward from the side at y = ±width/2; give width in "
                 "[[vehicles]] (line " + std::to_string(v.where.line) + ")");
  }
  if (!lateral && !v.front_bumper_to_cg_m) {
    m.fail(m.at(path + ".side", p.where.line),
           who + " needs the position of the front bumper: its depths are measured inward from the bumper; give "
                 "front_overhang or front_bumper_to_cg in [[vehicles]] (line " + std::to_string(v.where.line) + ")");
  }
  CrushSide cs;
  if (lateral) {
    cs.along_min = b.rear_m, cs.along_max = b.front_m, cs.along_known = true;
    cs.across = *v.width_m;
  } else {
    if (v.width_m) cs.along_min = -*v.width_m / 2.0, cs.along_max = *v.width_m / 2.0, cs.along_known = true;
    cs.across = v.length_m;
  }
  const std::string U = m.body_unit(path + ".length");
  const std::string length_text = "its length " + m.written(vpath + ".length", q(v.length_m, U));
  const std::string width_text = v.width_m ? "its width " + m.written(vpath + ".width", q(*v.width_m, U)) : "";
  cs.along_name = lateral ? length_text : width_text;
  cs.across_name = lateral ? width_text : length_text;
  if (cs.along_known && p.length_m > cs.along_max - cs.along_min + def.on_body_tolerance_m) {
    m.fail(m.at(path + ".length", p.where.line),
           who + ": the profile's length " + m.written(path + ".length", q(p.length_m, U)) + " is longer than that side (" +
               cs.along_name + "): every station must lie on the body");
  }
  const double first = p.offset_m - p.length_m / 2.0, last = p.offset_m + p.length_m / 2.0;
  const bool off = (cs.along_known || lateral) &&
                   (first < cs.along_min - def.on_body_tolerance_m || last > cs.along_max + def.on_body_tolerance_m);
  if (off) {
    const std::string axis = lateral ? "x" : "y";
    const std::string ends = lateral ? (b.x_exact ? "the rear and front bumpers" : "at most the rear and front bumpers")
                                     : "the left and right sides";
    m.fail(m.at(path + ".offset", p.where.line),
           who + ": its stations run from " + axis + " = " + num(first, U) + " to " + q(last, U) + " (offset " +
               m.written(path + ".offset", q(p.offset_m, U)) + ", length " + m.written(path + ".length", q(p.length_m, U)) +
               "), but the body runs from " + num(cs.along_min, U) + " to " + q(cs.along_max, U) + " (" + ends +
               "): every station must lie on the body; the offset D is measured from the CG, " +
               (lateral ? "positive forward" : "positive to the right"));
  }
  const std::string across_dir = lateral ? "across the vehicle" : "along the vehicle";
  for (std::size_t i = 0; i < p.depths_m.size(); ++i) {
    const std::string key = path + ".depths[" + std::to_string(i) + "]";
    const std::string D = m.body_unit(key);
    const double c = p.depths_m[i];
    if (!(c < cs.across)) {
      m.fail(m.at(key, p.where.line),
             who + ": depth C" + std::to_string(i + 1) + " " + m.written(key, q(c, D)) + " is not less than the body's extent " +
                 across_dir + " (" + cs.across_name + " = " + q(cs.across, D) +
                 "): a crush depth is measured inward from the undamaged surface; check the unit of the depths");
    }
    if (c > cs.across / 2.0) {
      out.warnings.push_back({m.at(key, p.where.line),
                              who + ": depth C" + std::to_string(i + 1) + " " + m.written(key, q(c, D)) +
                                  " reaches past the vehicle's centre line (" + cs.across_name + ", half of it " +
                                  q(cs.across / 2.0, D) + "); check the unit of the depths"});
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Impulse centroids

void check_centroid(const Messages& m, const Scenario& s, const VehicleSpec& v, const Body& b, const Vec2& r_P,
                    const std::string& key, const std::optional<scenario::CrushReference>& ref, const ValidationDef& def,
                    Scenario& out) {
  const InputLocation where = ref ? ref->where : m.at(key, s.impact->where.line);
  const std::string U = ref ? std::string(units::body_length_unit(s.display)) : m.ground_unit(key);
  const std::string shown =
      ref ? point_text(r_P, U) + " from crush profile " + quoted(ref->label)
          : m.written(key, point_text(r_P, U));
  const std::string who = key.substr(key.rfind('.') + 1) + " " + shown;
  const double outside = outside_body(b, r_P);
  if (outside > def.centroid_outside_m) {
    m.fail(where, who + " lies " + q(outside, U) + " outside vehicle " + quoted(v.id) + ", whose body spans " + span_text(b, U) +
                      ": the impulse acts on the body's surface or within its crush (at most " +
                      units::format_quantity(def.centroid_outside_m, units::body_length_unit(s.display), 3) +
                      " outside); a position on a vehicle is measured from its CG, x forward and y to the right");
  }
  if (!b.outline) return;
  const double depth = depth_in(*b.outline, r_P), radius = inradius(*b.outline);
  if (!(radius > 0) || depth <= 0) return;
  const double f = depth / radius;
  if (f > def.centroid_depth_error) {
    m.fail(where, who + " lies " + q(depth, U) + " inside vehicle " + quoted(v.id) + ", " + units::format_number(100 * f, 3) +
                      " % of the way from its surface to its centre (" + q(radius, U) +
                      " deep): the impulse acts on the crushed surface, which no collision brings within " +
                      units::format_number(100 * (1 - def.centroid_depth_error), 2) +
                      " % of the centre; check the unit and that the centroid is measured from the CG");
  }
  // Against the crush profiles of the vehicle: the centroid lies on the crushed surface, within
  // one of them and no deeper than its deepest station.
  bool any = false, within = false;
  double deepest = 0, depth_there = 0;
  Side side_there = Side::Right;
  for (const auto& p : s.evidence.crush_profiles) {
    if (p.vehicle != v.id) continue;
    any = true;
    const bool lateral = p.side == Side::Left || p.side == Side::Right;
    if (lateral && !v.width_m) continue;
    if (!lateral && !v.front_bumper_to_cg_m) continue;
    const double along = lateral ? r_P.x() : r_P.y();
    if (along < p.offset_m - p.length_m / 2.0 - def.centroid_crush_margin_m ||
        along > p.offset_m + p.length_m / 2.0 + def.centroid_crush_margin_m) {
      continue;
    }
    double d = 0;
    switch (p.side) {
      case Side::Right: d = *v.width_m / 2.0 - r_P.y(); break;
      case Side::Left: d = r_P.y() + *v.width_m / 2.0; break;
      case Side::Front: d = *v.front_bumper_to_cg_m - r_P.x(); break;
      case Side::Rear: d = r_P.x() - (*v.front_bumper_to_cg_m - v.length_m); break;
    }
    if (d < -def.centroid_crush_margin_m) continue;  // on the far side of the vehicle
    if (!within || d - *std::max_element(p.depths_m.begin(), p.depths_m.end()) < depth_there - deepest) {
      deepest = *std::max_element(p.depths_m.begin(), p.depths_m.end());
      depth_there = d;
      side_there = p.side;
    }
    within = true;
  }
  if (any && !within) {
    out.warnings.push_back({where, who + " is not within any crush profile of vehicle " + quoted(v.id) +
                                       ": the impulse acts where the vehicle was crushed; check the sign of each coordinate "
                                       "and the profiles' side and offset"});
  } else if (any && depth_there > deepest + def.centroid_crush_margin_m) {
    out.warnings.push_back({where, who + " lies " + q(depth_there, U) + " inside the " + std::string(scenario::side_name(side_there)) +
                                       " side of vehicle " + quoted(v.id) + ", deeper than the crush measured there (at most " +
                                       q(deepest, U) + "): the impulse acts on the crushed surface; check the sign of each "
                                       "coordinate"});
  } else if (!any && f > def.centroid_depth_warning) {
    out.warnings.push_back({where, who + " lies " + q(depth, U) + " inside vehicle " + quoted(v.id) + ", " +
                                       units::format_number(100 * f, 3) +
                                       " % of the way from its surface to its centre: a severe crush, which the file has "
                                       "no [[evidence.crush]] profile to show; check the centroid"});
  }
}

}  // namespace

ValidationDef validation_defaults() { return ValidationDef{}; }

void validate_scenario(Scenario& s, const ValidationDef& def) {
  const Messages m{s, std::nullopt};
  std::vector<Body> bodies;
  for (const VehicleSpec& v : s.vehicles) {
    check_vehicle(m, v, def, s);
    bodies.push_back(body_of(v));
  }
  auto body = [&](const std::string& id) -> const Body& {
    for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
      if (s.vehicles[i].id == id) return bodies[i];
    }
    throw InputError({s.file, 0, ""}, "unknown vehicle " + quoted(id));  // the loader checks every reference
  };
  for (std::size_t i = 0; i < s.vehicles.size(); ++i) {
    for (const auto& e : s.vehicles[i].edrs) {
      check_on_body(m, s.vehicles[i], bodies[i], e.r_BA_m, "EDR " + quoted(e.id), e.where.key + ".position", e.where.line, def);
    }
  }
  for (const auto& a : s.evidence.accelerometers) {
    check_on_body(m, *scenario::find_vehicle(s, a.vehicle), body(a.vehicle), a.r_BA_m, "accelerometer " + quoted(a.id),
                  a.where.key + ".position", a.where.line, def);
  }
  for (const auto& p : s.evidence.crush_profiles) check_crush(m, p, *scenario::find_vehicle(s, p.vehicle), body(p.vehicle), def, s);

  resolve_impulse_centroids(s);
  if (!s.impact) return;
  const scenario::ImpactSpec& imp = *s.impact;
  // With a fixed object centroid_1 may come from the outline's overlap with it (the impact stage).
  if (imp.centroid_1_given) {
    check_centroid(m, s, *scenario::find_vehicle(s, imp.vehicle_1), body(imp.vehicle_1), imp.r_1P_m, "impact.centroid_1",
                   imp.centroid_1_crush, def, s);
  }
  if (!imp.object) {
    check_centroid(m, s, *scenario::find_vehicle(s, imp.vehicle_2), body(imp.vehicle_2), imp.r_2P_m, "impact.centroid_2",
                   imp.centroid_2_crush, def, s);
  }
  check_at_rest(m, s, s);
  check_rests(m, s, def, s);
  check_uncertain_positions(m, s, def, s);
}

}  // namespace crashfit::vehicle
