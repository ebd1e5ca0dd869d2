// [uncertainty.cuts] (scenario/cuts.h): the sampling ranges and rest tolerances of the cuts.
#include <cstdint>
#include <numbers>

#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 8> kCutsKeys = {
    "samples",           "dv1",           "dv1_direction",        "domega2", "tolerance_displacement",
    "tolerance_rotation", "tolerance_position", "tolerance_heading"};

// A range [lo, hi] of two quantities with lo < hi.
std::array<double, 2> read_range(const Table& t, std::string_view key, Dimension d, std::string_view example) {
  const toml::node* n = t.node->get(key);
  const std::string expected = "an array of two " + std::string(units::dimension_name(d)) + "s [lo, hi] with lo < hi, such as " +
                               std::string(example) + " (accepted units: " + units::accepted_units(d) + ")";
  if (n == nullptr) fail_missing(t, key, expected);
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 2) {
    fail(key_location(t, key), "wrong type: expected " + expected + ", got " + describe(*n));
  }
  const Quantity lo = quantity_from((*a)[0], element_location(t, (*a)[0], key, 0), d);
  const Quantity hi = quantity_from((*a)[1], element_location(t, (*a)[1], key, 1), d);
  if (!(lo.si < hi.si)) {
    fail(key_location(t, key), "an empty range [" + quote(lo.text) + ", " + quote(hi.text) + "]: expected " + expected);
  }
  return {lo.si, hi.si};
}

}  // namespace

CutsSpec read_cuts(const Table& t) {
  check_keys(t, kCutsKeys);
  CutsSpec c;
  c.where = table_location(t);
  if (const toml::node* n = t.node->get("samples")) {
    const std::string limit = std::to_string(kMaxCutSamples);
    if (!n->is_integer()) {
      fail(key_location(t, "samples"), "wrong type: expected a whole number of samples from 1 to " + limit +
                                           " such as 10000, got " + describe(*n));
    }
    const std::int64_t v = n->as_integer()->get();
    if (v < 1 || static_cast<std::uint64_t>(v) > kMaxCutSamples) {
      fail(key_location(t, "samples"), "samples must lie from 1 to " + limit + ", got " + std::to_string(v));
    }
    c.samples = static_cast<std::uint64_t>(v);
  }
  c.dv1_mps = read_range(t, "dv1", Dimension::Speed, "[\"2 mph\", \"12 mph\"]");
  if (c.dv1_mps[0] < 0.0) {
    fail(key_location(t, "dv1"), "|dv1| is a magnitude: the range must start at zero or above");
  }
  c.dv1_direction_rad = read_range(t, "dv1_direction", Dimension::Angle, "[\"-110 deg\", \"-50 deg\"]");
  if (c.dv1_direction_rad[1] - c.dv1_direction_rad[0] > 2.0 * std::numbers::pi + 1e-12) {
    fail(key_location(t, "dv1_direction"), "the range of directions spans more than a full turn (360 deg)");
  }
  if (t.node->get("domega2") != nullptr) {
    c.domega2_radps = read_range(t, "domega2", Dimension::AngularRate, "[\"-100 deg/s\", \"100 deg/s\"]");
  }
  auto tolerance = [&](std::string_view key, Dimension d) -> std::optional<double> {
    if (auto q = opt_positive_quantity(t, key, d, key)) return q->si;
    return std::nullopt;
  };
  c.tolerance_displacement_m = tolerance("tolerance_displacement", Dimension::Length);
  c.tolerance_rotation_rad = tolerance("tolerance_rotation", Dimension::Angle);
  c.tolerance_position_m = tolerance("tolerance_position", Dimension::Length);
  c.tolerance_heading_rad = tolerance("tolerance_heading", Dimension::Angle);
  return c;
}

}  // namespace crashfit::scenario::detail
