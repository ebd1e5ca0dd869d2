#include "html_parts.h"

#include <cmath>
#include <cstdio>

#include "markup.h"

namespace crashfit::report::html {

namespace {

// The friction at the contact: between the two vehicles, or between the vehicle and a fixed object.
const char* friction_label(bool with_object) {
  return with_object ? ", vehicle-object friction " : ", inter-vehicle friction ";
}

}  // namespace

std::string provenance_section(const CaseResults& c, const Provenance& p) {
  const scenario::Scenario& s = *c.scenario;
  Table t{{"item", "value"}, {}, {}};
  t.rows.push_back({"crashfit version", p.version});
  t.rows.push_back({"scenario file", s.file});
  t.rows.push_back({"scenario SHA-256", p.scenario_sha256});
  t.rows.push_back({"seed", std::to_string(s.seed)});
  const auto& st = c.event.impact;
  char rcond[32];
  std::snprintf(rcond, sizeof rcond, "%.3g", st.def.singular_K_rcond);
  t.rows.push_back({"impulse model", "restitution " + fixed(st.def.restitution, 3) + friction_label(st.object != nullptr) +
                                         (std::isinf(st.def.friction_cap) ? std::string("none") : fixed(st.def.friction_cap, 2)) +
                                         ", K refused at 4·det K/(tr K)² ≤ " + rcond});
  if (c.correction) {
    t.rows.push_back({"EDR correction", "|R| refused at ≤ " + fixed(c.correction_def.singular_det_R, 3) + ", flagged below " +
                                            fixed(c.correction_def.warn_det_R, 3)});
  }
  for (const auto& run : c.event.vehicles) {
    const auto& d = run.model.def;
    char tol[256];
    std::snprintf(tol, sizeof tol,
                  "CVODE %s, rtol %.3g, atol %.3g, t_max %.3g s, output every %.3g s, max step %.3g s, rest below "
                  "%.3g m/s and %.3g deg/s; %ld steps, %ld RHS evaluations",
                  sim::method_title(d.method), d.rtol, d.atol, d.t_max_s,
                  d.output_interval_s, d.max_step_s, d.rest_speed_mps, d.rest_yaw_rate_radps * kRadToDeg,
                  run.trajectory.steps, run.trajectory.rhs_evaluations);
    t.rows.push_back({"trajectory of " + run.vehicle->id, tol});
  }
  if (c.monte_carlo) {
    t.rows.push_back({"Monte Carlo", std::to_string(c.monte_carlo->total_trials) + " trials per EDR and corridor, " +
                                         std::to_string(c.monte_carlo->threads) + " threads (the result does not depend on "
                                         "them), " + fixed(c.monte_carlo->wall_time_s, 2) + " s"});
  }
  t.rows.push_back({"wall time", fixed(p.wall_time_s, 2) + " s"});
  if (c.fit) {
    const auto& r = c.fit->result;
    t.rows.push_back({"Fit", "configuration " + (c.fit->problem.variant.empty() ? std::string("[fit]") : "[fit.variants." + c.fit->problem.variant + "]") +
                                 "; " + std::to_string(r.evaluations) + " evaluations and " + std::to_string(r.profile_evaluations) +
                                 " for the profiles (deterministic: the same scenario gives the same answer), " +
                                 fixed(r.wall_s + r.profile_wall_s, 2) + " s"});
  }
  std::string out = "<section id=\"provenance\"><h2>Provenance</h2>\n" + html_table(t);
  out += "<p>Reproduce this page (the same version and scenario file give the same numbers; only the wall time "
         "differs):</p><pre id=\"command-line\">" + xml_escape(p.command_line) + "</pre>\n";
  out += "<p>Check the scenario file: <code>sha256sum " + xml_escape(s.file) + "</code> prints the hash above.</p>\n";
  return out + "</section>\n";
}

}  // namespace crashfit::report::html
