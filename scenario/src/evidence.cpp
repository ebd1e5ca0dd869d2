// [evidence] (scenario/evidence.h): impact speeds, rest positions, accelerometers, yaw rates and
// crush profiles, each naming its vehicle and its source.
#include <utility>

#include "scenario/names.h"
#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 5> kEvidenceKeys = {"impact_speed", "rest", "accelerometer",
                                                           "yaw_rate", "crush"};
constexpr std::array<std::string_view, 3> kImpactSpeedKeys = {"vehicle", "speed", "source"};
constexpr std::array<std::string_view, 6> kRestKeys = {"vehicle", "source",   "position",
                                                       "heading", "rotation", "cg_displacement"};
constexpr std::array<std::string_view, 7> kAccelKeys = {"id", "vehicle",     "position", "frame",
                                                        "dv", "uncertainty", "source"};
constexpr std::array<std::string_view, 5> kYawRateKeys = {"vehicle", "source", "peak", "pulse_rotation",
                                                          "total_rotation"};
constexpr std::array<std::string_view, 7> kCrushKeys = {"vehicle", "label",  "side",  "length",
                                                        "offset",  "depths", "source"};

constexpr std::string_view kSourceExample = "VBox Sport, 20 Hz GPS";

}  // namespace

void read_evidence(const Table& t, Scenario& s) {
  check_keys(t, kEvidenceKeys);
  Evidence& ev = s.evidence;

  read_each(t, "impact_speed", "[[evidence.impact_speed]]", kMaxEvidencePerKind, kImpactSpeedKeys, ev.impact_speeds, [&](const Table& et, ImpactSpeedEvidence& e) {
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    const Quantity q = req_quantity(et, "speed", Dimension::Speed);
    require_non_negative(q, "an impact speed");
    e.speed_mps = q.si;
    e.source = req_text(et, "source", kSourceExample);
  });

  read_each(t, "rest", "[[evidence.rest]]", kMaxEvidencePerKind, kRestKeys, ev.rests, [&](const Table& et, RestEvidence& e) {
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    e.position_W_m = opt_vec2(et, "position", Dimension::Length);
    if (auto q = opt_quantity(et, "heading", Dimension::Angle)) e.heading_rad = q->si;
    if (auto q = opt_quantity(et, "cg_displacement", Dimension::Length)) {
      require_non_negative(*q, "cg_displacement");
      e.cg_displacement_m = q->si;
    }
    if (auto q = opt_quantity(et, "rotation", Dimension::Angle)) e.rotation_rad = q->si;
    if (!e.position_W_m && !e.heading_rad && !e.cg_displacement_m && !e.rotation_rad) {
      fail(table_location(et),
           "a rest position says nothing: give at least one of position (earth frame [X, Y]), "
           "heading, cg_displacement, rotation");
    }
    e.source = req_text(et, "source", "total station survey");
  });

  read_each(t, "accelerometer", "[[evidence.accelerometer]]", kMaxEvidencePerKind, kAccelKeys, ev.accelerometers, [&](const Table& et, AccelerometerEvidence& e) {
    e.id = req_id(et, "id", "cg");
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    for (const AccelerometerEvidence& other : ev.accelerometers) {
      if (other.vehicle == e.vehicle && other.id == e.id) {
        fail(key_location(et, "id"), "duplicate accelerometer id " + quote(e.id) + " in vehicle " +
                                         quote(e.vehicle) + ": already used at line " +
                                         std::to_string(other.where.line));
      }
    }
    e.r_BA_m = req_vec2(et, "position", Dimension::Length);
    e.frame =
        req_enum(et, "frame", kAccelFrames);
    e.dv_mps = req_vec2(et, "dv", Dimension::Speed);
    if (auto u = opt_vec2(et, "uncertainty", Dimension::Speed)) {
      for (Eigen::Index i = 0; i < 2; ++i) {
        if (!((*u)[i] >= 0.0)) {
          const toml::node& n = (*et.node->get("uncertainty")->as_array())[static_cast<std::size_t>(i)];
          fail(element_location(et, n, "uncertainty", static_cast<std::size_t>(i)),
               "an uncertainty (±) must be zero or positive, got " + describe(n));
        }
      }
      e.dv_uncertainty_mps = *u;
    }
    e.source = req_text(et, "source", "laboratory accelerometer at the CG");
  });

  read_each(t, "yaw_rate", "[[evidence.yaw_rate]]", kMaxEvidencePerKind, kYawRateKeys, ev.yaw_rates, [&](const Table& et, YawRateEvidence& e) {
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    if (auto q = opt_quantity(et, "peak", Dimension::AngularRate)) e.peak_radps = q->si;
    if (auto q = opt_quantity(et, "pulse_rotation", Dimension::Angle)) e.pulse_rotation_rad = q->si;
    if (auto q = opt_quantity(et, "total_rotation", Dimension::Angle)) e.total_rotation_rad = q->si;
    if (!e.peak_radps && !e.pulse_rotation_rad && !e.total_rotation_rad) {
      fail(table_location(et),
           "a yaw-rate record says nothing: give at least one of peak (such as \"204.5 deg/s\"), "
           "pulse_rotation, total_rotation (such as \"12.3 deg\")");
    }
    e.source = req_text(et, "source", "rate gyro");
  });

  read_each(t, "crush", "[[evidence.crush]]", kMaxEvidencePerKind, kCrushKeys, ev.crush_profiles, [&](const Table& et, CrushProfileEvidence& e) {
    e.vehicle = req_vehicle_ref(et, "vehicle", s);
    e.label = req_text(et, "label", "contact damage only");
    e.side = req_enum(et, "side", kSides);
    e.length_m = positive_quantity(et, "length", Dimension::Length, "the crush length L").si;
    e.offset_m = req_quantity(et, "offset", Dimension::Length).si;
    const toml::node* dn = et.node->get("depths");
    const std::string expected_depths =
        "an array of n >= 2 crush depths [C1, ..., Cn] such as [\"13.0 in\", \"16.5 in\", \"8.0 in\"] "
        "(accepted units: " +
        units::accepted_units(Dimension::Length) + ")";
    if (dn == nullptr) fail_missing(et, "depths", expected_depths);
    const toml::array* da = dn->as_array();
    if (da == nullptr) {
      fail(key_location(et, "depths"), "wrong type: expected " + expected_depths + ", got " + describe(*dn));
    }
    if (da->size() < 2) {
      fail(key_location(et, "depths"),
           "too few depths: expected " + expected_depths + ", got " + std::to_string(da->size()));
    }
    if (da->size() > kMaxCrushStations) {
      fail(key_location(et, "depths"), "too many depths: " + std::to_string(da->size()) + " given, at most " +
                                           std::to_string(kMaxCrushStations) +
                                           " stations allowed (the input limit, docs/scenario-format.md)");
    }
    for (std::size_t i = 0; i < da->size(); ++i) {
      const Quantity c =
          quantity_from((*da)[i], element_location(et, (*da)[i], "depths", i), Dimension::Length);
      require_non_negative(c, "a crush depth");
      e.depths_m.push_back(c.si);
    }
    e.source = req_text(et, "source", "hand measurements");
  });
}

}  // namespace crashfit::scenario::detail
