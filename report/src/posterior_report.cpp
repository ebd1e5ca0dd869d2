#include "report/posterior_report.h"

#include <cmath>

#include "report/fit_report.h"
#include "posterior_plots.h"

namespace crashfit::report {

namespace {

using units::Dimension;

int decimals_for(const std::string& unit) {
  if (unit.empty()) return 3;
  if (unit == "deg" || unit == "deg/s" || unit == "mph" || unit == "km/h" || unit == "in" || unit == "cm") return 1;
  if (unit == "ft*lbf" || unit == "J" || unit == "kJ") return 0;
  return 2;
}

const inference::QuantityResult& quantity_of(const inference::EventPosterior& r, std::size_t i) {
  return i < r.parameters.size() ? r.parameters[i] : r.derived[i - r.parameters.size()];
}

nlohmann::json number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json quantity_json(const inference::QuantityResult& q, const optimizer::Parameter* param) {
  nlohmann::json prior{{"kind", q.prior}, {"q025", number(q.prior_q025)}, {"q975", number(q.prior_q975)}};
  if (param != nullptr) {
    prior["lower"] = param->def.lower;
    prior["upper"] = param->def.upper;
    const scenario::FitPriorSpec& pr = param->def.prior;
    if (pr.kind == scenario::FitPriorKind::Normal) {
      prior["mean"] = pr.mean;
      prior["sd"] = pr.sd;
    }
    if (pr.kind == scenario::FitPriorKind::Triangular) prior["mode"] = pr.mode;
    if (!pr.source.empty()) prior["source"] = pr.source;
  }
  nlohmann::json j{{"name", q.name}, {"prior", prior}, {"ok", q.ok}};
  if (!q.ok) return j;
  const uncertainty::Summary& s = q.summary;
  j["mean"] = number(s.mean);
  j["sd"] = number(s.sd);
  j["median"] = number(s.quantiles[2]);
  j["q025"] = number(s.quantiles[0]);
  j["q05"] = number(s.quantiles[1]);
  j["q95"] = number(s.quantiles[3]);
  j["q975"] = number(s.quantiles[4]);
  j["mcse_mean"] = number(s.mcse_mean);
  j["mcse_q025"] = number(s.mcse_quantiles[0]);
  j["mcse_q975"] = number(s.mcse_quantiles[4]);
  j["rhat"] = number(s.rhat);
  j["ess_bulk"] = number(s.ess_bulk);
  j["ess_tail"] = number(s.ess_tail);
  j["tau_steps"] = number(s.tau);
  return j;
}

}  // namespace

std::string posterior_unit(const optimizer::FitProblem& p, std::size_t i, units::DisplaySystem sys) {
  if (i < p.parameters.size()) return parameter_unit(p.parameters[i], sys);
  const std::vector<inference::DerivedName> names = inference::derived_names(p);
  const Dimension d = names[i - p.parameters.size()].dimension;
  if (d == Dimension::Angle) return "deg";
  return std::string(units::display_unit(d, sys));
}

double posterior_display(const optimizer::FitProblem& p, std::size_t i, units::DisplaySystem sys, double si) {
  const std::string u = posterior_unit(p, i, sys);
  return u.empty() ? si : units::from_si(si, u);
}

Table posterior_quantity_table(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys) {
  Table t;
  t.header = {"quantity", "unit", "prior", "prior 95 %", "median", "95 % interval", "90 % interval", "mean", "R-hat", "ESS bulk",
              "ESS tail"};
  t.right_align = {false, false, false, true, true, true, true, true, true, true, true};
  const std::size_t n = r.parameters.size() + r.derived.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (i == r.parameters.size()) t.rows.push_back({"derived:", "", "", "", "", "", "", "", "", "", ""});
    const inference::QuantityResult& q = quantity_of(r, i);
    const std::string u = posterior_unit(p, i, sys);
    const int dec = decimals_for(u);
    const auto v = [&](double si) { return std::isfinite(si) ? fixed(posterior_display(p, i, sys, si), dec) : std::string("-"); };
    std::vector<std::string> row{q.name, u, q.prior, pair_text('[', v(q.prior_q025), v(q.prior_q975), ']')};
    if (q.ok) {
      const uncertainty::Summary& s = q.summary;
      row.insert(row.end(), {v(s.quantiles[2]), pair_text('[', v(s.quantiles[0]), v(s.quantiles[4]), ']'),
                             pair_text('[', v(s.quantiles[1]), v(s.quantiles[3]), ']'), v(s.mean)});
      const bool constant = inference::is_constant(s);  // e.g. the speed of a vehicle at rest: no R̂, no ESS
      row.insert(row.end(), {constant ? "-" : fixed(s.rhat, 3), constant ? "-" : fixed(s.ess_bulk, 0),
                             constant ? "-" : fixed(s.ess_tail, 0)});
    } else {
      row.insert(row.end(), {"-", "-", "-", "-", "-", "-", "-"});
    }
    t.rows.push_back(row);
  }
  return t;
}

Table posterior_predictive_table(const inference::EventPosterior& r, units::DisplaySystem sys) {
  Table pt;
  pt.header = {"target", "residual", "unit", "documented", "sigma", "simulated mean", "5-95 %"};
  pt.right_align = {false, false, false, true, true, true, true};
  for (const auto& pr : r.predictive) {
    const std::string u = pr.dimension == Dimension::Angle ? "deg" : std::string(units::display_unit(pr.dimension, sys));
    const int dec = decimals_for(u) + 1;
    const auto v = [&](double si) { return fixed(u.empty() ? si : units::from_si(si, u), dec); };
    pt.rows.push_back({pr.target, pr.residual, u, v(pr.documented), v(pr.sigma), v(pr.mean), pair_text('[', v(pr.q05), v(pr.q95), ']')});
  }
  return pt;
}

std::vector<std::string> probability_lines(const inference::EventPosterior& r) {
  std::vector<std::string> out;
  for (const auto& pr : r.probabilities) {
    out.push_back("P(" + pr.statement.text + ") = " + fixed(pr.probability.p, 4) +
                  (std::isfinite(pr.probability.mcse)
                       ? " +- " + fixed(pr.probability.mcse, 4) + " (MCSE)"
                       : " (every draw agrees: within about " +
                             units::format_number(1.0 / static_cast<double>(pr.probability.draws), 2) + ")"));
  }
  return out;
}

std::string sampler_line(const inference::EventPosterior& r) {
  const uncertainty::PosteriorPart& part = r.part;
  const std::uint64_t stored = part.runs.empty() ? 0 : part.runs.front().stored_steps;
  // The shares of the moves, each with its source (uncertainty/ensemble_sampler.h).
  const double stretch = 1.0 - part.mode_jump_fraction - part.kde_fraction;
  const std::size_t kernels = part.runs.empty() || part.names.empty() ? 0 : part.runs.front().kernels.size() / part.names.size();
  std::string moves;
  const auto add = [&](double share, const std::string& what) {
    if (share > 1e-12) moves += (moves.empty() ? "" : ", ") + fixed(share, 2) + " " + what;
  };
  add(part.kde_fraction, "KDE independence moves (emcee 3" +
                             (kernels > 0 ? "; in the sampling phase from " + std::to_string(kernels) + " warm-up states per ensemble, Tierney 1994)"
                                          : std::string(")")));
  add(part.mode_jump_fraction, "DE-MCMC mode jumps (ter Braak 2006)");
  add(stretch, "stretch moves (Goodman & Weare 2010)");
  return "Ensemble sampler (" + moves +
         "): " + std::to_string(part.ensembles) + " ensembles of " + std::to_string(part.walkers) + " walkers, " +
         std::to_string(part.warmup_steps) + " warm-up and " + std::to_string(stored) + " stored steps" +
         (part.sampling_walkers < part.walkers ? " of " + std::to_string(part.sampling_walkers) + " walkers each" : std::string()) +
         ", seed " + std::to_string(part.seed) + "; " + std::to_string(r.evaluations) +
         " events simulated, " + std::to_string(r.failed) + " failed (rejected and counted); acceptance " +
         fixed(r.acceptance, 3) + "; " + fixed(r.wall_s, 1) + " s.";
}

std::string posterior_corner_svg(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys) {
  std::vector<PosteriorAxis> axes;
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    PosteriorAxis a;
    const std::string u = posterior_unit(p, i, sys);
    a.label = p.parameters[i].name + (u.empty() ? "" : " (" + u + ")");
    for (double x : uncertainty::parameter_draws(r.part, i)) a.values.push_back(posterior_display(p, i, sys, x));
    a.prior_lo = posterior_display(p, i, sys, r.parameters[i].prior_q025);
    a.prior_hi = posterior_display(p, i, sys, r.parameters[i].prior_q975);
    if (p.parameters[i].def.kind == scenario::FitParameterKind::Speed) {
      for (const auto& e : p.base.evidence.impact_speeds)
        if (e.vehicle == p.parameters[i].def.vehicle) a.reference = posterior_display(p, i, sys, e.speed_mps);
    }
    axes.push_back(std::move(a));
  }
  return corner_plot_svg(axes, corner_plot_defaults());
}

std::string posterior_trace_svg(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys) {
  std::vector<std::string> labels;
  std::vector<double> scale, offset;
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const std::string u = posterior_unit(p, i, sys);
    labels.push_back(p.parameters[i].name + (u.empty() ? "" : " (" + u + ")"));
    const double o = posterior_display(p, i, sys, 0.0);
    offset.push_back(o);
    scale.push_back(posterior_display(p, i, sys, 1.0) - o);
  }
  return trace_plot_svg(r.part, labels, scale, offset, trace_plot_defaults());
}

std::string posterior_table(const optimizer::FitProblem& p, const inference::EventPosterior& r, units::DisplaySystem sys,
                            const std::string& version) {
  std::string out = "crashfit " + version + " posterior: " + p.base.name + (p.variant.empty() ? "" : ", variant " + p.variant) + "\n";
  if (!p.description.empty()) out += "evidence: " + p.description + "\n";
  out += sampler_line(r) + "\n\n";
  if (!r.parameters.empty()) {
    out += render(posterior_quantity_table(p, r, sys));
    if (!r.predictive.empty()) {
      out += "\nposterior predictive (" + std::to_string(r.predictive.front().draws) +
             " nearly independent draws simulated to rest):\n" + render(posterior_predictive_table(r, sys));
    }
    for (const std::string& line : probability_lines(r)) out += "\n" + line + "\n";
    out += "\nThe intervals are the posterior's central 95 % and 90 %; the prior's 95 % beside them shows what the evidence "
           "determined. Each target's σ is its tolerance unless it states sigma; the event model's own error is not in σ.\n";
  }
  for (const auto& w : r.warnings) out += "warning: " + w + "\n";
  return out;
}

nlohmann::json posterior_json(const optimizer::FitProblem& p, const inference::EventPosterior& r, const std::string& version) {
  const uncertainty::PosteriorPart& part = r.part;
  std::uint64_t draws = 0;
  for (const auto& run : part.runs) draws += run.stored_steps * part.sampling_walkers;
  nlohmann::json j{{"crashfit_version", version},
                   {"scenario", p.base.name},
                   {"scenario_file", p.base.file},
                   {"scenario_sha256", part.scenario_sha256},
                   {"variant", p.variant},
                   {"seed", part.seed},
                   {"status", uncertainty::status_name(part.status)},
                   {"draws", draws},
                   {"walkers", part.walkers},
                   {"sampling_walkers", part.sampling_walkers},
                   {"ensembles", part.ensembles},
                   {"warmup_steps", part.warmup_steps},
                   {"mode_jump_fraction", part.mode_jump_fraction},
                   {"kde_fraction", part.kde_fraction},
                   {"stored_steps", part.runs.empty() ? 0 : part.runs.front().stored_steps},
                   {"evaluations", r.evaluations},
                   {"failed", r.failed},
                   {"acceptance", number(r.acceptance)},
                   {"wall_s", r.wall_s},
                   {"threads", part.threads}};
  nlohmann::json params = nlohmann::json::array(), derived = nlohmann::json::array();
  for (std::size_t i = 0; i < r.parameters.size(); ++i) params.push_back(quantity_json(r.parameters[i], &p.parameters[i]));
  for (const auto& q : r.derived) derived.push_back(quantity_json(q, nullptr));
  j["parameters"] = params;
  j["derived"] = derived;
  nlohmann::json pred = nlohmann::json::array();
  for (const auto& pr : r.predictive) {
    pred.push_back({{"target", pr.target}, {"residual", pr.residual}, {"documented", pr.documented}, {"sigma", pr.sigma},
                    {"draws", pr.draws}, {"mean", number(pr.mean)}, {"sd", number(pr.sd)}, {"q05", number(pr.q05)},
                    {"q95", number(pr.q95)}});
  }
  j["predictive"] = pred;
  nlohmann::json probs = nlohmann::json::array();
  for (const auto& pr : r.probabilities) {
    probs.push_back({{"statement", pr.statement.text}, {"p", pr.probability.p}, {"mcse", number(pr.probability.mcse)},
                     {"ess", number(pr.probability.ess)}});
  }
  j["probabilities"] = probs;
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace crashfit::report
