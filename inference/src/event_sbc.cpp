#include "event_sbc.h"

#include <chrono>
#include <cmath>

#include "units/input_error.h"

namespace crashfit::inference {


std::optional<optimizer::FitProblem> synthetic_evidence(const optimizer::FitProblem& p, const double* theta,
                                                        uncertainty::Stream& g) {
  for (const auto& t : p.targets) {
    if (t.def.kind == scenario::FitTargetKind::PathPoint || t.def.kind == scenario::FitTargetKind::Bound) {
      throw InputError(t.def.where, "target " + t.name + ": its evidence cannot be synthesised with Gaussian noise "
                                    "(a distance to a path, a bound): calibration takes rest, impact_point, dv, domega, "
                                    "speed and edr_dv targets");
    }
  }
  scenario::Scenario fitted;
  sim::EventResult e;
  const optimizer::Evaluation ev =
      optimizer::evaluate(p, std::vector<double>(theta, theta + p.parameters.size()), &fitted, &e);
  if (!ev.ok) return std::nullopt;
  optimizer::FitProblem out = p;
  for (std::size_t ti = 0; ti < out.targets.size(); ++ti) {
    optimizer::Target& t = out.targets[ti];
    const std::vector<optimizer::Residual>& res = ev.targets[ti].residuals;
    const auto sigma = [&](const char* name) {
      for (const auto& r : res)
        if (r.name == name) return r.sigma;
      return 0.0;
    };
    const auto noisy = [&](const char* name) {
      for (const auto& r : res)
        if (r.name == name) return r.simulated + r.sigma * uncertainty::sample_standard_normal(g);
      return 0.0;
    };
    const std::size_t k = static_cast<std::size_t>(t.role - 1);
    switch (t.def.kind) {
      case scenario::FitTargetKind::Rest: {
        scenario::RestEvidence& r = out.base.evidence.rests[static_cast<std::size_t>(t.rest_index)];
        const sim::TrajectoryResult& tr = e.vehicles[k].trajectory;
        if (r.position_W_m) {
          const double s = sigma("position");
          // Drawn in a stated order: the order of a call's arguments is unspecified.
          const double zx = uncertainty::sample_standard_normal(g);
          const double zy = uncertainty::sample_standard_normal(g);
          r.position_W_m = tr.rest_position_W_m + s * Eigen::Vector2d(zx, zy);
        }
        if (r.heading_rad) r.heading_rad = tr.rest_heading_rad + sigma("heading") * uncertainty::sample_standard_normal(g);
        if (r.cg_displacement_m) r.cg_displacement_m = noisy("displacement");
        if (r.rotation_rad) r.rotation_rad = noisy("rotation");
        break;
      }
      case scenario::FitTargetKind::ImpactPoint: t.crush_point_B_m = {noisy("x"), noisy("y")}; break;
      case scenario::FitTargetKind::Dv: t.def.dv_B_mps = Eigen::Vector2d{noisy("dv_x"), noisy("dv_y")}; break;  // braces: left to right
      case scenario::FitTargetKind::Domega: t.def.domega_radps = noisy("domega"); break;
      case scenario::FitTargetKind::Speed: t.def.speed_mps = noisy("speed"); break;
      case scenario::FitTargetKind::EdrDv: t.edr_dv_B_mps = {noisy("dv_x"), noisy("dv_y")}; break;
      case scenario::FitTargetKind::PathPoint:
      case scenario::FitTargetKind::Bound: break;  // refused above
    }
  }
  return out;
}

EventSbcResult run_event_sbc(const optimizer::FitProblem& p, const EventSbcDef& def) {
  const auto t0 = std::chrono::steady_clock::now();
  EventSbcResult out;
  const std::size_t d = p.parameters.size();
  for (const auto& q : p.parameters) out.names.push_back(q.name);
  const uncertainty::Target prior = posterior_target(p);
  uncertainty::SbcProblem<std::optional<optimizer::FitProblem>> sp;
  sp.dimension = d;
  sp.sample_prior = [&](uncertainty::Stream& g, double* theta) { prior.sample_prior(g, theta); };
  sp.simulate = [&](const double* theta, uncertainty::Stream& g) { return synthetic_evidence(p, theta, g); };
  sp.posterior = [&](const std::optional<optimizer::FitProblem>& y, std::uint64_t n, double* draws) {
    if (!y) return false;
    uncertainty::SamplerConfig cfg = sampler_config(*y, def.posterior);
    cfg.seed = uncertainty::sbc_stream_key(def.sbc.seed, n, 2);
    const uncertainty::PosteriorPart part = uncertainty::run_sampler(posterior_target(*y), cfg);
    if (part.status == uncertainty::SamplerStatus::InitFailed) return false;
    double tau = 1.0;
    bool unconverged = false;
    for (std::size_t i = 0; i < d; ++i) {
      const uncertainty::Summary s = uncertainty::summarise_parameter(part, i);
      if (std::isfinite(s.tau)) tau = std::max(tau, s.tau);
      unconverged = unconverged || !(s.rhat <= def.posterior.rhat_warn);
    }
    if (unconverged) ++out.unconverged;
    return uncertainty::independent_draws(part, def.sbc.draws, static_cast<std::size_t>(std::ceil(tau)), draws);
  };
  out.sbc = uncertainty::run_sbc(sp, def.sbc);
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace crashfit::inference
