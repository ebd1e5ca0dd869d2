#include "html_parts.h"

#include "geom/angle.h"
#include "report/correct_report.h"
#include "report/impact_report.h"
#include "markup.h"
#include "report/simulate_report.h"
#include "sim/rest_difference.h"

namespace crashfit::report::html {

namespace {

std::string correction_status(edr::CorrectionStatus s) {
  switch (s) {
    case edr::CorrectionStatus::Ok: return "ok";
    case edr::CorrectionStatus::NearSingular: return "near-singular";
    case edr::CorrectionStatus::Singular: return "singular";
    case edr::CorrectionStatus::NoImpulse: return "no impulse";
    case edr::CorrectionStatus::InvalidInput: return "invalid input";
  }
  return "?";
}

const char* sliding_note(bool sliding, bool with_object) {
  if (!sliding) return "";
  return with_object ? " (sliding: capped by the vehicle-object friction)" : " (sliding: capped by the inter-vehicle friction)";
}

std::string impact_tables(const sim::ImpactStage& st, const Display& d) {
  const sim::ImpactResult& r = st.result;
  const std::string V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate), A = d.unit(Dimension::Angle);
  std::string out;
  if (r.status != sim::ImpactStatus::Ok) {
    out += "<p class=\"warn\">The impulse model refused the impact: " + xml_escape(sim::status_name(r.status)) + ".</p>\n";
  } else {
    out += "<p>Impulse-momentum model (Brach; Kudlich-Slibar), restitution e = " + fixed(st.def.restitution, 3) +
           "; impulse on " + xml_escape(st.vehicle_1->id) + " " + d.vec(r.impulse_W_ns, Dimension::Impulse, 0) + " " +
           xml_escape(d.unit(Dimension::Impulse)) + " (earth frame), impulse ratio P_t/P_n " + fixed(r.impulse_ratio, 3) +
           sliding_note(r.sliding, st.object != nullptr) + "; kinetic energy lost " +
           d.num(r.energy_lost_J, Dimension::Energy, 0) + " " + xml_escape(d.unit(Dimension::Energy)) + ".</p>\n";
    Table t{{"vehicle", "pre-impact velocity (" + V + ")", "Δv own frame (" + V + ")", "|Δv| (" + V + ")", "Δω (" + W + ")",
             "PDOF (" + A + ")", "clock", "post-impact velocity (" + V + ")", "post-impact yaw rate (" + W + ")",
             "EES (" + V + ")"},
            {},
            {false, false, false, true, true, true, true, false, true, true}};
    const sim::BodyState* pre[] = {&st.input.state_1, &st.input.state_2};
    const sim::BodyImpact* b[] = {&r.body_1, &r.body_2};
    const scenario::VehicleSpec* v[] = {st.vehicle_1, st.vehicle_2};
    for (int k = 0; k < sim::vehicle_count(st); ++k) {
      t.rows.push_back({v[k]->id, d.vec(pre[k]->v_W_mps, Dimension::Speed, 2), d.vec(b[k]->dv_B_mps, Dimension::Speed, 2),
                        d.num(b[k]->dv_B_mps.norm(), Dimension::Speed, 2), d.num(b[k]->dyaw_rate_radps, Dimension::AngularRate, 1),
                        fixed(wrap_deg(b[k]->pdof_rad), 1), std::to_string(b[k]->pdof_clock),
                        d.vec(b[k]->v_W_post_mps, Dimension::Speed, 2), d.num(b[k]->yaw_rate_post_radps, Dimension::AngularRate, 1),
                        d.num(b[k]->ees_mps, Dimension::Speed, 2)});
    }
    out += html_table(t);
  }
  for (const auto& w : st.warnings) out += "<p class=\"warn\">" + xml_escape(w) + "</p>\n";
  return out;
}

std::string rest_tables(const sim::EventResult& e, const Display& d) {
  const std::string L = d.unit(Dimension::Length);
  if (e.vehicles.size() != 2) return "<p class=\"warn\">No trajectories: the impact gave no post-impact state.</p>\n";
  Table t{{"vehicle", "status", "time to rest (s)", "rest CG (" + L + ")", "rest heading (deg)", "CG displacement (" + L + ")",
           "total rotation (deg)", "path length (" + L + ")"},
          {},
          {false, false, true, false, true, true, true, true}};
  Table x{{"vehicle", "quantity", "simulated", "documented", "simulated − documented", "source"}, {},
          {false, false, true, true, true, false}};
  for (const auto& run : e.vehicles) {
    const auto& r = run.trajectory;
    t.rows.push_back({run.vehicle->id, sim::status_name(r.status), fixed(r.time_to_rest_s, 2), d.vec(r.rest_position_W_m, Dimension::Length, 2),
                      fixed(wrap_deg(r.rest_heading_rad), 1), d.num(r.cg_displacement_m, Dimension::Length, 2),
                      fixed(r.total_rotation_rad * kRadToDeg, 1), d.num(r.path_length_m, Dimension::Length, 2)});
    const auto* ev = run.rest_evidence;
    if (!ev) {
      x.rows.push_back({run.vehicle->id, "rest", "", "not documented", "", ""});
      continue;
    }
    const sim::RestDifference diff = sim::rest_difference(r, *ev);
    if (diff.displacement_m) {
      x.rows.push_back({run.vehicle->id, "CG displacement (" + L + ")", d.num(r.cg_displacement_m, Dimension::Length, 2),
                        d.num(*ev->cg_displacement_m, Dimension::Length, 2),
                        d.num(*diff.displacement_m, Dimension::Length, 2), ev->source});
    }
    if (diff.rotation_rad) {
      x.rows.push_back({run.vehicle->id, "total rotation (deg)", fixed(r.total_rotation_rad * kRadToDeg, 1),
                        fixed(*ev->rotation_rad * kRadToDeg, 1), fixed(*diff.rotation_rad * kRadToDeg, 1),
                        ev->source});
    }
    if (diff.offset_W_m) {
      x.rows.push_back({run.vehicle->id, "rest CG (" + L + ")", d.vec(r.rest_position_W_m, Dimension::Length, 2),
                        d.vec(*ev->position_W_m, Dimension::Length, 2),
                        "distance " + d.num(diff.offset_W_m->norm(), Dimension::Length, 2), ev->source});
    }
    if (diff.heading_rad) {
      x.rows.push_back({run.vehicle->id, "rest heading (deg)", fixed(wrap_deg(r.rest_heading_rad), 1), fixed(wrap_deg(*ev->heading_rad), 1),
                        fixed(*diff.heading_rad * kRadToDeg, 1), ev->source});
    }
  }
  std::string out = html_table(t, "Simulated trajectories to rest (CVODE)");
  out += html_table(x, "Against the documented rest");
  if (e.secondary_contact) {
    out += "<p class=\"warn\">Secondary contact at t = " + fixed(e.secondary_contact->t_s, 2) + " s between " +
           xml_escape(e.secondary_contact->body_a) + " and " + xml_escape(e.secondary_contact->body_b) + " (reported, not resolved).</p>\n";
  }
  for (const auto& w : e.warnings) out += "<p class=\"warn\">" + xml_escape(w) + "</p>\n";
  return out;
}

}  // namespace

std::string correction_section(const CaseResults& c, const Display& d) {
  const scenario::Scenario& s = *c.scenario;
  std::string out = "<section id=\"correction\"><h2>EDR correction to the CG</h2>\n";
  if (!c.correction) return out + "<p>The scenario has no EDRs.</p></section>\n";
  const edr::ScenarioCorrection& k = *c.correction;
  const std::string L = d.unit(Dimension::Length), V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate),
                    A = d.unit(Dimension::Angle);
  out += "<p>The paper's closed form (Scurlock, Rich &amp; Poe, eqs. 71-84): each EDR's Δv, recorded off the CG, "
         "corrected to its vehicle's CG; the closing speed along the known closing direction (Appendix 2). Closing "
         "direction: " + xml_escape(k.closing_direction_basis) + ".</p>\n";
  Table t{{"EDR", "vehicle", "position (" + L + ")", "reading Δv_A (" + V + ")", "|R|", "status", "Δv_CG (" + V + ")",
           "|Δv| (" + V + ")", "Δω (" + W + ")", "PDOF (" + A + ")", "clock", "closing speed (" + V + ")"},
          {},
          {false, false, false, false, true, false, false, true, true, true, true, true}};
  for (const auto& e : k.edrs) {
    std::vector<std::string> row{e.edr->id, e.vehicle->id, d.vec(e.edr->r_BA_m, Dimension::Length, 2),
                                 d.vec(e.edr->dv_A_B_mps, Dimension::Speed, 2), fixed(e.result.det_R, 3),
                                 correction_status(e.result.status)};
    if (const auto& r = e.result.corrected) {
      row.insert(row.end(), {d.vec(r->dv_1_mps, Dimension::Speed, 2), d.num(r->dv_1_mag_mps, Dimension::Speed, 2),
                             d.num(r->domega_1_radps, Dimension::AngularRate, 1), fixed(wrap_deg(r->pdof_1_rad), 1),
                             std::to_string(geom::pdof_clock(r->pdof_1_rad)),
                             e.closing_speed_mps ? d.num(*e.closing_speed_mps, Dimension::Speed, 2) : "unknown"});
    } else {
      row.insert(row.end(), {"", "", "", "", "", ""});
    }
    t.rows.push_back(row);
  }
  for (const auto& a : s.evidence.accelerometers) {
    t.rows.push_back({"accelerometer " + a.id, a.vehicle, d.vec(a.r_BA_m, Dimension::Length, 2), "", "", "measured",
                      d.vec(a.dv_mps, Dimension::Speed, 2), d.num(a.dv_mps.norm(), Dimension::Speed, 2), "", "", "", ""});
  }
  for (const auto& x : s.evidence.impact_speeds) {
    t.rows.push_back({"documented impact speed", x.vehicle, "", "", "", "measured", "", "", "", "", "",
                      d.num(x.speed_mps, Dimension::Speed, 2)});
  }
  out += html_table(t);
  for (const auto& w : correction_warnings(k, c.correction_def)) out += "<p class=\"warn\">" + xml_escape(w) + "</p>\n";
  out += as_printed("crashfit correct", correct_table(s, k, c.correction_def, d.sys));
  return out + "</section>\n";
}

std::string impact_section(const CaseResults& c, const Display& d) {
  const std::vector<ShownEvent> events = shown_events(c);
  std::string out = "<section id=\"impact\"><h2>Impact</h2>\n";
  for (const auto& ev : events) {
    if (events.size() > 1) out += "<h3>" + xml_escape(ev.label) + "</h3>\n";
    out += impact_tables(ev.event->impact, d);
  }
  out += as_printed("crashfit impact", impact_table(*c.scenario, c.event.impact, c.correction, d.sys));
  return out + "</section>\n";
}

std::string rest_section(const CaseResults& c, const Display& d) {
  const std::vector<ShownEvent> events = shown_events(c);
  std::string out = "<section id=\"rest\"><h2>Rest poses against the evidence</h2>\n";
  for (const auto& ev : events) {
    if (events.size() > 1) out += "<h3>" + xml_escape(ev.label) + "</h3>\n";
    out += rest_tables(*ev.event, d);
  }
  if (c.event.vehicles.size() == 2) out += as_printed("crashfit simulate", simulate_table(*c.scenario, c.event, d.sys));
  return out + "</section>\n";
}

}  // namespace crashfit::report::html
