#include "report/mc_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "report/markup.h"
#include "report/table.h"
#include "scenario/names.h"
#include "uncertainty/corridor.h"

namespace crashfit::report {

namespace {

using nlohmann::json;
using uncertainty::McResult;
using uncertainty::QuantityStats;
using uncertainty::RunResult;
using units::Dimension;
using units::DisplaySystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

Dimension dimension_of(int q) {
  switch (q) {
    case uncertainty::kDomega: return Dimension::AngularRate;
    case uncertainty::kPdof: return Dimension::Angle;
    default: break;
  }
  return Dimension::Speed;
}

// Short names for headers, long ones for pictures, stems for file names.
const char* short_name(int q) {
  switch (q) {
    case uncertainty::kDvX: return "Δv_x";
    case uncertainty::kDvY: return "Δv_y";
    case uncertainty::kDvMag: return "|Δv|";
    case uncertainty::kDomega: return "Δω";
    case uncertainty::kPdof: return "PDOF";
    case uncertainty::kClosingSpeed: return "closing speed";
    default: break;
  }
  return "?";
}
const char* long_name(int q) {
  switch (q) {
    case uncertainty::kDvX: return "Δv at the CG, x component (eqs. 81-82)";
    case uncertainty::kDvY: return "Δv at the CG, y component (eqs. 81-82)";
    case uncertainty::kDvMag: return "|Δv| at the CG";
    case uncertainty::kDomega: return "Δω, the yaw-rate change (eq. 67), positive clockwise seen from above";
    case uncertainty::kPdof: return "PDOF, direction of the impulse from +x towards +y (eq. 84)";
    case uncertainty::kClosingSpeed: return "closing speed along the closing direction (eq. 101, Appendix 2)";
    default: break;
  }
  return "?";
}
const char* file_stem(int q) {
  switch (q) {
    case uncertainty::kDvX: return "dv_cg_x";
    case uncertainty::kDvY: return "dv_cg_y";
    case uncertainty::kDvMag: return "dv_cg_magnitude";
    case uncertainty::kDomega: return "domega";
    case uncertainty::kPdof: return "pdof";
    case uncertainty::kClosingSpeed: return "closing_speed";
    default: break;
  }
  return "?";
}
// The JSON key of each quantity (SI; the PDOF in degrees, CONVENTIONS.md's output angles).
const char* json_key(int q) { return q == uncertainty::kPdof ? "pdof_deg" : uncertainty::quantity_key(q); }
double json_value(int q, double si) { return q == uncertainty::kPdof ? si * 180.0 / std::numbers::pi : si; }

struct Display {
  DisplaySystem sys;
  std::string unit(Dimension d) const { return std::string(units::display_unit(d, sys)); }
  double conv(double si, Dimension d) const { return units::from_si(si, units::display_unit(d, sys)); }
};

int decimals_of(int q) { return q == uncertainty::kDomega || q == uncertainty::kPdof ? 1 : 2; }

bool has_values(const RunResult& run, int q) {
  return run.stats[static_cast<std::size_t>(q)].count > 0 &&
         (q != uncertainty::kClosingSpeed || run.closing_speed_known);
}
bool has_best(const RunResult& run, int q) {
  return run.best.status == uncertainty::TrialStatus::Ok &&
         (q != uncertainty::kClosingSpeed || run.closing_speed_known);
}

// "1.624 +0.54 -0.61": the best estimate with the distance to the maximum and to the minimum, the
// paper's Tables 5 and 7.
std::string extents(const Display& d, const RunResult& run, int q) {
  const Dimension dim = dimension_of(q);
  const int dec = decimals_of(q);
  if (!has_best(run, q)) return run.best.status == uncertainty::TrialStatus::Ok ? "n/a" : "best failed";
  const double b = d.conv(run.best.values[static_cast<std::size_t>(q)], dim);
  std::string s = fixed(b, dec + 1);
  if (!has_values(run, q)) return s + " (no trial)";
  const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
  // A selection cut can leave the best estimate outside [min, max]: then the kept range is given
  // as it is, not as extents of the wrong sign.
  if (b > d.conv(st.max, dim) || b < d.conv(st.min, dim)) {
    return s + " [" + fixed(d.conv(st.min, dim), dec) + ", " + fixed(d.conv(st.max, dim), dec) + "]";
  }
  return s + " +" + fixed(d.conv(st.max, dim) - b, dec) + " -" + fixed(b - d.conv(st.min, dim), dec);
}

std::string percentiles(const Display& d, const RunResult& run, int q) {
  if (!has_values(run, q)) return "n/a";
  const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
  const Dimension dim = dimension_of(q);
  const int dec = decimals_of(q);
  return fixed(d.conv(*uncertainty::percentile(st, 25), dim), dec) + " / " +
         fixed(d.conv(*uncertainty::percentile(st, 500), dim), dec) + " / " +
         fixed(d.conv(*uncertainty::percentile(st, 975), dim), dec);
}

std::string min_max(const Display& d, const RunResult& run, int q) {
  if (!has_values(run, q)) return "n/a";
  const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
  const Dimension dim = dimension_of(q);
  const int dec = decimals_of(q);
  const std::string best =
      has_best(run, q) ? fixed(d.conv(run.best.values[static_cast<std::size_t>(q)], dim), dec) : "-";
  return best + " [" + fixed(d.conv(st.min, dim), dec) + ", " + fixed(d.conv(st.max, dim), dec) + "]";
}

std::string corridor_text(const scenario::CorridorDef& c, const Display& d) {
  using scenario::CorridorModel;
  if (c.model == CorridorModel::None) return "none (the readings as recorded)";
  auto speed = [&](double si) {
    std::string s = fixed(units::from_si(si, "kph"), 2) + " kph";
    if (d.sys == DisplaySystem::US) s += " (" + fixed(units::from_si(si, "mph"), 2) + " mph)";
    return s;
  };
  return std::string(uncertainty::corridor_model_name(c.model)) + ": threshold " + speed(c.threshold_mps) +
         ", offset " + speed(c.offset_mps) + ", lower bound -" + fixed(100.0 * c.lower_fraction, 1) +
         " %, upper bound +" + fixed(100.0 * c.upper_fraction, 1) + " %, " +
         (c.components == scenario::CorridorComponents::Both ? "both components" : "the module's x component only") +
         "; the true reading uniform within it";
}

std::string distribution_name(scenario::DistributionKind k) { return std::string(scenario::name(k)); }

Dimension target_dimension(scenario::UncertainTarget k) {
  switch (k) {
    case scenario::UncertainTarget::Heading2In1: return Dimension::Angle;
    case scenario::UncertainTarget::Restitution: return Dimension::Dimensionless;
    case scenario::UncertainTarget::YawInertia: return Dimension::YawInertia;
    case scenario::UncertainTarget::Mass: return Dimension::Mass;
    default: break;
  }
  return Dimension::Length;
}

// An input's offsets as the report shows them: "±5.0 deg", "±4.8 %", "(±4.00 in, ±2.00 in)",
// "([-12.00, 0.00] in, ±0.00 in)", "σ 2.0 deg, truncated at ±4σ".
std::string offsets_text(const scenario::UncertainInput& u, const Display& d) {
  const Dimension dim = target_dimension(u.kind);
  // Positions in inches (US) or centimetres (SI), which is how Table 3 gives them.
  std::string unit = dim == Dimension::Length          ? (d.sys == DisplaySystem::US ? "in" : "cm")
                     : dim == Dimension::Dimensionless ? ""
                                                       : d.unit(dim);
  auto conv = [&](double si) {
    if (u.relative) return 100.0 * si;
    return dim == Dimension::Dimensionless ? si : units::from_si(si, unit);
  };
  if (u.relative) unit = "%";
  const int dec = dim == Dimension::Dimensionless ? 3 : 2;
  const std::string suffix = unit.empty() ? "" : " " + unit;
  auto one = [&](std::size_t c) {
    if (u.distribution == scenario::DistributionKind::Normal) return "σ " + fixed(conv(u.sigma[c]), dec) + suffix;
    if (u.lo[c] == -u.hi[c]) return "±" + fixed(conv(u.hi[c]), dec) + suffix;
    return "[" + fixed(conv(u.lo[c]), dec) + ", " + fixed(conv(u.hi[c]), dec) + "]" + suffix;
  };
  std::string s = u.components == 1 ? one(0) : "(" + one(0) + ", " + one(1) + ")";
  if (u.distribution == scenario::DistributionKind::Normal) s += ", truncated at ±" + fixed(u.truncate_sigma, 1) + "σ";
  if (u.kind == scenario::UncertainTarget::EdrPosition) {
    s += u.axes == scenario::EdrAxes::Vehicle ? " along the vehicle's axes" : " along the module's axes";
  }
  return s;
}

std::string count(std::uint64_t n) { return std::to_string(n); }

// ---------------------------------------------------------------------------------------------
// JSON helpers

json stats_json(const RunResult& run, int q) {
  json o = {{"best", nullptr}, {"min", nullptr}, {"max", nullptr},
            {"p2_5", nullptr}, {"p50", nullptr}, {"p97_5", nullptr}};
  if (has_best(run, q)) o["best"] = json_value(q, run.best.values[static_cast<std::size_t>(q)]);
  if (has_values(run, q)) {
    const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
    o["min"] = json_value(q, st.min);
    o["max"] = json_value(q, st.max);
    o["p2_5"] = json_value(q, *uncertainty::percentile(st, 25));
    o["p50"] = json_value(q, *uncertainty::percentile(st, 500));
    o["p97_5"] = json_value(q, *uncertainty::percentile(st, 975));
  }
  return o;
}

json corridor_json(const scenario::CorridorDef& c) {
  return {{"model", uncertainty::corridor_model_name(c.model)},
          {"threshold_mps", c.threshold_mps},
          {"offset_mps", c.offset_mps},
          {"lower_fraction", c.lower_fraction},
          {"upper_fraction", c.upper_fraction},
          {"components", std::string(scenario::name(c.components))}};
}

// ±inf as null (JSON has no infinities).
json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json cut_json(const uncertainty::SelectionCut& c) {
  if (!c.enabled) return nullptr;
  auto b = [](const uncertainty::Bounds& x) {
    return json{{"lo", finite_or_null(x.lo)}, {"hi", finite_or_null(x.hi)}};
  };
  return {{"dv1_magnitude_mps", b(c.dv1_mag_mps)},
          {"domega1_abs_radps", b(c.domega1_abs_radps)},
          {"domega2_abs_radps", b(c.domega2_abs_radps)}};
}

const char* target_kind_name(scenario::UncertainTarget k) {
  switch (k) {
    case scenario::UncertainTarget::Heading2In1: return "heading_2_in_1";
    case scenario::UncertainTarget::Restitution: return "restitution";
    case scenario::UncertainTarget::Centroid1: return "centroid_1";
    case scenario::UncertainTarget::Centroid2: return "centroid_2";
    case scenario::UncertainTarget::YawInertia: return "yaw_inertia";
    case scenario::UncertainTarget::Mass: return "mass";
    case scenario::UncertainTarget::EdrPosition: return "edr_position";
  }
  return "?";
}

// The offsets in SI with the key naming the unit of the target (fractions for percentages).
std::string offset_suffix(const scenario::UncertainInput& u) {
  if (u.relative) return "_fraction";
  switch (target_dimension(u.kind)) {
    case Dimension::Angle: return "_rad";
    case Dimension::Dimensionless: return "";
    case Dimension::YawInertia: return "_kgm2";
    case Dimension::Mass: return "_kg";
    default: break;
  }
  return "_m";
}

json input_json(const scenario::UncertainInput& u) {
  const std::string sfx = offset_suffix(u);
  auto arr = [&](const std::array<double, 2>& a) {
    return u.components == 1 ? json::array({a[0]}) : json::array({a[0], a[1]});
  };
  return {{"target", u.target},
          {"kind", target_kind_name(u.kind)},
          {"vehicle", u.vehicle},
          {"edr", u.edr},
          {"components", u.components},
          {"distribution", distribution_name(u.distribution)},
          {"lo" + sfx, arr(u.lo)},
          {"hi" + sfx, arr(u.hi)},
          {"sigma" + sfx, arr(u.sigma)},
          {"truncate_sigma", u.truncate_sigma},
          {"relative", u.relative},
          {"axes", std::string(scenario::name(u.axes))},
          {"basis", u.basis}};
}

// ---------------------------------------------------------------------------------------------
// Reading a partial result: every missing or mistyped key is an InputError naming the file and key.

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError({file, 0, key}, what + " (expected a partial result written by `crashfit mc --shard`)");
  }
  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "missing key");
    return j.at(key);
  }
  double number(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number()) fail(path + key, "expected a number");
    return v.get<double>();
  }
  // A number, or null for ±inf (`inf` gives the sign).
  double number_or_inf(const json& j, const std::string& key, const std::string& path, double inf) const {
    const json& v = at(j, key, path);
    if (v.is_null()) return inf;
    if (!v.is_number()) fail(path + key, "expected a number or null");
    return v.get<double>();
  }
  std::uint64_t u64(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
      fail(path + key, "expected a non-negative integer");
    }
    return v.get<std::uint64_t>();
  }
  std::string str(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_string()) fail(path + key, "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_boolean()) fail(path + key, "expected true or false");
    return v.get<bool>();
  }
  const json& array(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_array()) fail(path + key, "expected an array");
    return v;
  }
};

constexpr const char* kPartialKind = "crashfit mc partial result";
constexpr int kPartialFormat = 1;

scenario::CorridorDef corridor_from(const Reader& rd, const json& j, const std::string& path) {
  scenario::CorridorDef c;
  const std::string model = rd.str(j, "model", path);
  if (const auto m = scenario::parse_name(model, scenario::kCorridorModels))
    c.model = *m;
  else
    rd.fail(path + "model", "unknown corridor model \"" + model + "\"");
  c.threshold_mps = rd.number(j, "threshold_mps", path);
  c.offset_mps = rd.number(j, "offset_mps", path);
  c.lower_fraction = rd.number(j, "lower_fraction", path);
  c.upper_fraction = rd.number(j, "upper_fraction", path);
  const std::string comp = rd.str(j, "components", path);
  const auto components = scenario::parse_name(comp, scenario::kCorridorComponents);
  if (!components) rd.fail(path + "components", "expected \"both\" or \"longitudinal\"");
  c.components = *components;
  return c;
}

scenario::UncertainInput input_from(const Reader& rd, const json& j, const std::string& path) {
  scenario::UncertainInput u;
  u.target = rd.str(j, "target", path);
  const std::string kind = rd.str(j, "kind", path);
  bool found = false;
  for (auto k : {scenario::UncertainTarget::Heading2In1, scenario::UncertainTarget::Restitution,
                 scenario::UncertainTarget::Centroid1, scenario::UncertainTarget::Centroid2,
                 scenario::UncertainTarget::YawInertia, scenario::UncertainTarget::Mass,
                 scenario::UncertainTarget::EdrPosition}) {
    if (kind == target_kind_name(k)) {
      u.kind = k;
      found = true;
    }
  }
  if (!found) rd.fail(path + "kind", "unknown input kind \"" + kind + "\"");
  u.vehicle = rd.str(j, "vehicle", path);
  u.edr = rd.str(j, "edr", path);
  u.components = static_cast<int>(rd.u64(j, "components", path));
  if (u.components != 1 && u.components != 2) rd.fail(path + "components", "expected 1 or 2");
  const std::string dist = rd.str(j, "distribution", path);
  if (const auto k = scenario::parse_name(dist, scenario::kDistributionKinds))
    u.distribution = *k;
  else
    rd.fail(path + "distribution", "unknown distribution \"" + dist + "\"");
  u.relative = rd.boolean(j, "relative", path);
  const std::string sfx = offset_suffix(u);
  auto arr = [&](const std::string& key, std::array<double, 2>& out) {
    const json& a = rd.array(j, key + sfx, path);
    if (a.size() != static_cast<std::size_t>(u.components))
      rd.fail(path + key + sfx, "expected one value per component");
    for (std::size_t c = 0; c < a.size(); ++c) {
      if (!a[c].is_number()) rd.fail(path + key + sfx, "expected numbers");
      out[c] = a[c].get<double>();
    }
  };
  arr("lo", u.lo);
  arr("hi", u.hi);
  arr("sigma", u.sigma);
  u.truncate_sigma = rd.number(j, "truncate_sigma", path);
  const std::string axes = rd.str(j, "axes", path);
  u.axes = scenario::parse_name(axes, scenario::kEdrAxes).value_or(scenario::EdrAxes::Vehicle);
  u.basis = rd.str(j, "basis", path);
  return u;
}

// ---------------------------------------------------------------------------------------------
// SVG helpers

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", x);
  return buf;
}

// A 1-2-5 step giving about `n` intervals over `span`.
double nice_step(double span, int n) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string tick_label(double x, double step) {
  const int dec = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  return fixed(x, dec);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

std::string mc_table(const McResult& r, DisplaySystem sys, const std::string& version) {
  const Display d{sys};
  const std::string V = d.unit(Dimension::Speed);
  std::string out;
  out += "crashfit mc: " + r.scenario_name + " (" + r.scenario_file + ")\n";
  out += "Monte Carlo of the closed-form correction (the paper's Tables 3, 5 and 7). crashfit " + version +
         ", scenario SHA-256 " + r.scenario_sha256 + ", seed " + std::to_string(r.seed) + ".\n";
  const std::uint64_t run = r.end - r.begin;
  out += "Trials: " + count(run);
  if (run != r.total_trials) out += " of " + count(r.total_trials);
  if (r.stopped_by_time_budget)
    out += " (stopped by the time budget; identical to a run of --trials " + count(run) + ")";
  if (r.merged_shards > 0) {
    out += ", merged from " + count(r.merged_shards) + " shards";
  } else {
    out += ", " + std::to_string(r.threads) + " thread" + (r.threads == 1 ? "" : "s") + ", " + fixed(r.wall_time_s, 2) +
           " s";
  }
  out += ". Correction thresholds: |R| <= " + fixed(r.correction.singular_det_R, 3) + " singular, < " +
         fixed(r.correction.warn_det_R, 2) + " near-singular.\n\n";

  out += "Uncertain inputs (offsets from the best value; the paper's Table 3)\n";
  if (r.inputs.empty()) {
    out += "  none: only the Δv corridor varies\n";
  } else {
    Table t{{"input", "distribution", "offsets", "basis"}, {}, {}};
    for (const auto& u : r.inputs)
      t.rows.push_back({u.target, distribution_name(u.distribution), offsets_text(u, d), u.basis});
    out += render(t);
  }

  for (std::size_t c = 0; c < r.corridors.size(); ++c) {
    out += "\n== Δv corridor: " + corridor_text(r.corridors[c], d) + "\n";
    Table t5{{"EDR", "Δv_x (" + V + ")", "Δv_y (" + V + ")", "Δv_x 2.5/50/97.5 %", "Δv_y 2.5/50/97.5 %"},
             {},
             {false, true, true, true, true}};
    Table t7{{"EDR", "closing speed (" + V + ")", "2.5/50/97.5 %"}, {}, {false, true, true}};
    Table other{
        {"EDR", "|Δv| (" + V + ")", "Δω (" + d.unit(Dimension::AngularRate) + ")",
         "PDOF (" + d.unit(Dimension::Angle) + ")", "|Δv| 2.5/50/97.5 %", "Δω 2.5/50/97.5 %", "PDOF 2.5/50/97.5 %"},
        {},
        {false, true, true, true, true, true, true}};
    for (const RunResult& x : r.runs) {
      if (x.corridor != c) continue;
      t5.rows.push_back({x.edr_id, extents(d, x, uncertainty::kDvX), extents(d, x, uncertainty::kDvY),
                         percentiles(d, x, uncertainty::kDvX), percentiles(d, x, uncertainty::kDvY)});
      t7.rows.push_back(
          {x.edr_id, extents(d, x, uncertainty::kClosingSpeed), percentiles(d, x, uncertainty::kClosingSpeed)});
      other.rows.push_back({x.edr_id, min_max(d, x, uncertainty::kDvMag), min_max(d, x, uncertainty::kDomega),
                            min_max(d, x, uncertainty::kPdof), percentiles(d, x, uncertainty::kDvMag),
                            percentiles(d, x, uncertainty::kDomega), percentiles(d, x, uncertainty::kPdof)});
    }
    out += "Δv at the CG, the paper's Table 5 layout: best +(max - best) -(best - min), or best [min, max] when a cut "
           "leaves the best estimate outside the kept trials\n" + render(t5);
    const bool closing_known = std::any_of(r.runs.begin(), r.runs.end(), [](const RunResult& x) { return x.closing_speed_known; });
    out += "\nClosing speed, the paper's Table 7 layout\n" +
           (closing_known ? render(t7)
                          : std::string("  n/a: the closing speed needs the closing direction (the paper's Appendix 1): give "
                                        "impact.at_rest (a vehicle stationary at impact) or a departure direction "
                                        "(impact.departure_1, departure_2)\n"));
    out += "\n|Δv|, Δω and PDOF: best [min, max]\n" + render(other);
  }

  out += "\nTrials by outcome (a failed trial is counted, not fatal)\n";
  Table f{{"EDR", "corridor", "trials", "ok", "singular", "no impulse", "invalid input", "no closing speed", "cut",
           "near-singular"},
          {},
          {false, false, true, true, true, true, true, true, true, true}};
  for (const RunResult& x : r.runs) {
    const std::uint64_t ok = x.trials - x.failed_total() - x.cut;
    f.rows.push_back({x.edr_id, uncertainty::corridor_model_name(r.corridors[x.corridor].model), count(x.trials),
                      count(ok), count(x.failed[0]), count(x.failed[1]), count(x.failed[2]), count(x.failed[3]),
                      count(x.cut), count(x.near_singular)});
  }
  out += render(f);
  out +=
      "\nmin and max are the extremes of the trials (the paper's definition); they grow slowly with the number of "
      "trials. Percentiles: nearest rank, located to 0.024 % of the value. The PDOF is kept within ±180 deg of "
      "the best estimate.\n";
  bool warned = false;
  for (const RunResult& x : r.runs) {
    if (x.best.status != uncertainty::TrialStatus::Ok || x.failed_total() > 0 || x.near_singular > 0) {
      if (!warned) out += "\nWarnings\n";
      warned = true;
      if (x.best.status != uncertainty::TrialStatus::Ok) {
        out += "  EDR " + x.edr_id + ": the best inputs give no correction (" +
               (x.best.status == uncertainty::TrialStatus::Singular ? "R is singular" : "the correction failed") +
               ")\n";
      }
      if (x.failed_total() > 0) {
        out += "  EDR " + x.edr_id + " (corridor " + uncertainty::corridor_model_name(r.corridors[x.corridor].model) +
               "): " + count(x.failed_total()) + " of " + count(x.trials) +
               " trials failed; the statistics are of the others. Near the R0 line |R| -> 0 (eqs. 79, 106).\n";
      }
      if (x.near_singular > 0) {
        out += "  EDR " + x.edr_id + " (corridor " + uncertainty::corridor_model_name(r.corridors[x.corridor].model) +
               "): " + count(x.near_singular) + " trials had |R| < " + fixed(r.correction.warn_det_R, 2) +
               ": reading errors amplified more than 4x (eqs. 124-125)\n";
      }
    }
  }
  return out;
}

json mc_json(const McResult& r, const std::string& version) {
  json j;
  j["crashfit_version"] = version;
  j["scenario"] = {{"name", r.scenario_name}, {"file", r.scenario_file}, {"sha256", r.scenario_sha256}};
  j["seed"] = r.seed;
  j["trials"] = r.end - r.begin;
  j["trials_requested"] = r.total_trials;
  j["stopped_by_time_budget"] = r.stopped_by_time_budget;
  j["threads"] = r.merged_shards > 0 ? json(nullptr) : json(r.threads);
  j["merged_shards"] = r.merged_shards;
  j["wall_time_s"] = r.wall_time_s;
  j["correction_thresholds"] = {{"singular_det_R", r.correction.singular_det_R},
                                {"warn_det_R", r.correction.warn_det_R}};
  json corridors = json::array();
  for (const auto& c : r.corridors) corridors.push_back(corridor_json(c));
  j["corridors"] = corridors;
  j["selection_cut"] = cut_json(r.cut);
  json inputs = json::array();
  for (const auto& u : r.inputs) inputs.push_back(input_json(u));
  j["inputs"] = inputs;
  j["percentile_method"] =
      "nearest rank, located to a bin of relative width 2^-12 and reported as its centre clamped to [min, max]";
  json edrs = json::array();
  for (const RunResult& x : r.runs) {
    json failed = {{"total", x.failed_total()}};
    for (int i = 0; i < uncertainty::kFailureReasons; ++i)
      failed[uncertainty::failure_name(i)] = x.failed[static_cast<std::size_t>(i)];
    json e = {{"id", x.edr_id},
              {"vehicle", x.vehicle_id},
              {"corridor", uncertainty::corridor_model_name(r.corridors[x.corridor].model)},
              {"corridor_index", x.corridor},
              {"trials", x.trials},
              {"ok", x.trials - x.failed_total() - x.cut},
              {"failed", failed},
              {"rejected_by_cut", x.cut},
              {"near_singular", x.near_singular}};
    for (int q = 0; q < uncertainty::kQuantities; ++q) e[json_key(q)] = stats_json(x, q);
    edrs.push_back(e);
  }
  j["edrs"] = edrs;
  return j;
}

json mc_partial_json(const McResult& r, const std::string& version) {
  json j;
  j["kind"] = kPartialKind;
  j["format"] = kPartialFormat;
  j["crashfit_version"] = version;
  j["scenario"] = {{"name", r.scenario_name}, {"file", r.scenario_file}, {"sha256", r.scenario_sha256}};
  j["display"] = r.display == DisplaySystem::US ? "us" : "si";
  j["seed"] = r.seed;
  j["total_trials"] = r.total_trials;
  j["begin"] = r.begin;
  j["end"] = r.end;
  j["shard"] = {{"index", r.shard.index}, {"count", r.shard.count}};
  j["stopped_by_time_budget"] = r.stopped_by_time_budget;
  j["threads"] = r.threads;
  j["wall_time_s"] = r.wall_time_s;
  json inputs = json::array();
  for (const auto& u : r.inputs) inputs.push_back(input_json(u));
  j["inputs"] = inputs;
  json corridors = json::array();
  for (const auto& c : r.corridors) corridors.push_back(corridor_json(c));
  j["corridors"] = corridors;
  j["selection_cut"] = cut_json(r.cut);
  j["correction_thresholds"] = {{"singular_det_R", r.correction.singular_det_R},
                                {"warn_det_R", r.correction.warn_det_R}};
  json runs = json::array();
  for (const RunResult& x : r.runs) {
    json stats = json::array();
    for (const QuantityStats& st : x.stats) {
      json bins = json::array();
      for (const auto& b : st.hist.bins) bins.push_back(json::array({b.key, b.count}));
      stats.push_back(
          {{"count", st.count}, {"min", finite_or_null(st.min)}, {"max", finite_or_null(st.max)}, {"bins", bins}});
    }
    json values = json::array();
    for (double v : x.best.values) values.push_back(v);
    runs.push_back(
        {{"edr", x.edr_id},
         {"vehicle", x.vehicle_id},
         {"corridor", x.corridor},
         {"trials", x.trials},
         {"failed", json(x.failed)},
         {"near_singular", x.near_singular},
         {"cut", x.cut},
         {"closing_speed_known", x.closing_speed_known},
         {"best",
          {{"status", static_cast<int>(x.best.status)}, {"near_singular", x.best.near_singular}, {"values", values}}},
         {"stats", stats}});
  }
  j["runs"] = runs;
  return j;
}

McResult mc_from_partial_json(const json& j, const std::string& file, const std::string& version) {
  const Reader rd{file};
  if (!j.is_object() || !j.contains("kind") || j["kind"] != kPartialKind) {
    rd.fail("kind", "not a partial Monte Carlo result");
  }
  if (rd.u64(j, "format", "") != static_cast<std::uint64_t>(kPartialFormat))
    rd.fail("format", "unknown format version");
  const std::string v = rd.str(j, "crashfit_version", "");
  if (v != version) {
    rd.fail("crashfit_version", "written by crashfit " + v + ", but this is crashfit " + version +
                                    ": merge shards with the crashfit that ran them, so that the merged result is "
                                    "exactly the single run");
  }
  McResult r;
  const json& sc = rd.at(j, "scenario", "");
  r.scenario_name = rd.str(sc, "name", "scenario.");
  r.scenario_file = rd.str(sc, "file", "scenario.");
  r.scenario_sha256 = rd.str(sc, "sha256", "scenario.");
  const std::string disp = rd.str(j, "display", "");
  r.display = disp == "si" ? DisplaySystem::SI : DisplaySystem::US;
  r.seed = rd.u64(j, "seed", "");
  r.total_trials = rd.u64(j, "total_trials", "");
  r.begin = rd.u64(j, "begin", "");
  r.end = rd.u64(j, "end", "");
  if (!(r.begin <= r.end && r.end <= r.total_trials)) rd.fail("end", "inconsistent trial range");
  const json& sh = rd.at(j, "shard", "");
  r.shard.index = rd.u64(sh, "index", "shard.");
  r.shard.count = rd.u64(sh, "count", "shard.");
  r.stopped_by_time_budget = rd.boolean(j, "stopped_by_time_budget", "");
  r.threads = static_cast<unsigned>(rd.u64(j, "threads", ""));
  r.wall_time_s = rd.number(j, "wall_time_s", "");
  const json& inputs = rd.array(j, "inputs", "");
  for (std::size_t i = 0; i < inputs.size(); ++i)
    r.inputs.push_back(input_from(rd, inputs[i], "inputs[" + std::to_string(i) + "]."));
  const json& corridors = rd.array(j, "corridors", "");
  for (std::size_t i = 0; i < corridors.size(); ++i) {
    r.corridors.push_back(corridor_from(rd, corridors[i], "corridors[" + std::to_string(i) + "]."));
  }
  const json& cut = rd.at(j, "selection_cut", "");
  if (!cut.is_null()) {
    r.cut.enabled = true;
    auto b = [&](const std::string& key, uncertainty::Bounds& out) {
      const json& x = rd.at(cut, key, "selection_cut.");
      out.lo = rd.number_or_inf(x, "lo", "selection_cut." + key + ".", -kInf);
      out.hi = rd.number_or_inf(x, "hi", "selection_cut." + key + ".", kInf);
    };
    b("dv1_magnitude_mps", r.cut.dv1_mag_mps);
    b("domega1_abs_radps", r.cut.domega1_abs_radps);
    b("domega2_abs_radps", r.cut.domega2_abs_radps);
  }
  const json& th = rd.at(j, "correction_thresholds", "");
  r.correction.singular_det_R = rd.number(th, "singular_det_R", "correction_thresholds.");
  r.correction.warn_det_R = rd.number(th, "warn_det_R", "correction_thresholds.");
  const json& runs = rd.array(j, "runs", "");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string p = "runs[" + std::to_string(i) + "].";
    const json& x = runs[i];
    RunResult run;
    run.edr_id = rd.str(x, "edr", p);
    run.vehicle_id = rd.str(x, "vehicle", p);
    run.corridor = rd.u64(x, "corridor", p);
    if (run.corridor >= r.corridors.size()) rd.fail(p + "corridor", "no such corridor");
    run.trials = rd.u64(x, "trials", p);
    const json& failed = rd.array(x, "failed", p);
    if (failed.size() != static_cast<std::size_t>(uncertainty::kFailureReasons))
      rd.fail(p + "failed", "expected 4 counts");
    for (std::size_t k = 0; k < failed.size(); ++k) {
      if (!failed[k].is_number_unsigned()) rd.fail(p + "failed", "expected non-negative integers");
      run.failed[k] = failed[k].get<std::uint64_t>();
    }
    run.near_singular = rd.u64(x, "near_singular", p);
    run.cut = rd.u64(x, "cut", p);
    run.closing_speed_known = rd.boolean(x, "closing_speed_known", p);
    const json& best = rd.at(x, "best", p);
    const std::uint64_t status = rd.u64(best, "status", p + "best.");
    if (status > static_cast<std::uint64_t>(uncertainty::TrialStatus::Cut))
      rd.fail(p + "best.status", "unknown status");
    run.best.status = static_cast<uncertainty::TrialStatus>(status);
    run.best.near_singular = rd.boolean(best, "near_singular", p + "best.");
    const json& values = rd.array(best, "values", p + "best.");
    if (values.size() != static_cast<std::size_t>(uncertainty::kQuantities))
      rd.fail(p + "best.values", "expected 6 values");
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!values[k].is_number()) rd.fail(p + "best.values", "expected numbers");
      run.best.values[k] = values[k].get<double>();
    }
    const json& stats = rd.array(x, "stats", p);
    if (stats.size() != static_cast<std::size_t>(uncertainty::kQuantities))
      rd.fail(p + "stats", "expected 6 quantities");
    for (std::size_t q = 0; q < stats.size(); ++q) {
      const std::string sp = p + "stats[" + std::to_string(q) + "].";
      QuantityStats& st = run.stats[q];
      st.count = rd.u64(stats[q], "count", sp);
      st.min = rd.number_or_inf(stats[q], "min", sp, kInf);
      st.max = rd.number_or_inf(stats[q], "max", sp, -kInf);
      const json& bins = rd.array(stats[q], "bins", sp);
      std::uint64_t total = 0;
      for (const json& b : bins) {
        if (!b.is_array() || b.size() != 2 || !b[0].is_number_unsigned() || !b[1].is_number_unsigned()) {
          rd.fail(sp + "bins", "expected [key, count] pairs");
        }
        const auto key = b[0].get<std::uint64_t>();
        const auto n = b[1].get<std::uint64_t>();
        if (key > 0xFFFFFFFFull || n == 0 || (!st.hist.bins.empty() && key <= st.hist.bins.back().key)) {
          rd.fail(sp + "bins", "bins must have keys in increasing order and positive counts");
        }
        st.hist.bins.push_back({static_cast<std::uint32_t>(key), n});
        total += n;
      }
      if (total != st.count) rd.fail(sp + "bins", "the bins' counts do not add up to count");
    }
    r.runs.push_back(std::move(run));
  }
  return r;
}

HistogramSvgDef histogram_svg_defaults() {
  HistogramSvgDef d;
  d.width_px = 760.0;
  d.height_px = 440.0;
  d.bins = 50;
  return d;
}

std::string histogram_svg(const McResult& r, const RunResult& run, int q, DisplaySystem sys,
                          const HistogramSvgDef& def) {
  const Display d{sys};
  const Dimension dim = dimension_of(q);
  const std::string unit = d.unit(dim);
  const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
  const std::string corridor = uncertainty::corridor_model_name(r.corridors[run.corridor].model);
  const double W = def.width_px, H = def.height_px;
  const double left = 80, right = 20, top = 78, bottom = 58;
  const double pw = W - left - right, ph = H - top - bottom;
  std::string svg =
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(W) + "\" height=\"" + num(H) +
      "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += "<text x=\"10\" y=\"20\" font-size=\"13\">" +
         xml_escape("EDR " + run.edr_id + " (" + run.vehicle_id + "), corridor " + corridor + ": " + long_name(q) +
                ", in " + unit) +
         "</text>\n";
  const std::uint64_t n = has_values(run, q) ? st.count : 0;
  if (n == 0) {
    svg += "<text x=\"10\" y=\"44\">" +
           xml_escape("No trial gave this quantity (" + std::to_string(run.trials) + " trials, " +
                  std::to_string(run.failed_total()) + " failed)") +
           "</text>\n</svg>\n";
    return svg;
  }
  double lo = d.conv(st.min, dim), hi = d.conv(st.max, dim);
  if (!(hi > lo)) {
    const double pad = std::max(1e-9, 1e-3 * std::abs(lo));
    lo -= pad;
    hi += pad;
  }
  const int nb = std::max(1, def.bins);
  const double bw = (hi - lo) / nb;
  std::vector<std::uint64_t> counts(static_cast<std::size_t>(nb), 0);
  for (const auto& b : st.hist.bins) {
    const double x = d.conv(std::clamp(uncertainty::bin_centre(b.key), st.min, st.max), dim);
    const int i = std::clamp(static_cast<int>(std::floor((x - lo) / bw)), 0, nb - 1);
    counts[static_cast<std::size_t>(i)] += b.count;
  }
  const std::uint64_t cmax = *std::max_element(counts.begin(), counts.end());
  const double p25 = d.conv(*uncertainty::percentile(st, 25), dim);
  const double p975 = d.conv(*uncertainty::percentile(st, 975), dim);
  const int dec = decimals_of(q) + 1;
  std::string sub = "Histogram of " + std::to_string(n) + " Monte Carlo trials (" + std::to_string(run.trials) +
                    " run, " + std::to_string(run.failed_total()) + " failed), " + std::to_string(nb) + " bins of " +
                    fixed(bw, dec + 1) + " " + unit + " from the minimum to the maximum.";
  svg += "<text x=\"10\" y=\"40\" fill=\"#333\">" + xml_escape(sub) + "</text>\n";
  std::string legend = "Red: best estimate";
  if (has_best(run, q))
    legend += " " + fixed(d.conv(run.best.values[static_cast<std::size_t>(q)], dim), dec) + " " + unit;
  legend +=
      ". Blue dashed: 2.5 % and 97.5 % percentiles, " + fixed(p25, dec) + " and " + fixed(p975, dec) + " " + unit + ".";
  svg += "<text x=\"10\" y=\"58\" fill=\"#333\">" + xml_escape(legend) + "</text>\n";

  auto px = [&](double x) { return left + (x - lo) / (hi - lo) * pw; };
  auto py = [&](double c) { return top + ph - c / static_cast<double>(cmax) * ph; };
  for (int i = 0; i < nb; ++i) {
    const std::uint64_t c = counts[static_cast<std::size_t>(i)];
    if (c == 0) continue;
    const double x0 = px(lo + i * bw), x1 = px(lo + (i + 1) * bw);
    svg += "<rect x=\"" + num(x0) + "\" y=\"" + num(py(static_cast<double>(c))) + "\" width=\"" +
           num(std::max(0.5, x1 - x0 - 0.5)) + "\" height=\"" + num(top + ph - py(static_cast<double>(c))) +
           "\" fill=\"#9aa9bd\"/>\n";
  }
  // Axes, ticks and labels.
  svg += "<line x1=\"" + num(left) + "\" y1=\"" + num(top + ph) + "\" x2=\"" + num(left + pw) + "\" y2=\"" +
         num(top + ph) + "\" stroke=\"black\"/>\n<line x1=\"" + num(left) + "\" y1=\"" + num(top) + "\" x2=\"" +
         num(left) + "\" y2=\"" + num(top + ph) + "\" stroke=\"black\"/>\n";
  const double xs = nice_step(hi - lo, 6);
  for (double x = std::ceil(lo / xs) * xs; x <= hi + 1e-9 * xs; x += xs) {
    svg += "<line x1=\"" + num(px(x)) + "\" y1=\"" + num(top + ph) + "\" x2=\"" + num(px(x)) + "\" y2=\"" +
           num(top + ph + 5) + "\" stroke=\"black\"/><text x=\"" + num(px(x)) + "\" y=\"" + num(top + ph + 18) +
           "\" text-anchor=\"middle\">" + tick_label(x, xs) + "</text>\n";
  }
  const double ys = nice_step(static_cast<double>(cmax), 5);
  for (double c = 0; c <= static_cast<double>(cmax) + 1e-9; c += ys) {
    svg += "<line x1=\"" + num(left - 5) + "\" y1=\"" + num(py(c)) + "\" x2=\"" + num(left) + "\" y2=\"" + num(py(c)) +
           "\" stroke=\"black\"/><text x=\"" + num(left - 8) + "\" y=\"" + num(py(c) + 4) + "\" text-anchor=\"end\">" +
           tick_label(c, ys) + "</text>\n";
  }
  svg += "<text x=\"" + num(left + pw / 2) + "\" y=\"" + num(H - 14) + "\" text-anchor=\"middle\">" +
         xml_escape(std::string(short_name(q)) + " (" + unit + ")") + "</text>\n";
  svg += "<text x=\"16\" y=\"" + num(top + ph / 2) + "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " +
         num(top + ph / 2) + ")\">trials per bin</text>\n";
  // The markers.
  auto vline = [&](double x, const std::string& style) {
    if (x < lo || x > hi) return;
    svg += "<line x1=\"" + num(px(x)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(px(x)) + "\" y2=\"" + num(top + ph) +
           "\" " + style + "/>\n";
  };
  vline(p25, "stroke=\"#1f4fbf\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"");
  vline(p975, "stroke=\"#1f4fbf\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"");
  if (has_best(run, q))
    vline(d.conv(run.best.values[static_cast<std::size_t>(q)], dim), "stroke=\"#c0392b\" stroke-width=\"2\"");
  svg += "</svg>\n";
  return svg;
}

std::vector<std::pair<std::string, std::string>> mc_histograms(const McResult& r, DisplaySystem display,
                                                               const HistogramSvgDef& def) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const RunResult& run : r.runs) {
    for (int q = 0; q < uncertainty::kQuantities; ++q) {
      if (q == uncertainty::kClosingSpeed && !run.closing_speed_known) continue;
      out.emplace_back("mc_" + run.vehicle_id + "_" + run.edr_id + "_" + file_stem(q) + "_corridor-" +
                           uncertainty::corridor_model_name(r.corridors[run.corridor].model) + ".svg",
                       histogram_svg(r, run, q, display, def));
    }
  }
  return out;
}

}  // namespace crashfit::report
