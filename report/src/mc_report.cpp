#include "report/mc_report.h"

#include <algorithm>

#include "report/format.h"
#include "mc_quantity.h"
#include "report/table.h"
#include "uncertainty/corridor.h"
#include "uncertainty/mc_shard.h"

namespace crashfit::report {

namespace {

using namespace mc;  // the quantities as the outputs show them (report/src/mc_quantity.h)
using uncertainty::distribution_name;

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

std::string corridor_text(const scenario::CorridorSpec& c, const Display& d) {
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

// An input's offsets as the report shows them: "±5.0 deg", "±4.8 %", "(±4.00 in, ±2.00 in)",
// "([-12.00, 0.00] in, ±0.00 in)", "σ 2.0 deg, truncated at ±4σ".
std::string offsets_text(const scenario::UncertainInput& u, const Display& d) {
  const Dimension dim = uncertainty::input_dimension(u.kind);
  // Positions in inches (US) or centimetres (SI), which is how Table 3 gives them.
  // A relative offset is in % of the best value.
  const std::string unit = u.relative                          ? std::string("%")
                           : dim == Dimension::Length          ? std::string(d.sys == DisplaySystem::US ? "in" : "cm")
                           : dim == Dimension::Dimensionless ? std::string()
                                                             : d.unit(dim);
  auto conv = [&](double si) {
    if (u.relative) return 100.0 * si;
    return dim == Dimension::Dimensionless ? si : units::from_si(si, unit);
  };
  const int dec = dim == Dimension::Dimensionless ? 3 : 2;
  const std::string suffix = unit.empty() ? "" : " " + unit;
  auto one = [&](std::size_t c) {
    if (u.distribution == scenario::DistributionKind::Normal) return "σ " + fixed(conv(u.sigma[c]), dec) + suffix;
    if (u.lo[c] == -u.hi[c]) return "±" + fixed(conv(u.hi[c]), dec) + suffix;
    return pair_text('[', fixed(conv(u.lo[c]), dec), fixed(conv(u.hi[c]), dec), ']') + suffix;
  };
  std::string s = u.components == 1 ? one(0) : pair_text('(', one(0), one(1), ')');
  if (u.distribution == scenario::DistributionKind::Normal) s += ", truncated at ±" + fixed(u.truncate_sigma, 1) + "σ";
  if (u.kind == scenario::UncertainTarget::EdrPosition) {
    s += u.axes == scenario::EdrAxes::Vehicle ? " along the vehicle's axes" : " along the module's axes";
  }
  return s;
}

std::string count(std::uint64_t n) { return std::to_string(n); }

}  // namespace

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

}  // namespace crashfit::report
