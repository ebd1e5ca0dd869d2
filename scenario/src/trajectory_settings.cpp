// [trajectory] (scenario/trajectory_settings.h): every key optional; what is given is checked.
#include "scenario/names.h"
#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 10> kTrajectoryKeys = {
    "tire_model", "load_transfer", "alpha_max", "cornering_stiffness", "rolling_resistance",
    "slip_speed_scale", "rtol", "atol", "max_time", "output_interval"};
}  // namespace

TrajectorySettings read_trajectory(const Table& t) {
  check_keys(t, kTrajectoryKeys);
  TrajectorySettings ts;
  ts.where = table_location(t);
  if (t.node->get("tire_model") != nullptr) {
    ts.tire_model = req_enum(t, "tire_model", kTireModels);
  }
  if (const toml::node* n = t.node->get("load_transfer")) {
    if (!n->is_boolean()) fail(key_location(t, "load_transfer"), "wrong type: expected true or false, got " + describe(*n));
    ts.load_transfer = n->as_boolean()->get();
  }
  auto positive_number = [&](std::string_view key, std::string_view example, std::optional<double>& out) {
    if (t.node->get(key) == nullptr) return;
    const double x = req_number(t, key, example);
    if (!(x > 0.0)) fail(key_location(t, key), std::string(key) + " must be > 0, got " + number_text(x));
    out = x;
  };
  positive_number("cornering_stiffness", "17", ts.cornering_stiffness_per_load);
  positive_number("rtol", "1e-6", ts.rtol);
  positive_number("atol", "1e-8", ts.atol);
  if (t.node->get("rolling_resistance") != nullptr) {
    const double fr = req_number(t, "rolling_resistance", "0.01");
    if (!(fr >= 0.0 && fr < 0.5)) fail(key_location(t, "rolling_resistance"), "rolling_resistance must lie in [0, 0.5), got " + number_text(fr));
    ts.rolling_resistance = fr;
  }
  if (auto q = opt_positive_quantity(t, "alpha_max", Dimension::Angle, "alpha_max")) ts.alpha_max_rad = q->si;
  if (auto q = opt_positive_quantity(t, "slip_speed_scale", Dimension::Speed, "slip_speed_scale")) ts.slip_speed_scale_mps = q->si;
  if (auto q = opt_positive_quantity(t, "max_time", Dimension::Time, "max_time")) {
    if (q->si > kMaxTrajectoryTime_s) {
      fail(q->where, "max_time must be at most 3600 s (the input limit; a vehicle comes to rest within seconds), got " +
                         quote(q->text));
    }
    ts.max_time_s = q->si;
  }
  if (auto q = opt_positive_quantity(t, "output_interval", Dimension::Time, "output_interval")) {
    if (q->si < kMinOutputInterval_s) {
      fail(q->where, "output_interval must be at least 0.1 ms (the input limit; the path is sampled for pictures "
                     "and video, not for the integrator), got " + quote(q->text));
    }
    ts.output_interval_s = q->si;
  }
  return ts;
}

}  // namespace crashfit::scenario::detail
