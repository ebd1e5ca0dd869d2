#include "html_parts.h"

#include "report/fit_report.h"
#include "report/map_report.h"
#include "markup.h"
#include "report/mc_histogram.h"
#include "report/mc_report.h"
#include "report/posterior_report.h"
#include "uncertainty/corridor.h"

namespace crashfit::report::html {

std::string monte_carlo_section(const uncertainty::McResult& mc, const Display& d, const HtmlReportDef& def,
                                const std::string& version) {
  const std::string V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate), A = d.unit(Dimension::Angle);
  std::string out = "<section id=\"monte-carlo\"><h2>Monte Carlo</h2>\n";
  out += "<p>" + std::to_string(mc.end - mc.begin) + " trials per EDR and corridor, the scenario's [uncertainty] inputs "
         "sampled per trial (the paper's Table 3); best estimate from the best inputs, the 2.5 % and 97.5 % percentiles "
         "and the extremes of the trials (the paper's Tables 5 and 7).</p>\n";
  Table t{{"EDR", "vehicle", "corridor", "failed", "quantity", "best", "2.5 %", "median", "97.5 %", "min", "max"},
          {},
          {false, false, false, true, false, true, true, true, true, true, true}};
  struct Shown {
    int q;
    std::string label;
    Dimension dim;
  };
  const Shown shown[] = {{uncertainty::kDvMag, "|Δv| (" + V + ")", Dimension::Speed},
                         {uncertainty::kDomega, "Δω (" + W + ")", Dimension::AngularRate},
                         {uncertainty::kPdof, "PDOF (" + A + ")", Dimension::Angle},
                         {uncertainty::kClosingSpeed, "closing speed (" + V + ")", Dimension::Speed}};
  for (const auto& run : mc.runs) {
    // The corridor's name as the command line spells it (--corridor paper|none|FILE: "custom").
    const std::string corridor =
        run.corridor < mc.corridors.size() ? uncertainty::corridor_model_name(mc.corridors[run.corridor].model) : "none";
    bool first = true;
    for (const Shown& q : shown) {
      if (q.q == uncertainty::kClosingSpeed && !run.closing_speed_known) continue;
      const auto& st = run.stats[static_cast<std::size_t>(q.q)];
      auto at = [&](int per_mille) {
        const auto v = uncertainty::percentile(st, per_mille);
        return v ? d.num(*v, q.dim, 2) : std::string("–");
      };
      t.rows.push_back({first ? run.edr_id : "", first ? run.vehicle_id : "", first ? corridor : "",
                        first ? std::to_string(run.failed_total()) : "", q.label,
                        d.num(run.best.values[static_cast<std::size_t>(q.q)], q.dim, 2), at(25), at(500), at(975), at(0),
                        at(1000)});
      first = false;
    }
  }
  out += html_table(t);
  out += "<div class=\"histograms\">\n";
  for (const auto& run : mc.runs) {
    const auto& h = def.histogram;
    out += "<figure>" + scalable(histogram_svg(mc, run, uncertainty::kDvMag, d.sys, h), h.width_px, h.height_px) + "</figure>\n";
    if (run.closing_speed_known) {
      out += "<figure>" + scalable(histogram_svg(mc, run, uncertainty::kClosingSpeed, d.sys, h), h.width_px, h.height_px) +
             "</figure>\n";
    }
  }
  out += "</div>\n";
  out += as_printed("crashfit mc", mc_table(mc, d.sys, version));
  return out + "</section>\n";
}

std::string fit_section(const FitCase& f, const Display& d, const std::string& version) {
  const optimizer::FitResult& r = f.result;
  const optimizer::FitProblem& p = f.problem;
  std::string out = "<section id=\"fit\"><h2>Fit to the evidence</h2>\n";
  out += "<p>Configuration " + xml_escape(p.variant.empty() ? std::string("[fit]") : "[fit.variants." + p.variant + "]") +
         (p.description.empty() ? "" : ": " + xml_escape(p.description)) + ". " + xml_escape(independence_text(p)) + "</p>\n";
  out += "<p>" + std::to_string(r.evaluations) + " simulations of the event (" + std::to_string(r.failed_evaluations) +
         " failed, penalised and counted), " + fixed(r.wall_s, 2) + " s; global stage: " + xml_escape(r.global_status) +
         "; local stage: " + xml_escape(r.local_status) + ". Profile: the range of each parameter with the objective within " +
         fixed(r.options.profile_threshold, 1) + " of the best, the other parameters re-optimised (" +
         std::to_string(r.profile_evaluations) + " more simulations, " + fixed(r.profile_wall_s, 2) + " s).</p>\n";
  if (!r.solver_failure.empty()) out += "<p class=\"failed\">Solver failure: " + xml_escape(r.solver_failure) + "</p>\n";
  if (!r.best.ok) {
    return out + "<p class=\"failed\">No evaluation succeeded: " + xml_escape(r.best.failure) + "</p>\n" +
           as_printed("crashfit fit", fit_table(p, r, f.cross_check, d.sys, version)) + "</section>\n";
  }
  if (!r.quality.consistent) {
    out += "<p class=\"failed\">The fit does not reproduce the evidence: " + xml_escape(r.quality.reason) + ".</p>\n";
  }
  Table pt{{"parameter", "unit", "profile low", "profile high", "determined by the evidence", "best", "initial", "lower bound",
            "upper bound"},
           {},
           {false, false, true, true, false, true, true, true, true}};
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    const auto& q = p.parameters[i];
    const int dec = q.dimension == Dimension::Dimensionless ? 3 : 2;
    auto v = [&](double si, int decimals) { return parameter_value(q, d.sys, si, decimals); };
    std::string lo = "–", hi = "–";
    if (i < r.profiles.size()) {
      lo = v(r.profiles[i].lower, dec) + (r.profiles[i].lower_at_bound ? " (bound)" : "");
      hi = v(r.profiles[i].upper, dec) + (r.profiles[i].upper_at_bound ? " (bound)" : "");
    }
    pt.rows.push_back({q.name, parameter_unit(q, d.sys), lo, hi, determination_text(r, i), v(r.x_best[i], dec + 1),
                       v(q.def.initial, dec), v(q.def.lower, dec), v(q.def.upper, dec)});
  }
  out += html_table(pt, "Free parameters: the profile intervals, whether the evidence determines each, the best values");
  Table tt{{"target", "component", "simulated", "documented", "tolerance", "residual"}, {}, {false, false, true, true, true, true}};
  for (const auto& t : r.best.targets) {
    bool first = true;
    for (const auto& res : t.residuals) {
      const std::string u = d.unit(res.dimension);
      tt.rows.push_back({first ? t.name : "", res.name + (u.empty() ? "" : " (" + u + ")"), d.num(res.simulated, res.dimension, 2),
                         d.num(res.documented, res.dimension, 2), d.num(res.tolerance, res.dimension, 2), fixed(res.scaled, 3)});
      first = false;
    }
  }
  tt.rows.push_back({"objective (Σ residual²)", "", "", "", "", fixed(r.best.objective, 4)});
  out += html_table(tt, "Targets: residual = (simulated − documented) / tolerance");
  out += "<p>Quality: largest |residual| " + fixed(r.quality.max_abs_residual, 3) + " (limit " +
         fixed(r.options.inconsistent_residual, 1) + "), objective " + fixed(r.quality.objective, 4) + " (limit " +
         fixed(r.quality.objective_limit, 2) + ", the " + fixed(100.0 * (1.0 - r.options.inconsistent_probability), 1) +
         " % quantile of chi-square with " + std::to_string(r.quality.residuals) + " degrees of freedom): " +
         (r.quality.consistent ? "the fit reproduces the evidence." : "<span class=\"failed\">inconsistent</span>.") + "</p>\n";
  const std::string V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate);
  Table ct{{"vehicle", "source", "fit Δv (" + V + ")", "measured Δv (" + V + ")", "|difference| (" + V + ")", "fit Δω (" + W + ")",
            "measured Δω (" + W + ")", "note"},
           {},
           {false, false, true, true, true, true, true, false}};
  auto pair = [&](const Vec2& v) { return d.vec(v, Dimension::Speed, 2); };
  for (const auto& row : f.cross_check) {
    const bool has_dv = row.dv_measured_B_mps.has_value();
    ct.rows.push_back({row.vehicle, row.source, has_dv ? pair(row.dv_fit_B_mps) : "", has_dv ? pair(*row.dv_measured_B_mps) : "",
                       has_dv ? d.num((row.dv_fit_B_mps - *row.dv_measured_B_mps).norm(), Dimension::Speed, 2) : "",
                       d.num(row.domega_fit_radps, Dimension::AngularRate, 1),
                       row.domega_measured_radps ? d.num(*row.domega_measured_radps, Dimension::AngularRate, 1) : "", row.note});
  }
  out += html_table(ct, "Cross-check: the fitted Δv and Δω at the CG (vehicle frame at impact) beside each EDR corrected to "
                        "the CG with the fitted geometry (eqs. 61-84) and the laboratory instruments");
  out += "<p class=\"note\">" + xml_escape(independence_text(p));
  bool undetermined = false;
  for (const auto& pr : r.profiles) undetermined = undetermined || !pr.determined;
  if (undetermined) out += " " + xml_escape(best_point_caveat());
  out += "</p>\n<div class=\"histograms\">\n";
  if (!r.profiles.empty()) {
    out += "<figure class=\"wide\">" + scalable(fit_profiles_svg(p, r, d.sys)) +
           "<figcaption>Profiles: the objective above the best against each parameter, the others re-optimised; the "
           "interval is where it stays within " + fixed(r.options.profile_threshold, 0) + "</figcaption></figure>\n";
  }
  out += "<figure>" + scalable(fit_trace_svg(r)) + "<figcaption>Convergence: the objective of each evaluation and the best so far"
         "</figcaption></figure>\n</div>\n";
  out += as_printed("crashfit fit", fit_table(p, r, f.cross_check, d.sys, version));
  return out + "</section>\n";
}

std::string posterior_section(const optimizer::FitProblem& p, const inference::EventPosterior& r, const Display& d) {
  std::string out = "<section id=\"posterior\"><h2>Posterior: what the evidence determines</h2>\n";
  out += "<p>The free parameters of the fit as a distribution given its targets, on the full simulator: each target's "
         "residual Gaussian with its tolerance (or its own sigma) as σ, each parameter's prior as the file gives it "
         "(uniform over its bounds unless stated). " + xml_escape(sampler_line(r)) + "</p>\n";
  for (const auto& w : r.warnings) out += "<p class=\"failed\">Warning: " + xml_escape(w) + "</p>\n";
  if (r.parameters.empty()) return out + "</section>\n";
  out += html_table(posterior_quantity_table(p, r, d.sys),
                    "Each quantity: its prior's central 95 % beside the posterior's median and central 95 % and 90 % intervals");
  if (!r.predictive.empty()) {
    out += html_table(posterior_predictive_table(r, d.sys), "The posterior predictive of every target (" +
                                                                std::to_string(r.predictive.front().draws) +
                                                                " nearly independent draws simulated to rest)");
  }
  for (const std::string& line : probability_lines(r)) out += "<p>" + xml_escape(line) + "</p>\n";
  out += "<figure>" + posterior_corner_svg(p, r, d.sys) +
         "<figcaption>Corner plot: each parameter's marginal (2.5, 50 and 97.5 % marked, the prior's 95 % shaded, a documented "
         "speed as a reference line) and every pair's scatter. Separate clouds are separate modes.</figcaption></figure>\n";
  out += "<figure>" + posterior_trace_svg(p, r, d.sys) +
         "<figcaption>Trace of every parameter: one line per ensemble (the walkers' average, the chains R̂ compares). "
         "Ensembles that stay apart have not mixed.</figcaption></figure>\n";
  return out + "</section>\n";
}

std::string maps_section(const CaseResults& c, const MapCase& m, const Display& d) {
  const scenario::Scenario& s = *c.scenario;
  std::string out = "<section id=\"maps\"><h2>Where an EDR can be trusted: position maps</h2>\n";
  out += "<p>The paper's Figures 27-32 for " + xml_escape(m.truth.vehicle->name) + ": the EDR correction to the CG (eqs. 81-82) of "
         "a reading taken at each position of the vehicle, with the true Δv from the accelerometer " +
         xml_escape(m.truth.accelerometer->id) + " at the CG, degraded by the EDR error model (threshold, offset, corridor). Seen "
         "from above, x forward to the right; the paper's figures are seen from below. Each figure shows the outline, the "
         "R0 line and point, the impulse centroid and direction, the zero corridors and the zero box.</p>\n";
  out += "<div class=\"maps\">\n";
  const MapViewDef view = map_view_defaults();
  for (const auto& f : m.figures) {
    out += "<figure>" + scalable(map_svg(s, m.truth, f, d.sys, view)) + "<figcaption>" + xml_escape(f.title) + "</figcaption></figure>\n";
  }
  out += "</div>\n";
  out += as_printed("crashfit map", map_table(s, m.truth, m.figures, d.sys));
  return out + "</section>\n";
}

}  // namespace crashfit::report::html
