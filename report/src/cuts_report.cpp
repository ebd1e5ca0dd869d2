#include "report/cuts_report.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "provenance.h"
#include "report/table.h"
#include "uncertainty/corridor.h"

namespace crashfit::report {

namespace {

using nlohmann::json;
using units::Dimension;
using units::DisplaySystem;

std::string unit(Dimension d, DisplaySystem s) { return std::string(units::display_unit(d, s)); }
double conv(double si, Dimension d, DisplaySystem s) { return units::from_si(si, units::display_unit(d, s)); }

// "[2.31, 7.80] mph"; an infinite upper limit is "unbounded".
std::string bounds_text(const uncertainty::Bounds& b, Dimension d, DisplaySystem s, int decimals) {
  const std::string hi = std::isfinite(b.hi) ? fixed(conv(b.hi, d, s), decimals) : "unbounded";
  return pair_text('[', fixed(conv(b.lo, d, s), decimals), hi, ']') + " " + unit(d, s);
}

json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json bounds_json(const uncertainty::Bounds& b) { return {{"lo", finite_or_null(b.lo)}, {"hi", finite_or_null(b.hi)}}; }

json range_json(const std::array<double, 2>& r) { return json::array({r[0], r[1]}); }

std::string percent(double f) { return fixed(100.0 * f, 2) + " %"; }

// The trajectory solver's settings, as every report records them (CONVENTIONS.md), the rest
// thresholds in display units.
std::string solver_text(const sim::TrajectoryDef& t, DisplaySystem s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "trajectory: CVODE %s, rtol %.1e, atol %.1e, t_max %.0f s, rest below ",
                sim::method_title(t.method), t.rtol, t.atol, t.t_max_s);
  return buf + units::format_quantity(t.rest_speed_mps, Dimension::Speed, s, 3) + " and " +
         units::format_quantity(t.rest_yaw_rate_radps, Dimension::AngularRate, s, 3);
}

json solver_json(const sim::TrajectoryDef& t) {
  return {{"method", sim::method_name(t.method)},
          {"rtol", t.rtol},
          {"atol", t.atol},
          {"t_max_s", t.t_max_s},
          {"rest_speed_mps", t.rest_speed_mps},
          {"rest_yaw_rate_radps", t.rest_yaw_rate_radps}};
}

// The opening both studies' JSON share: the provenance, the seed, the count of samples or trials
// (under `count_key`), the threads, the wall time and the trajectory solver's settings.
template <class Study>
json study_json(const Study& r, const char* count_key, std::uint64_t count, const std::string& version) {
  json j = provenance_json(version, r.scenario_name, r.scenario_file, r.scenario_sha256);
  j["seed"] = r.seed;
  j[count_key] = count;
  j["threads"] = r.threads;
  j["wall_time_s"] = r.wall_time_s;
  j["trajectory_solver"] = solver_json(r.trajectory);
  return j;
}

json weighted_stats_json(const std::optional<uncertainty::WeightedStats>& w) {
  if (!w) return nullptr;
  return {{"count", w->count},          {"weight_sum", w->weight_sum}, {"effective_samples", w->effective_samples},
          {"mean", w->mean},            {"min", w->min},               {"max", w->max},
          {"p2_5", w->p2_5},            {"p50", w->p50},               {"p97_5", w->p97_5}};
}

}  // namespace

std::string cuts_table(const uncertainty::CutsResult& r, DisplaySystem d, const std::string& version) {
  std::string out;
  out += "crashfit " + version + ": selection cuts from post-impact simulation\n";
  out += "scenario: " + r.scenario_name + " (" + r.scenario_file + ", SHA-256 " + r.scenario_sha256 + ")\n";
  out += "seed " + std::to_string(r.seed) + ", " + std::to_string(r.samples) + " samples, " +
         std::to_string(r.threads) + " threads, " + fixed(r.wall_time_s, 2) + " s\n" + solver_text(r.trajectory, d) +
         "\n\n";
  const auto& g = r.ranges;
  out += "Sampled (uniform): |Δv1| in " + bounds_text({g.dv1_mps[0], g.dv1_mps[1]}, Dimension::Speed, d, 2) +
         ", direction of Δv1 in " + bounds_text({g.dv1_direction_rad[0], g.dv1_direction_rad[1]}, Dimension::Angle, d, 1) +
         "; Δω1 = (r_1P × Δv1)/k1² (eq. 67)";
  if (g.domega2_radps) {
    out += "; Δω2 in " + bounds_text({(*g.domega2_radps)[0], (*g.domega2_radps)[1]}, Dimension::AngularRate, d, 1) +
           ", Δv2 = -(m1/m2)·Δv1 (eq. 102)";
  }
  out += "\n\n";
  Table t{{"samples", "accepted", "not at rest", "solver failures", "acceptance"}, {}, {true, true, true, true, true}};
  t.rows.push_back({std::to_string(r.samples), std::to_string(r.accepted), std::to_string(r.not_at_rest),
                    std::to_string(r.sim_failures), percent(r.acceptance_fraction())});
  out += render(t);
  out += "acceptance = accepted / (samples - failed); a failed simulation is counted, not fatal.\n\n";
  if (!r.cut) {
    out += "No sample's rest lies within the tolerances: no bounds. Widen the sampling ranges or the tolerances "
           "of [uncertainty.cuts].\n";
    return out;
  }
  Table b{{"bound", "from accepted samples"}, {}, {false, false}};
  b.rows.push_back({"|Δv1|", bounds_text(r.cut->dv1_mag_mps, Dimension::Speed, d, 2)});
  b.rows.push_back({"|Δω1|", bounds_text(r.cut->domega1_abs_radps, Dimension::AngularRate, d, 1)});
  b.rows.push_back({"|Δω2|", r.domega2_simulated ? bounds_text(r.cut->domega2_abs_radps, Dimension::AngularRate, d, 1)
                                                 : std::string("unbounded (vehicle 2 has no documented rest)")});
  out += render(b);
  return out;
}

json cuts_json(const uncertainty::CutsResult& r, const std::string& version) {
  json j = study_json(r, "samples", r.samples, version);
  json ranges = {{"dv1_magnitude_mps", range_json(r.ranges.dv1_mps)},
                 {"dv1_direction_rad", range_json(r.ranges.dv1_direction_rad)}};
  ranges["domega2_radps"] = r.ranges.domega2_radps ? range_json(*r.ranges.domega2_radps) : json(nullptr);
  j["ranges"] = ranges;
  j["accepted"] = r.accepted;
  j["failed"] = {{"total", r.failed()}, {"not_at_rest", r.not_at_rest}, {"solver_failure", r.sim_failures}};
  j["acceptance_fraction"] = r.acceptance_fraction();
  j["domega2_simulated"] = r.domega2_simulated;
  if (r.cut) {
    j["bounds"] = {{"dv1_magnitude_mps", bounds_json(r.cut->dv1_mag_mps)},
                   {"domega1_abs_radps", bounds_json(r.cut->domega1_abs_radps)},
                   {"domega2_abs_radps", bounds_json(r.cut->domega2_abs_radps)}};
  } else {
    j["bounds"] = nullptr;
  }
  return j;
}

std::string mc_cut_summary(const uncertainty::McResult& r, DisplaySystem d) {
  if (!r.cut.enabled) return "";
  std::string out = "Selection cuts from post-impact simulation (`crashfit cuts`): |Δv1| in " +
                    bounds_text(r.cut.dv1_mag_mps, Dimension::Speed, d, 2) + ", |Δω1| in " +
                    bounds_text(r.cut.domega1_abs_radps, Dimension::AngularRate, d, 1) + ", |Δω2| in " +
                    bounds_text(r.cut.domega2_abs_radps, Dimension::AngularRate, d, 1) + "\n";
  Table t{{"EDR", "corridor", "trials", "failed", "cut", "kept", "acceptance"}, {}, {false, false, true, true, true, true, true}};
  for (const auto& x : r.runs) {
    const std::uint64_t valid = x.trials - x.failed_total();
    const std::uint64_t kept = valid - x.cut;
    t.rows.push_back({x.edr_id, uncertainty::corridor_model_name(r.corridors[x.corridor].model), std::to_string(x.trials),
                      std::to_string(x.failed_total()), std::to_string(x.cut), std::to_string(kept),
                      valid > 0 ? percent(static_cast<double>(kept) / static_cast<double>(valid)) : "-"});
  }
  out += render(t) + "The ranges below are those of the kept trials (the paper's Figures 24-25).\n\n";
  return out;
}

json mc_cut_acceptance_json(const uncertainty::McResult& r) {
  json a = json::array();
  for (const auto& x : r.runs) {
    const std::uint64_t valid = x.trials - x.failed_total();
    a.push_back({{"id", x.edr_id},
                 {"corridor", uncertainty::corridor_model_name(r.corridors[x.corridor].model)},
                 {"acceptance_fraction", valid > 0 ? json(static_cast<double>(valid - x.cut) / static_cast<double>(valid))
                                                   : json(nullptr)}});
  }
  return a;
}

std::string weighted_table(const uncertainty::WeightedResult& r, DisplaySystem d, const std::string& version) {
  std::string out;
  out += "crashfit " + version + ": closing speed weighted by the likelihood of the rest residual\n";
  out += "scenario: " + r.scenario_name + " (" + r.scenario_file + ", SHA-256 " + r.scenario_sha256 + ")\n";
  out += "seed " + std::to_string(r.seed) + ", " + std::to_string(r.trials) + " trials per EDR and corridor, " +
         std::to_string(r.threads) + " threads, " + fixed(r.wall_time_s, 2) + " s\n" + solver_text(r.trajectory, d) + "\n";
  out += "Each trial's vehicle is simulated to rest from its corrected Δv and Δω; weight exp(-χ²/2), χ² = Σ "
         "(residual/tolerance)² over the documented rest components ([uncertainty.cuts] tolerances as one σ).\n\n";
  const std::string u = unit(Dimension::Speed, d);
  Table t{{"EDR", "corridor", "prior p2.5 / p50 / p97.5 (" + u + ")", "posterior p2.5 / p50 / p97.5 (" + u + ")",
           "posterior mean", "effective samples", "failed", "not at rest"},
          {},
          {false, false, true, true, true, true, true, true}};
  auto triple = [&](const std::optional<uncertainty::WeightedStats>& w) {
    if (!w) return std::string("-");
    return fixed(conv(w->p2_5, Dimension::Speed, d), 2) + " / " + fixed(conv(w->p50, Dimension::Speed, d), 2) + " / " +
           fixed(conv(w->p97_5, Dimension::Speed, d), 2);
  };
  for (const auto& x : r.runs) {
    const auto& post = x.closing_speed_posterior;
    t.rows.push_back({x.edr_id, uncertainty::corridor_model_name(r.corridors[x.corridor].model),
                      triple(x.closing_speed_prior), triple(post),
                      post ? fixed(conv(post->mean, Dimension::Speed, d), 2) : "-",
                      post ? fixed(post->effective_samples, 1) : "-", std::to_string(x.failed),
                      std::to_string(x.sim_failed)});
  }
  out += render(t);
  out += "prior: the same trials unweighted. Effective samples: Kish's (Σw)²/Σw²; few of them mean a posterior "
         "resting on few trials (run more --trials).\n";
  return out;
}

json weighted_json(const uncertainty::WeightedResult& r, const std::string& version) {
  json j = study_json(r, "trials", r.trials, version);
  j["weight"] = "likelihood: exp(-chi2/2), chi2 = sum of (rest residual / tolerance)^2";
  json edrs = json::array();
  for (const auto& x : r.runs) {
    edrs.push_back({{"id", x.edr_id},
                    {"vehicle", x.vehicle_id},
                    {"corridor", uncertainty::corridor_model_name(r.corridors[x.corridor].model)},
                    {"trials", x.trials},
                    {"failed", x.failed},
                    {"not_at_rest", x.sim_failed},
                    {"closing_speed_mps", {{"prior", weighted_stats_json(x.closing_speed_prior)},
                                           {"posterior", weighted_stats_json(x.closing_speed_posterior)}}}});
  }
  j["edrs"] = edrs;
  return j;
}

}  // namespace crashfit::report
