#include "report/fit_report.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "edr/scenario_correction.h"
#include "geom/sha256.h"
#include "markup.h"
#include "provenance.h"
#include "report/table.h"
#include "svg.h"
#include "scenario/names.h"

namespace crashfit::report {

namespace {

using units::Dimension;

using units::kRadToDeg;

const char* global_name(scenario::FitGlobalAlgorithm a) {
  switch (a) {
    case scenario::FitGlobalAlgorithm::DirectL: return "GN_DIRECT_L";
    case scenario::FitGlobalAlgorithm::Crs2Lm: return "GN_CRS2_LM";
    case scenario::FitGlobalAlgorithm::Mlsl: return "G_MLSL_LDS";
    case scenario::FitGlobalAlgorithm::None: return "none";
  }
  return "?";
}
std::string local_name(scenario::FitLocalAlgorithm a) { return std::string(scenario::name(a)); }
std::string profile_name(scenario::FitProfileMode m) { return std::string(scenario::name(m)); }

// The JSON key suffix of a dimension (CONVENTIONS.md: every dimensional key ends in its unit).
std::string si_suffix(Dimension d) {
  switch (d) {
    case Dimension::Length: return "_m";
    case Dimension::Speed: return "_mps";
    case Dimension::Angle: return "_rad";
    case Dimension::AngularRate: return "_radps";
    case Dimension::Time: return "_s";
    default: return "";
  }
}

}  // namespace

// The unit a parameter is shown in: its dimension's display unit, except a shift along the body
// (impact_offset), in inches in US units and centimetres in SI, as crush is measured.
std::string parameter_unit(const optimizer::Parameter& q, units::DisplaySystem sys) {
  if (q.def.kind == scenario::FitParameterKind::ImpactOffset) return sys == units::DisplaySystem::US ? "in" : "cm";
  if (q.dimension == Dimension::Angle) return "deg";
  return std::string(units::display_unit(q.dimension, sys));
}

std::string parameter_value(const optimizer::Parameter& q, units::DisplaySystem sys, double si, int decimals) {
  const std::string u = parameter_unit(q, sys);
  return fixed(u.empty() ? si : units::from_si(si, u), decimals);
}


std::vector<CrossCheckRow> fit_cross_check(const scenario::Scenario& fitted, const sim::EventResult& e) {
  std::vector<CrossCheckRow> rows;
  if (e.impact.result.status != sim::ImpactStatus::Ok) return rows;
  const scenario::VehicleSpec* vehicles[] = {e.impact.vehicle_1, e.impact.vehicle_2};
  const sim::BodyImpact* body[] = {&e.impact.result.body_1, &e.impact.result.body_2};
  std::optional<edr::ScenarioCorrection> corr;
  const int count = sim::vehicle_count(e.impact);
  bool any_edr = false;
  for (int k = 0; k < count; ++k) any_edr = any_edr || !vehicles[k]->edrs.empty();
  // The paper's EDR correction is a two-vehicle model: no EDR cross-check after an object impact.
  if (any_edr && e.impact.object == nullptr) corr = edr::correct_scenario(fitted, std::nullopt, edr::correction_defaults());
  for (int k = 0; k < count; ++k) {
    const scenario::VehicleSpec& v = *vehicles[k];
    if (corr) {
      for (const auto& c : corr->edrs) {
        if (c.vehicle != &v && c.vehicle->id != v.id) continue;
        CrossCheckRow row{v.id, "EDR " + c.edr->id, c.edr->id, body[k]->dv_B_mps, std::nullopt, body[k]->dyaw_rate_radps, std::nullopt, ""};
        if (c.result.corrected) {
          row.dv_measured_B_mps = c.result.corrected->dv_1_mps;
          row.domega_measured_radps = c.result.corrected->domega_1_radps;
          if (c.result.status == edr::CorrectionStatus::NearSingular) row.note = "near-singular correction (|R| small)";
        } else {
          row.note = "no corrected value (singular R or no impulse)";
        }
        rows.push_back(row);
      }
    }
    for (const auto& a : fitted.evidence.accelerometers) {
      if (a.vehicle != v.id) continue;
      CrossCheckRow row{v.id, "accelerometer " + a.id, "", body[k]->dv_B_mps, a.dv_mps, body[k]->dyaw_rate_radps, std::nullopt,
                        a.frame == scenario::AccelFrame::Global ? "global (impact-time axes)" : "local (rotating vehicle axes)"};
      if (a.r_BA_m.norm() > 0.0) row.note += "; not at the CG";
      rows.push_back(row);
    }
    for (const auto& y : fitted.evidence.yaw_rates) {
      if (y.vehicle != v.id || !y.peak_radps) continue;
      rows.push_back({v.id, "rate gyro peak", "", body[k]->dv_B_mps, std::nullopt, body[k]->dyaw_rate_radps, *y.peak_radps,
                      "peak yaw rate: equals Δω for a vehicle that was not yawing before the impact"});
    }
  }
  return rows;
}

std::string determination_text(const optimizer::FitResult& r, std::size_t i) {
  if (i >= r.profiles.size()) return "no profile";
  const optimizer::Profile& pr = r.profiles[i];
  if (pr.determined) return "yes";
  std::string out;
  auto add = [&](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
  for (const auto reason : pr.reasons) {
    switch (reason) {
      case optimizer::Undetermined::ReachesBound:
        add(pr.lower_at_bound && pr.upper_at_bound ? "the profile reaches both bounds"
            : pr.lower_at_bound                    ? "the profile reaches the lower bound"
                                                   : "the profile reaches the upper bound");
        break;
      case optimizer::Undetermined::Wide: add("the profile spans most of the bounds"); break;
      case optimizer::Undetermined::Flat:
        add("the objective is flat around the best point, so the best value is arbitrary within the interval");
        break;
    }
  }
  return "no: " + out;
}

std::vector<std::string> target_lines(const optimizer::FitProblem& p) {
  std::vector<std::string> out;
  for (const auto& t : p.targets) {
    const char* kind = "";
    switch (t.def.kind) {
      case scenario::FitTargetKind::Rest: kind = "documented rest"; break;
      case scenario::FitTargetKind::PathPoint: kind = "a point of the CG path"; break;
      case scenario::FitTargetKind::ImpactPoint:
        kind = t.def.point == scenario::CrushPoint::Centroid ? "impact point at the crush centroid"
                                                                : "impact point at the maximum crush";
        break;
      case scenario::FitTargetKind::Dv: kind = "measured Δv"; break;
      case scenario::FitTargetKind::Domega: kind = "measured Δω"; break;
      case scenario::FitTargetKind::Bound: kind = "bound on a derived quantity"; break;
      case scenario::FitTargetKind::Speed: kind = "recorded pre-crash speed"; break;
      case scenario::FitTargetKind::EdrDv: kind = "an EDR's Δv corrected to the CG (eqs. 61-105)"; break;
    }
    out.push_back(t.name + ": " + kind + (t.def.source.empty() ? "" : " (" + t.def.source + ")"));
  }
  return out;
}

std::string independence_text(const optimizer::FitProblem& p) {
  const optimizer::CrossCheckIndependence c = optimizer::cross_check_independence(p);
  if (c.independent) {
    return "The Δv cross-check is independent of the fit: no target measures the impact's Δv or Δω.";
  }
  std::string names;
  for (const auto& n : c.targets) names += (names.empty() ? "" : ", ") + n;
  return "The Δv cross-check is NOT independent of the fit: " + names +
         " constrains the impact (a Δω target with the impact point held fixes Δv through eq. 67; a Δv target "
         "sets it directly), so agreement with the EDRs is partly by construction.";
}

std::string best_point_caveat() {
  return "The fitted values are those of the best point; where a parameter is not determined (above), other points of its "
         "interval fit the evidence as well and give other values.";
}

std::string fit_status(const optimizer::FitResult& r) {
  if (!r.best.ok) return "failed";
  if (!r.solver_failure.empty()) return "solver failure";
  if (!r.quality.consistent) return "inconsistent";
  return "ok";
}

std::string fit_table(const optimizer::FitProblem& p, const optimizer::FitResult& r, const std::vector<CrossCheckRow>& cross,
                      units::DisplaySystem sys, const std::string& version) {
  const Display d{sys};
  const scenario::Scenario& s = p.base;
  std::string out = "crashfit fit: " + s.name + " (" + s.file + ")\n";
  out += "crashfit " + version + ", scenario SHA-256 " + geom::sha256_hex(s.text) + ", seed " + std::to_string(r.seed) + "\n";
  out += "Configuration: " + (p.variant.empty() ? std::string("[fit]") : "[fit.variants." + p.variant + "]") +
         (p.description.empty() ? "" : ", " + p.description) + "\n";
  out += "Targets:\n";
  for (const auto& line : target_lines(p)) out += "  " + line + "\n";
  out += independence_text(p) + "\n";
  const auto& o = r.options;
  out += "Global stage " + std::string(global_name(o.global)) + " (" + r.global_status + "), local stage " + local_name(o.local) +
         " (" + r.local_status + "); " + std::to_string(r.evaluations) + " of " + std::to_string(o.max_evaluations) +
         " evaluations, " + std::to_string(r.failed_evaluations) + " failed (penalised with objective " +
         fixed(o.failure_penalty, 0) + "), " + fixed(r.wall_s, 2) + " s" + (r.time_budget_hit ? " (time budget reached)" : "") + "\n";
  for (const auto& m : r.failure_examples) out += "  failed evaluation: " + m + "\n";
  if (!r.solver_failure.empty()) out += "SOLVER FAILURE: " + r.solver_failure + " (the best point evaluated until then follows)\n";
  if (!r.best.ok) return out + "\nNo evaluation succeeded: " + r.best.failure + "\n";
  if (!r.quality.consistent) {
    out += "\nTHE FIT DOES NOT REPRODUCE THE EVIDENCE: " + r.quality.reason +
           ". The intervals and the best point below answer a question the evidence contradicts.\n";
  }

  out += "\nWhat the evidence determines: each parameter's profile interval, the range with objective <= best + " +
         fixed(o.profile_threshold, 1) +
         (o.profile == scenario::FitProfileMode::Reoptimize ? " (the other parameters re-optimised at each value)"
                                                            : " (the other parameters held at their best values)") +
         ", then the best point\n";
  Table pt{{"parameter", "unit", "profile low", "profile high", "determined", "best", "initial", "bounds"},
           {},
           {false, false, true, true, false, true, true, true}};
  std::vector<std::string> notes;
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    const auto& q = p.parameters[i];
    const int dec = q.dimension == Dimension::Dimensionless ? 3 : 2;
    auto v = [&](double si, int decimals) { return parameter_value(q, sys, si, decimals); };
    std::vector<std::string> row{q.name, parameter_unit(q, sys)};
    if (i < r.profiles.size()) {
      const auto& pr = r.profiles[i];
      row.push_back(v(pr.lower, dec) + (pr.lower_at_bound ? " (bound)" : ""));
      row.push_back(v(pr.upper, dec) + (pr.upper_at_bound ? " (bound)" : ""));
      row.push_back(pr.determined ? "yes" : "NO");
      if (!pr.determined) notes.push_back(q.name + " is not determined by the evidence: " + determination_text(r, i).substr(4));
    } else {
      row.insert(row.end(), {"", "", ""});
    }
    row.insert(row.end(), {v(r.x_best[i], dec + 1), v(q.def.initial, dec), "[" + v(q.def.lower, dec) + ", " + v(q.def.upper, dec) + "]"});
    pt.rows.push_back(row);
  }
  out += render(pt);
  for (const auto& n : notes) out += "  " + n + ".\n";
  if (!r.profiles.empty()) {
    out += "Profiles: " + std::to_string(r.profile_evaluations) + " evaluations (" + std::to_string(r.profile_failed_evaluations) +
           " failed), " + fixed(r.profile_wall_s, 2) + " s\n";
  }

  out += "\nTargets (residual = (simulated − documented)/tolerance; objective = Σ residual²)\n";
  Table tt{{"target", "component", "simulated", "documented", "tolerance", "residual", "objective"}, {},
           {false, false, true, true, true, true, true}};
  for (const auto& t : r.best.targets) {
    for (std::size_t j = 0; j < t.residuals.size(); ++j) {
      const auto& q = t.residuals[j];
      tt.rows.push_back({j == 0 ? t.name : "", q.name + d.with_unit(q.dimension), d.num(q.simulated, q.dimension, 2),
                         d.num(q.documented, q.dimension, 2), d.num(q.tolerance, q.dimension, 2), fixed(q.scaled, 3),
                         j == 0 ? fixed(t.objective, 4) : ""});
    }
  }
  tt.rows.push_back({"total", "", "", "", "", "", fixed(r.best.objective, 4)});
  out += render(tt);
  const auto& qa = r.quality;
  out += "Fit quality: " + std::string(qa.consistent ? "the residuals are within the limits" : "INCONSISTENT") +
         " (largest |residual| " + fixed(qa.max_abs_residual, 3) + (qa.worst.empty() ? "" : " at " + qa.worst) + ", limit " +
         fixed(o.inconsistent_residual, 1) + "; objective " + fixed(qa.objective, 4) + ", limit " + fixed(qa.objective_limit, 2) +
         ", the " + fixed(100.0 * (1.0 - o.inconsistent_probability), 1) + " % quantile of chi-square with " +
         std::to_string(qa.residuals) + " degrees of freedom)\n";

  out += "\nCross-check: the fitted Δv and Δω at the CG (vehicle frame at impact) beside each EDR corrected to the CG with the "
         "fitted geometry (eqs. 61-84) and the laboratory instruments. " + independence_text(p) + "\n";
  if (!notes.empty()) out += best_point_caveat() + "\n";
  const std::string V = d.unit(Dimension::Speed);
  Table ct{{"vehicle", "source", "fit Δv (" + V + ")", "measured Δv (" + V + ")", "|difference| (" + V + ")", "fit Δω (deg/s)",
            "measured Δω (deg/s)", "note"},
           {},
           {false, false, true, true, true, true, true, false}};
  for (const auto& c : cross) {
    auto pair = [&](const Vec2& v) { return d.vec(v, Dimension::Speed, 2); };
    const bool has_dv = c.source.rfind("rate gyro", 0) != 0;
    ct.rows.push_back({c.vehicle, c.source, has_dv ? pair(c.dv_fit_B_mps) : "",
                       c.dv_measured_B_mps ? pair(*c.dv_measured_B_mps) : "",
                       c.dv_measured_B_mps ? d.num((c.dv_fit_B_mps - *c.dv_measured_B_mps).norm(), Dimension::Speed, 2) : "",
                       fixed(c.domega_fit_radps * kRadToDeg, 1),
                       c.domega_measured_radps ? fixed(*c.domega_measured_radps * kRadToDeg, 1) : "", c.note});
  }
  out += render(ct);
  return out;
}

nlohmann::json fit_json(const optimizer::FitProblem& p, const optimizer::FitResult& r, const std::vector<CrossCheckRow>& cross,
                        const std::string& version) {
  using nlohmann::json;
  const auto& o = r.options;
  json j = provenance_json(version, p.base.name, p.base.file, geom::sha256_hex(p.base.text));
  j["seed"] = r.seed;
  j["status"] = fit_status(r);
  const optimizer::CrossCheckIndependence ind = optimizer::cross_check_independence(p);
  json targets_used = json::array();
  const std::vector<std::string> lines = target_lines(p);
  for (std::size_t i = 0; i < p.targets.size(); ++i) {
    targets_used.push_back({{"name", p.targets[i].name}, {"description", lines[i]}, {"source", p.targets[i].def.source}});
  }
  j["configuration"] = {{"variant", p.variant},
                        {"description", p.description},
                        {"targets", targets_used},
                        {"cross_check_independent", ind.independent},
                        {"cross_check_dependent_on", ind.targets}};
  j["settings"] = {{"global", global_name(o.global)},
                   {"local", local_name(o.local)},
                   {"max_evaluations", o.max_evaluations},
                   {"time_budget_s", o.time_budget_s},
                   {"global_share", o.global_share},
                   {"multistart", o.multistart},
                   {"local_xtol", o.local_xtol},
                   {"failure_penalty", o.failure_penalty},
                   {"profile", profile_name(o.profile)},
                   {"profile_threshold", o.profile_threshold},
                   {"profile_evaluations", o.profile_evaluations},
                   {"undetermined_width", o.undetermined_width},
                   {"flat_rise", o.flat_rise},
                   {"inconsistent_residual", o.inconsistent_residual},
                   {"inconsistent_probability", o.inconsistent_probability}};
  j["global_status"] = r.global_status;
  j["local_status"] = r.local_status;
  j["solver_failure"] = r.solver_failure;
  j["time_budget_hit"] = r.time_budget_hit;
  j["evaluations"] = r.evaluations;
  j["failed_evaluations"] = r.failed_evaluations;
  j["failure_examples"] = r.failure_examples;
  j["wall_s"] = r.wall_s;
  j["ok"] = r.best.ok;
  json params = json::object(), profiles = json::array();
  for (std::size_t i = 0; i < p.parameters.size(); ++i) {
    const auto& q = p.parameters[i];
    const std::string key = q.name + si_suffix(q.dimension);
    params[key] = r.x_best[i];
    if (i < r.profiles.size()) {
      const optimizer::Profile& pr = r.profiles[i];
      json reasons = json::array(), points = json::array();
      for (const auto u : pr.reasons) reasons.push_back(optimizer::undetermined_name(u));
      for (const auto& pt : pr.points) points.push_back(json::array({pt.value, pt.objective}));
      auto rise = [](double x) { return std::isnan(x) ? json(nullptr) : json(x); };
      profiles.push_back({{"parameter", key},
                          {"lower", pr.lower},
                          {"upper", pr.upper},
                          {"lower_at_bound", pr.lower_at_bound},
                          {"upper_at_bound", pr.upper_at_bound},
                          {"determined", pr.determined},
                          {"not_determined_because", reasons},
                          {"rise_lower", rise(pr.rise_lower)},
                          {"rise_upper", rise(pr.rise_upper)},
                          {"points", points},
                          {"evaluations", pr.evaluations}});
    }
  }
  j["parameters"] = params;
  j["profiles"] = profiles;
  j["profile_evaluations"] = r.profile_evaluations;
  j["profile_wall_s"] = r.profile_wall_s;
  const auto& qa = r.quality;
  j["quality"] = {{"consistent", qa.consistent},
                  {"residuals", qa.residuals},
                  {"objective", qa.objective},
                  {"objective_limit", qa.objective_limit},
                  {"max_abs_residual", qa.max_abs_residual},
                  {"worst", qa.worst},
                  {"reason", qa.reason}};
  json targets = json::array(), by_target = json::object();
  for (const auto& t : r.best.targets) {
    for (const auto& q : t.residuals) {
      const std::string sfx = si_suffix(q.dimension);
      targets.push_back({{"name", t.name + "." + q.name},
                         {"residual", q.scaled},
                         {"tolerance" + sfx, q.tolerance},
                         {"simulated" + sfx, q.simulated},
                         {"documented" + sfx, q.documented}});
    }
    by_target[t.name] = t.objective;
  }
  j["targets"] = targets;
  j["objective"] = r.best.ok ? json(r.best.objective) : json(nullptr);
  j["objective_by_target"] = by_target;
  json cc = json::array();
  for (const auto& c : cross) {
    json row{{"vehicle", c.vehicle}, {"source", c.source}, {"edr", c.edr}, {"dv_fit_mps", json_vec(c.dv_fit_B_mps)},
             {"domega_fit_radps", c.domega_fit_radps}, {"note", c.note}};
    row["dv_edr_mps"] = c.dv_measured_B_mps ? json_vec(*c.dv_measured_B_mps) : json(nullptr);
    row["diff_mps"] = c.dv_measured_B_mps ? json((c.dv_fit_B_mps - *c.dv_measured_B_mps).norm()) : json(nullptr);
    row["domega_measured_radps"] = c.domega_measured_radps ? json(*c.domega_measured_radps) : json(nullptr);
    cc.push_back(row);
  }
  j["cross_check"] = cc;
  return j;
}

std::string fit_trace_svg(const optimizer::FitResult& r) {
  const double W = 800, H = 450, left = 70, right = 20, top = 48, bottom = 50;
  const double pw = W - left - right, ph = H - top - bottom;
  const int n = static_cast<int>(r.trace.size());
  // Log scale over the objectives seen (failed evaluations sit at the penalty), floored at 1e-6.
  double lo = 1e300, hi = 1e-300;
  for (const auto& t : r.trace) {
    lo = std::min(lo, std::max(t.objective, 1e-6));
    hi = std::max(hi, std::max(t.objective, 1e-6));
  }
  if (n == 0) lo = hi = 1.0;
  const double l0 = std::floor(std::log10(lo)), l1 = std::max(std::ceil(std::log10(hi)), l0 + 1.0);
  auto X = [&](int i) { return left + pw * (n > 1 ? static_cast<double>(i) / (n - 1) : 0.5); };
  auto Y = [&](double f) { return top + ph * (l1 - std::log10(std::max(f, 1e-6))) / (l1 - l0); };
  std::string s = svg_open(fixed(W, 0), fixed(H, 0), "12");
  s += "<text class=\"caption\" x=\"" + fixed(left, 0) + "\" y=\"18\" font-size=\"14\">crashfit fit: convergence</text>\n"
       "<text class=\"caption\" x=\"" + fixed(left, 0) + "\" y=\"34\" fill=\"#444\">objective of each evaluation, grey; best so "
       "far, blue; failed evaluations, red, at the penalty</text>\n";
  for (double e = l0; e <= l1; e += 1.0) {
    const double y = Y(std::pow(10.0, e));
    s += "<line x1=\"" + fixed(left, 1) + "\" y1=\"" + fixed(y, 1) + "\" x2=\"" + fixed(left + pw, 1) + "\" y2=\"" + fixed(y, 1) +
         "\" stroke=\"#ddd\"/>\n<text x=\"" + fixed(left - 6, 1) + "\" y=\"" + fixed(y + 4, 1) + "\" text-anchor=\"end\">1e" +
         fixed(e, 0) + "</text>\n";
  }
  s += "<rect x=\"" + fixed(left, 1) + "\" y=\"" + fixed(top, 1) + "\" width=\"" + fixed(pw, 1) + "\" height=\"" + fixed(ph, 1) +
       "\" fill=\"none\" stroke=\"black\"/>\n";
  int boundary = -1;
  for (int i = 0; i < n; ++i) {
    if (r.trace[static_cast<std::size_t>(i)].stage == 2) {
      boundary = i;
      break;
    }
  }
  if (boundary >= 0) {
    s += "<line x1=\"" + fixed(X(boundary), 1) + "\" y1=\"" + fixed(top, 1) + "\" x2=\"" + fixed(X(boundary), 1) + "\" y2=\"" +
         fixed(top + ph, 1) + "\" stroke=\"green\" stroke-dasharray=\"4 3\"/>\n<text x=\"" + fixed(X(boundary) + 4, 1) + "\" y=\"" +
         fixed(top + 14, 1) + "\" fill=\"green\">local stage</text>\n";
  }
  for (int i = 0; i < n; ++i) {
    const auto& t = r.trace[static_cast<std::size_t>(i)];
    s += "<circle cx=\"" + fixed(X(i), 1) + "\" cy=\"" + fixed(Y(t.objective), 1) + "\" r=\"1.5\" fill=\"" +
         (t.failed ? "red" : "#999") + "\"/>\n";
  }
  std::string pts;
  for (int i = 0; i < n; ++i) pts += fixed(X(i), 1) + "," + fixed(Y(r.trace[static_cast<std::size_t>(i)].best), 1) + " ";
  s += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"blue\" stroke-width=\"2\"/>\n";
  s += "<text x=\"" + fixed(left + pw / 2, 1) + "\" y=\"" + fixed(H - 12, 1) + "\" text-anchor=\"middle\">evaluation (1 to " +
       std::to_string(n) + ")</text>\n";
  s += "<text x=\"16\" y=\"" + fixed(top + ph / 2, 1) + "\" transform=\"rotate(-90 16 " + fixed(top + ph / 2, 1) +
       ")\" text-anchor=\"middle\">objective (Σ residual², log scale)</text>\n</svg>\n";
  return s;
}

std::string fit_profiles_svg(const optimizer::FitProblem& p, const optimizer::FitResult& r, units::DisplaySystem sys) {
  const std::size_t n = r.profiles.size();
  const std::size_t cols = std::max<std::size_t>(1, std::min<std::size_t>(n, 3)), rows = (n + cols - 1) / cols;
  const double pw = 300, ph = 210, left = 48, right = 14, top = 44, bottom = 36;
  const double W = pw * static_cast<double>(cols), H = ph * static_cast<double>(std::max<std::size_t>(rows, 1));
  const double threshold = r.options.profile_threshold, y_max = 3.0 * threshold;
  std::string s = svg_open(fixed(W, 0), fixed(H, 0), "12");
  for (std::size_t i = 0; i < n; ++i) {
    const auto& q = p.parameters[i];
    const optimizer::Profile& pr = r.profiles[i];
    const double x0 = pw * static_cast<double>(i % cols), y0 = ph * static_cast<double>(i / cols);
    const double ax = x0 + left, aw = pw - left - right, ay = y0 + top, ah = ph - top - bottom;
    const std::string u = parameter_unit(q, sys);
    auto disp = [&](double si) { return u.empty() ? si : units::from_si(si, u); };
    const double lo = disp(q.def.lower), hi = disp(q.def.upper);
    auto X = [&](double si) { return ax + aw * (disp(si) - lo) / (hi - lo); };
    auto Y = [&](double rise) { return ay + ah * (1.0 - std::clamp(rise, 0.0, y_max) / y_max); };
    s += "<text class=\"caption\" x=\"" + fixed(x0 + 8, 1) + "\" y=\"" + fixed(y0 + 16, 1) + "\" font-size=\"13\">" +
         xml_escape(q.name + (u.empty() ? "" : " (" + u + ")")) + "</text>\n";
    s += "<text class=\"caption\" x=\"" + fixed(x0 + 8, 1) + "\" y=\"" + fixed(y0 + 32, 1) + "\" fill=\"" +
         (pr.determined ? "#1b7837" : "#a00") + "\">" + (pr.determined ? "determined by the evidence" : "NOT determined by the evidence") +
         "</text>\n";
    // The interval, shaded; the threshold; the best point; the scanned profile.
    s += "<rect x=\"" + fixed(X(pr.lower), 2) + "\" y=\"" + fixed(ay, 2) + "\" width=\"" + fixed(std::max(0.5, X(pr.upper) - X(pr.lower)), 2) +
         "\" height=\"" + fixed(ah, 2) + "\" fill=\"#cde\"/>\n";
    s += "<rect x=\"" + fixed(ax, 2) + "\" y=\"" + fixed(ay, 2) + "\" width=\"" + fixed(aw, 2) + "\" height=\"" + fixed(ah, 2) +
         "\" fill=\"none\" stroke=\"black\"/>\n";
    s += "<line x1=\"" + fixed(ax, 2) + "\" y1=\"" + fixed(Y(threshold), 2) + "\" x2=\"" + fixed(ax + aw, 2) + "\" y2=\"" +
         fixed(Y(threshold), 2) + "\" stroke=\"#555\" stroke-dasharray=\"4 3\"/>\n";
    s += "<line x1=\"" + fixed(X(r.x_best[i]), 2) + "\" y1=\"" + fixed(ay, 2) + "\" x2=\"" + fixed(X(r.x_best[i]), 2) + "\" y2=\"" +
         fixed(ay + ah, 2) + "\" stroke=\"green\"/>\n";
    std::string pts;
    for (const auto& pt : pr.points) pts += fixed(X(pt.value), 2) + "," + fixed(Y(pt.objective - r.best.objective), 2) + " ";
    s += "<polyline points=\"" + pts + "\" fill=\"none\" stroke=\"blue\" stroke-width=\"1.5\"/>\n";
    for (double t : {0.0, threshold, y_max}) {
      s += "<text x=\"" + fixed(ax - 4, 1) + "\" y=\"" + fixed(Y(t) + 4, 1) + "\" text-anchor=\"end\">" + fixed(t, 0) + "</text>\n";
    }
    const int dec = q.dimension == Dimension::Dimensionless ? 2 : 1;
    s += "<text x=\"" + fixed(ax, 1) + "\" y=\"" + fixed(ay + ah + 15, 1) + "\">" + fixed(lo, dec) + "</text>\n";
    s += "<text x=\"" + fixed(ax + aw, 1) + "\" y=\"" + fixed(ay + ah + 15, 1) + "\" text-anchor=\"end\">" + fixed(hi, dec) + "</text>\n";
    s += "<text x=\"" + fixed(ax + aw / 2, 1) + "\" y=\"" + fixed(ay + ah + 30, 1) + "\" text-anchor=\"middle\" fill=\"#444\">"
         "objective − best; interval shaded</text>\n";
  }
  return s + "</svg>\n";
}

}  // namespace crashfit::report
