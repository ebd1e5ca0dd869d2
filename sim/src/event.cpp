#include "sim/event.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "sim/contact.h"
#include "sim/fixed_object.h"
#include "vehicle/outline.h"

namespace crashfit::sim {

namespace {

// The pose of a run at time t: the sample at or before t, or its end once it has stopped. The
// paths share the output interval, so sample k is at k·Δt in both.
PathSample pose_at(const TrajectoryResult& r, std::size_t k) {
  if (k < r.path.size()) return r.path[k];
  return r.end;
}

}  // namespace

EventDef event_defaults() { return EventDef{}; }

namespace {

// A contact found by sampling the paths, with what resolving it needs.
struct FoundContact {
  SecondaryContact contact;
  std::size_t sample = 0;
  int vehicle = 0;                 // the vehicle in contact (0 or 1); with another vehicle, 0
  int obstacle = -1;               // index into the obstacles, or -1 for the other vehicle
  Vec2 normal_W = Vec2::Zero();    // from the other body into `vehicle`
};

// The outlines of the secondary contacts: the vehicles' (from the impact's setup) and the road's
// obstacles (the model's).
struct Bodies {
  const vehicle::Outline* outline[2] = {nullptr, nullptr};
  const std::vector<std::pair<std::string, vehicle::Outline>>& obstacles;
  // The index in `obstacles` of the fixed object of the impact, or -1: the vehicle starts in
  // contact with it, so a contact counts only once they have been apart.
  int impact_object = -1;
};

// The first contact at or after sample `from`: between the vehicles once they have been apart (since
// the impact or since the last resolved contact), or of a vehicle with an obstacle.
std::optional<FoundContact> find_contact(const std::vector<VehicleRun>& runs, const Bodies& b, std::size_t from,
                                         bool apart_at_start, bool& ever_apart) {
  // One run after an impact with a fixed object (it has no vehicle to meet again), else two.
  const int count = static_cast<int>(runs.size());
  std::size_t n = 0;
  for (const VehicleRun& r : runs) n = std::max(n, r.trajectory.path.size());
  ++n;
  const double dt = runs[0].model.def.output_interval_s;
  bool apart = apart_at_start;
  // A contact with an obstacle counts when it begins: not while it goes on from the sample before.
  std::vector<std::array<bool, 2>> touching(b.obstacles.size(), {false, false});
  if (from == 0 && b.impact_object >= 0) touching[static_cast<std::size_t>(b.impact_object)][0] = true;
  if (from > 0) {
    for (int k = 0; k < count; ++k) {
      const PathSample p = pose_at(runs[static_cast<std::size_t>(k)].trajectory, from - 1);
      for (std::size_t o = 0; o < b.obstacles.size(); ++o) {
        touching[o][static_cast<std::size_t>(k)] =
            contact_geometry(*b.outline[k], p.r_W_m, p.heading_rad, b.obstacles[o].second, Vec2::Zero(), 0.0).in_contact;
      }
    }
  }
  for (std::size_t i = from; i < n; ++i) {
    const PathSample p[] = {pose_at(runs[0].trajectory, i), pose_at(runs[static_cast<std::size_t>(count - 1)].trajectory, i)};
    if (count == 2) {
      const ContactGeometry g = contact_geometry(*b.outline[0], p[0].r_W_m, p[0].heading_rad, *b.outline[1], p[1].r_W_m, p[1].heading_rad);
      if (!g.in_contact) {
        apart = ever_apart = true;
      } else if (apart && g.normal_W) {
        return FoundContact{{static_cast<double>(i) * dt, g.manifold_points_W.empty() ? p[0].r_W_m : g.manifold_points_W[0],
                             runs[0].vehicle->id, runs[1].vehicle->id},
                            i, 0, -1, *g.normal_W};
      }
    }
    for (int k = 0; k < count; ++k) {
      for (std::size_t o = 0; o < b.obstacles.size(); ++o) {
        // The obstacle is body 2 (its outline is already in W), so the normal points into the vehicle.
        const ContactGeometry h =
            contact_geometry(*b.outline[k], p[k].r_W_m, p[k].heading_rad, b.obstacles[o].second, Vec2::Zero(), 0.0);
        const bool began = h.in_contact && !touching[o][static_cast<std::size_t>(k)];
        touching[o][static_cast<std::size_t>(k)] = h.in_contact;
        if (began && h.normal_W) {
          return FoundContact{{static_cast<double>(i) * dt, h.manifold_points_W.empty() ? p[k].r_W_m : h.manifold_points_W[0],
                               runs[static_cast<std::size_t>(k)].vehicle->id, b.obstacles[o].first},
                              i, k, static_cast<int>(o), *h.normal_W};
        }
      }
    }
  }
  return std::nullopt;
}

BodyState state_of(const PathSample& p) {
  BodyState st;
  st.r_W_m = p.r_W_m;
  st.heading_rad = p.heading_rad;
  st.v_W_mps = p.v_W_mps;
  st.yaw_rate_radps = p.yaw_rate_radps;
  return st;
}

// Continues a run from sample i with a new state: the samples before i stay, the rest is a new
// integration whose times, path length and rotation continue the old ones.
void continue_run(VehicleRun& run, std::size_t i, const Vec2& v_W, double yaw_rate, const Vec2& r_start) {
  TrajectoryResult& base = run.trajectory;
  const PathSample at = pose_at(base, i);
  const Vec2 v_B = geom::to_B(at.heading_rad, v_W);
  TrajectoryResult tail = simulate_trajectory(run.model, initial_state(at.r_W_m, at.heading_rad, v_B, yaw_rate));
  const double psi_start = base.path.empty() ? at.heading_rad : base.path.front().heading_rad;
  base.path.resize(std::min(i, base.path.size()));
  for (PathSample p : tail.path) {
    p.t_s += at.t_s;
    p.path_length_m += at.path_length_m;
    base.path.push_back(p);
  }
  base.status = tail.status;
  base.cvode_flag = tail.cvode_flag;
  base.cvode_flag_name = tail.cvode_flag_name;
  base.message = tail.message;
  base.end = tail.end;
  base.end.t_s += at.t_s;
  base.end.path_length_m += at.path_length_m;
  base.time_to_rest_s = base.end.t_s;
  base.rest_position_W_m = tail.rest_position_W_m;
  base.rest_heading_rad = tail.rest_heading_rad;
  base.path_length_m = base.end.path_length_m;
  base.total_rotation_rad = tail.rest_heading_rad - psi_start;
  base.cg_displacement_m = (tail.rest_position_W_m - r_start).norm();
  base.rhs_evaluations += tail.rhs_evaluations;
  base.steps += tail.steps;
  base.zone_crossings += tail.zone_crossings;
  base.solver_restarts += tail.solver_restarts;
}

}  // namespace

EventModel make_event_model(const scenario::Scenario& s) {
  EventModel m;
  m.impact = make_impact_setup(s);
  const scenario::VehicleSpec* vehicles[] = {m.impact.vehicle_1, m.impact.vehicle_2};
  m.vehicle_count = m.impact.object != nullptr ? 1 : 2;
  for (int k = 0; k < m.vehicle_count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    m.trajectory[i] = trajectory_model_of(s, *vehicles[k]);
    for (const auto& r : s.evidence.rests) {
      if (r.vehicle == vehicles[k]->id) {
        m.rest_evidence[i] = &r;
        break;
      }
    }
  }
  if (!m.impact.outline_1) {
    m.no_contact_check_reason = m.impact.no_outline_reason;
    return m;
  }
  try {
    if (s.road) {
      for (const auto& ob : s.road->obstacles) {
        // The object of the impact is added below, once (it may be this obstacle).
        if (m.impact.object != nullptr && ob.name == m.impact.object->obstacle) continue;
        m.obstacles.emplace_back(ob.name, vehicle::polygon_outline(ob.polygon_W_m, ob.where));
      }
    }
    if (const scenario::FixedObjectSpec* obj = m.impact.object) {
      m.impact_object = static_cast<int>(m.obstacles.size());
      m.obstacles.emplace_back(obj->name, vehicle::polygon_outline(contact_polygon_W(*obj, m.impact.state_1.r_W_m), obj->where));
    }
  } catch (const InputError& e) {
    m.obstacles.clear();
    m.impact_object = -1;
    m.no_contact_check_reason = e.message();
  }
  return m;
}

EventResult simulate_event(const scenario::Scenario& s, const EventDef& def) { return simulate_event(make_event_model(s), def); }

EventResult simulate_event(const EventModel& m, const EventDef& def) {
  EventResult out;
  simulate_event(m, def, out);
  return out;
}

void simulate_event(const EventModel& m, const EventDef& def, EventResult& out) {
  out.impact = run_impact_stage(m.impact, impact_stage_defaults());
  out.warnings = out.impact.warnings;
  out.secondary_contact.reset();
  out.resolved_contacts.clear();
  if (out.impact.result.status != ImpactStatus::Ok) {
    out.vehicles.clear();
    return;
  }

  // Trajectory to rest of each vehicle, from its post-impact state.
  // With a fixed object only vehicle 1 moves on (the object is body 2 and stays where it is).
  const int count = m.vehicle_count;
  const BodyState* pre[] = {&out.impact.input.state_1, &out.impact.input.state_2};
  const BodyImpact* post[] = {&out.impact.result.body_1, &out.impact.result.body_2};
  const scenario::VehicleSpec* vehicles[] = {out.impact.vehicle_1, out.impact.vehicle_2};
  out.vehicles.resize(static_cast<std::size_t>(count));  // the runs of the last event are reused in place
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    VehicleRun& run = out.vehicles[i];
    run.vehicle = vehicles[k];
    run.model = m.trajectory[i];
    run.rest_evidence = m.rest_evidence[i];
    run.simulated = def.trajectories[i];
    if (!run.simulated) {
      run.trajectory = TrajectoryResult{};
      continue;
    }
    const double psi = pre[k]->heading_rad;
    const Vec2 v_B = geom::to_B(psi, post[k]->v_W_post_mps);
    run.trajectory = simulate_trajectory(run.model, initial_state(pre[k]->r_W_m, psi, v_B, post[k]->yaw_rate_post_radps));
  }
  if (!def.check_secondary_contacts) return;
  assert(m.trajectory[0].def.record_path && (count == 1 || m.trajectory[1].def.record_path) && def.trajectories[0] &&
         (count == 1 || def.trajectories[1]) && "secondary contacts are found on the paths");

  // Secondary contacts, by sampling both paths at their common output times.
  if (!m.no_contact_check_reason.empty()) {
    out.warnings.push_back("secondary contacts were not checked: " + m.no_contact_check_reason);
    return;
  }
  const Bodies bodies{{&*m.impact.outline_1, count == 2 ? &*m.impact.outline_2 : nullptr}, m.obstacles, m.impact_object};
  std::size_t from = 0;
  bool apart = false, ever_apart = false;
  for (;;) {
    const auto found = find_contact(out.vehicles, bodies, from, apart, ever_apart);
    if (!found) break;
    const bool resolve = def.resolve_secondary_contacts &&
                         static_cast<int>(out.resolved_contacts.size()) < def.max_secondary_contacts;
    if (!resolve) {
      out.secondary_contact = found->contact;
      out.warnings.push_back("secondary contact at t = " + std::to_string(found->contact.t_s) + " s between " +
                             found->contact.body_a + " and " + found->contact.body_b +
                             (def.resolve_secondary_contacts ? "; not resolved: the limit of resolved contacts is reached"
                                                             : "; reported, not resolved: the paths after it ignore the contact"));
      break;
    }
    // A second impulse at the contact: the vehicle in contact is body 1, the other vehicle or a
    // fixed obstacle body 2, the normal from the outlines' manifold.
    const std::size_t i = found->sample;
    const int k1 = found->vehicle;
    ImpactInput in;
    in.body_1 = {BodyType::Vehicle, out.vehicles[static_cast<std::size_t>(k1)].model.mass_kg,
                 out.vehicles[static_cast<std::size_t>(k1)].model.yaw_inertia_kgm2};
    in.state_1 = state_of(pose_at(out.vehicles[static_cast<std::size_t>(k1)].trajectory, i));
    if (found->obstacle < 0) {
      in.body_2 = {BodyType::Vehicle, out.vehicles[1].model.mass_kg, out.vehicles[1].model.yaw_inertia_kgm2};
      in.state_2 = state_of(pose_at(out.vehicles[1].trajectory, i));
    } else {
      in.body_2 = {BodyType::FixedObstacle, kUnset, kUnset};
      in.state_2 = BodyState{Vec2::Zero(), 0.0, Vec2::Zero(), 0.0};
    }
    in.contact = {found->contact.point_W_m, found->normal_W};
    const ImpactResult r = solve_impact(in, out.impact.def);
    out.resolved_contacts.push_back({found->contact, r});
    if (r.status == ImpactStatus::Ok) {
      continue_run(out.vehicles[static_cast<std::size_t>(k1)], i, r.body_1.v_W_post_mps, r.body_1.yaw_rate_post_radps, pre[k1]->r_W_m);
      if (found->obstacle < 0) continue_run(out.vehicles[1], i, r.body_2.v_W_post_mps, r.body_2.yaw_rate_post_radps, pre[1]->r_W_m);
    } else {
      out.warnings.push_back("secondary contact at t = " + std::to_string(found->contact.t_s) + " s between " +
                             found->contact.body_a + " and " + found->contact.body_b + " gave no impulse (" +
                             status_name(r.status) + "); the paths carry on through it");
    }
    // Look again from the next sample; the bodies in contact must separate before they count again.
    from = i + 1;
    apart = false;
  }
  if (count == 2 && !ever_apart) out.warnings.push_back("the vehicles' outlines never separate after the impact");
}

}  // namespace crashfit::sim
