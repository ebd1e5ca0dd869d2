#include "report/impact_report.h"

#include <cmath>
#include <numbers>

#include "provenance.h"
#include "report/table.h"

namespace crashfit::report {

namespace {

using sim::Vec2;
using units::Dimension;
using units::DisplaySystem;


using units::wrap_deg;

std::string model_name(sim::ImpactModel m) {
  switch (m) {
    case sim::ImpactModel::FullImpact: return "Brach / Kudlich-Slibar full impact (critical impulse ratio)";
    case sim::ImpactModel::GivenRatio: return "Brach / Kudlich-Slibar with a given impulse ratio";
    case sim::ImpactModel::Isotropic: return "the paper's isotropic restitution (eq. 98)";
  }
  return "";
}

const sim::BodyImpact& body(const sim::ImpactStage& st, int k) { return k == 0 ? st.result.body_1 : st.result.body_2; }
const scenario::VehicleSpec& vehicle_k(const sim::ImpactStage& st, int k) { return k == 0 ? *st.vehicle_1 : *st.vehicle_2; }

std::string object_kind(scenario::FixedObjectKind k) {
  switch (k) {
    case scenario::FixedObjectKind::Wall: return "rigid wall";
    case scenario::FixedObjectKind::Pole: return "rigid pole";
    case scenario::FixedObjectKind::Polygon: return "rigid polygon";
  }
  return "";
}

}  // namespace

std::string impact_table(const scenario::Scenario& s, const sim::ImpactStage& st,
                         const std::optional<edr::ScenarioCorrection>& edrs, DisplaySystem sys) {
  const Display d{sys};
  const std::string L = d.unit(Dimension::Length), V = d.unit(Dimension::Speed), W = d.unit(Dimension::AngularRate),
                    A = d.unit(Dimension::Angle), J = d.unit(Dimension::Impulse), E = d.unit(Dimension::Energy);
  const sim::ImpactResult& r = st.result;
  std::string out = "crashfit impact: " + s.name + " (" + s.file + ")\n";
  out += "Model: " + model_name(st.def.model) + "; e = " + fixed(st.def.restitution, 3);
  if (st.def.model != sim::ImpactModel::Isotropic) {
    out += std::string(st.object != nullptr ? "; vehicle-object friction " : "; inter-vehicle friction ") + (std::isinf(st.def.friction_cap) ? std::string("none") : fixed(st.def.friction_cap, 2));
  }
  if (st.def.model == sim::ImpactModel::GivenRatio) out += "; impulse ratio " + fixed(st.def.impulse_ratio, 3);
  out += "\nImpact point (earth frame): " + d.vec(st.input.contact.p_W_m, Dimension::Length, 3) + " " + L +
         "; normal " + "(" + fixed(st.input.contact.n_W.x(), 3) + ", " + fixed(st.input.contact.n_W.y(), 3) + ") from " +
         st.normal_source + "\n";
  if (st.object != nullptr) {
    out += "Fixed object: " + st.object->name + " (" + object_kind(st.object->kind) +
           ", infinite mass and yaw inertia, at rest); impact point from " + st.point_source + ", " + d.vec(st.r_1P_m, Dimension::Length, 3) +
           " " + L + " in " + st.vehicle_1->id + "'s frame; outline penetration " +
           d.num(st.object_penetration_m.value_or(0.0), Dimension::Length, 3) + " " + L + "\n";
  } else if (st.point_to_overlap_m) {
    out += "Impact point to the overlap of the outlines: " + d.num(*st.point_to_overlap_m, Dimension::Length, 3) + " " + L + "\n";
  }
  out += "\nPre-impact state (earth frame)\n";
  {
    Table t{{"vehicle", "CG (" + L + ")", "heading (" + A + ")", "velocity (" + V + ")", "yaw rate (" + W + ")"}, {},
            {false, false, true, false, true}};
    const sim::BodyState* states[] = {&st.input.state_1, &st.input.state_2};
    for (int k = 0; k < sim::vehicle_count(st); ++k) {
      t.rows.push_back({vehicle_k(st, k).id, d.vec(states[k]->r_W_m, Dimension::Length, 3),
                        d.num(states[k]->heading_rad, Dimension::Angle, 1), d.vec(states[k]->v_W_mps, Dimension::Speed, 2),
                        d.num(states[k]->yaw_rate_radps, Dimension::AngularRate, 1)});
    }
    out += render(t);
  }
  if (r.status != sim::ImpactStatus::Ok) {
    out += "\nNo result: " + std::string(sim::status_name(r.status)) + " (closing velocity at the impact point: normal " +
           d.num(r.closing_n_mps, Dimension::Speed, 3) + " " + V + ", tangential " + d.num(r.closing_t_mps, Dimension::Speed, 3) +
           " " + V + ")\n";
    return out;
  }
  out += "\nImpulse on " + st.vehicle_1->id + ": " + d.vec(r.impulse_W_ns, Dimension::Impulse, 1) + " " + J +
         " (earth frame); normal " + d.num(r.impulse_n_ns, Dimension::Impulse, 1) + ", tangential " +
         d.num(r.impulse_t_ns, Dimension::Impulse, 1) + " " + J + "\n";
  out += "Impulse ratio P_t/P_n " + fixed(r.impulse_ratio, 4) + "; critical ratio mu0 " +
         (r.critical_ratio ? fixed(*r.critical_ratio, 4) : std::string("n/a")) + (r.sliding ? "; SLIDING impact (ratio capped by the friction)" : "; not sliding") + "\n";
  out += "Closing velocity at P: normal " + d.num(r.closing_n_mps, Dimension::Speed, 3) + ", tangential " +
         d.num(r.closing_t_mps, Dimension::Speed, 3) + " " + V + "; separation: normal " + d.num(r.separation_n_mps, Dimension::Speed, 3) +
         ", tangential " + d.num(r.separation_t_mps, Dimension::Speed, 3) + " " + V + "\n";
  out += "Kinetic energy lost: " + d.num(r.energy_lost_J, Dimension::Energy, 0) + " " + E +
         (st.object != nullptr ? " (all of it to " + st.vehicle_1->id + ": the object is rigid)\n\n"
                               : " (EES split: equal crush stiffness, " + fixed(st.def.energy_share_1, 2) + " to " + st.vehicle_1->id + ")\n\n");
  {
    Table t{{"vehicle", "Δv earth (" + V + ")", "Δv own frame (" + V + ")", "|Δv| (" + V + ")", "Δω (" + W + ")",
             "PDOF (" + A + ")", "clock", "post velocity (" + V + ")", "post yaw rate (" + W + ")", "EES (" + V + ")"},
            {},
            {false, false, false, true, true, true, true, false, true, true}};
    for (int k = 0; k < sim::vehicle_count(st); ++k) {
      const sim::BodyImpact& b = body(st, k);
      t.rows.push_back({vehicle_k(st, k).id, d.vec(b.dv_W_mps, Dimension::Speed, 3), d.vec(b.dv_B_mps, Dimension::Speed, 3),
                        d.num(b.dv_B_mps.norm(), Dimension::Speed, 3), d.num(b.dyaw_rate_radps, Dimension::AngularRate, 1),
                        d.num(b.pdof_rad, Dimension::Angle, 1), std::to_string(b.pdof_clock),
                        d.vec(b.v_W_post_mps, Dimension::Speed, 2), d.num(b.yaw_rate_post_radps, Dimension::AngularRate, 1),
                        d.num(b.ees_mps, Dimension::Speed, 2)});
    }
    out += render(t);
  }

  // The cross-check: the simulated Δv (own frame) and Δω beside what the scenario measured.
  Table x{{"vehicle", "source", "Δv (" + V + ")", "simulated − source (" + V + ")", "Δω (" + W + ")"}, {},
          {false, false, false, false, true}};
  for (int k = 0; k < sim::vehicle_count(st); ++k) {
    const auto& v = vehicle_k(st, k);
    const sim::BodyImpact& b = body(st, k);
    x.rows.push_back({v.id, "simulated", d.vec(b.dv_B_mps, Dimension::Speed, 2), "", d.num(b.dyaw_rate_radps, Dimension::AngularRate, 1)});
    for (const auto& a : s.evidence.accelerometers) {
      if (a.vehicle != v.id || a.r_BA_m.norm() > 0.01) continue;
      x.rows.push_back({"", "accelerometer " + a.id, d.vec(a.dv_mps, Dimension::Speed, 2),
                        d.vec(b.dv_B_mps - a.dv_mps, Dimension::Speed, 2), ""});
    }
    for (const auto& y : s.evidence.yaw_rates) {
      if (y.vehicle != v.id || !y.peak_radps) continue;
      x.rows.push_back({"", "rate gyro peak", "", "", d.num(*y.peak_radps, Dimension::AngularRate, 1)});
    }
    if (edrs) {
      for (const auto& e : edrs->edrs) {
        if (e.vehicle != &v || !e.result.corrected) continue;
        x.rows.push_back({"", "EDR " + e.edr->id + " corrected (eqs. 81-82)", d.vec(e.result.corrected->dv_1_mps, Dimension::Speed, 2),
                          d.vec(b.dv_B_mps - e.result.corrected->dv_1_mps, Dimension::Speed, 2),
                          d.num(e.result.corrected->domega_1_radps, Dimension::AngularRate, 1)});
      }
    }
  }
  out += "\nSimulated Δv against the measurements (own frame)\n" + render(x);
  if (!st.warnings.empty()) {
    out += "\nWarnings\n";
    for (const auto& w : st.warnings) out += "  " + w + "\n";
  }
  return out;
}

nlohmann::json impact_json(const scenario::Scenario& s, const sim::ImpactStage& st,
                           const std::optional<edr::ScenarioCorrection>& edrs, const std::string& version) {
  using nlohmann::json;
  const sim::ImpactResult& r = st.result;
  json j = provenance_json(version, s.name, s.file);
  j["status"] = sim::status_name(r.status);
  j["model"] = model_name(st.def.model);
  j["restitution"] = st.def.restitution;
  j["friction_cap"] = std::isinf(st.def.friction_cap) ? json(nullptr) : json(st.def.friction_cap);
  j["impact_point_W_m"] = json_vec(st.input.contact.p_W_m);
  j["normal_W"] = json_vec(st.input.contact.n_W);
  j["normal_source"] = st.normal_source;
  j["point_to_overlap_m"] = st.point_to_overlap_m ? json(*st.point_to_overlap_m) : json(nullptr);
  j["closing_velocity_W_mps"] = json_vec(r.v_rel_closing_W_mps);
  j["closing_normal_mps"] = r.closing_n_mps;
  j["closing_tangential_mps"] = r.closing_t_mps;
  j["warnings"] = st.warnings;
  const bool ok = r.status == sim::ImpactStatus::Ok;
  j["impulse_W_ns"] = ok ? json_vec(r.impulse_W_ns) : json(nullptr);
  j["impulse_normal_ns"] = ok ? json(r.impulse_n_ns) : json(nullptr);
  j["impulse_tangential_ns"] = ok ? json(r.impulse_t_ns) : json(nullptr);
  j["impulse_ratio"] = ok ? json(r.impulse_ratio) : json(nullptr);
  j["critical_impulse_ratio"] = r.critical_ratio ? json(*r.critical_ratio) : json(nullptr);
  j["sliding"] = ok ? json(r.sliding) : json(nullptr);
  j["separation_velocity_W_mps"] = ok ? json_vec(r.v_rel_separation_W_mps) : json(nullptr);
  j["separation_normal_mps"] = ok ? json(r.separation_n_mps) : json(nullptr);
  j["separation_tangential_mps"] = ok ? json(r.separation_t_mps) : json(nullptr);
  j["energy_loss_j"] = ok ? json(r.energy_lost_J) : json(nullptr);
  j["ees_split_rule"] = st.object != nullptr ? std::string("all of the loss to vehicle 1: the object is rigid (EES as a rigid-barrier speed)") : "equal contact force through linear crush springs in series (Emori, SAE 680016); share to vehicle 1 = " +
                        fixed(st.def.energy_share_1, 3);
  json vehicles = json::array();
  const sim::BodyState* states[] = {&st.input.state_1, &st.input.state_2};
  for (int k = 0; k < sim::vehicle_count(st); ++k) {
    const sim::BodyImpact& b = body(st, k);
    json v{{"id", vehicle_k(st, k).id},
           {"pre_r_W_m", json_vec(states[k]->r_W_m)},
           {"pre_heading_rad", states[k]->heading_rad},
           {"pre_v_W_mps", json_vec(states[k]->v_W_mps)},
           {"pre_omega_radps", states[k]->yaw_rate_radps}};
    if (ok) {
      v["impulse_W_ns"] = json_vec(b.impulse_W_ns);
      v["impulse_B_ns"] = json_vec(b.impulse_B_ns);
      v["dv_W_mps"] = json_vec(b.dv_W_mps);
      v["dv_B_mps"] = json_vec(b.dv_B_mps);
      v["domega_radps"] = b.dyaw_rate_radps;
      v["pdof_deg"] = wrap_deg(b.pdof_rad);
      v["pdof_clock"] = b.pdof_clock;
      v["v_post_W_mps"] = json_vec(b.v_W_post_mps);
      v["omega_post_radps"] = b.yaw_rate_post_radps;
      v["energy_j"] = b.energy_J;
      v["ees_mps"] = b.ees_mps;
    }
    vehicles.push_back(v);
  }
  j["vehicles"] = vehicles;
  if (st.object != nullptr) {
    j["object"] = {{"name", st.object->name},
                   {"kind", object_kind(st.object->kind)},
                   {"impact_point_B_m", json_vec(st.r_1P_m)},
                   {"impact_point_source", st.point_source},
                   {"penetration_m", st.object_penetration_m ? json(*st.object_penetration_m) : json(nullptr)},
                   {"impulse_W_ns", ok ? json_vec(r.body_2.impulse_W_ns) : json(nullptr)}};
  }
  json cross = json::array();
  if (edrs && ok) {
    for (const auto& e : edrs->edrs) {
      if (!e.result.corrected) continue;
      const sim::BodyImpact& b = e.vehicle == st.vehicle_1 ? r.body_1 : r.body_2;
      cross.push_back({{"edr", e.edr->id},
                       {"vehicle", e.vehicle->id},
                       {"edr_dv_cg_mps", json_vec(e.result.corrected->dv_1_mps)},
                       {"simulated_dv_B_mps", json_vec(b.dv_B_mps)},
                       {"difference_mps", json_vec(b.dv_B_mps - e.result.corrected->dv_1_mps)},
                       {"edr_domega_radps", e.result.corrected->domega_1_radps},
                       {"simulated_domega_radps", b.dyaw_rate_radps}});
    }
  }
  j["edr_cross_check"] = cross;
  return j;
}

}  // namespace crashfit::report
