#include "inference/edr_evidence.h"

#include <cmath>

#include "uncertainty/monte_carlo.h"

namespace crashfit::inference {

namespace {

// The σ of a normal from its central 68.3 % interval, (q84.13 − q15.87)/2: robust to the heavy
// or cut tails a corridor gives, and the standard deviation when the spread is normal.
double central_sigma(const uncertainty::QuantityStats& q) {
  const auto lo = uncertainty::percentile(q, 159);
  const auto hi = uncertainty::percentile(q, 841);
  return lo && hi ? 0.5 * (*hi - *lo) : 0.0;
}

}  // namespace

std::vector<EdrSpread> fill_edr_tolerances(optimizer::FitProblem& p, unsigned threads) {
  std::vector<EdrSpread> out;
  bool needed = false;
  for (const auto& t : p.targets) needed = needed || t.tolerance_from_monte_carlo;
  if (!needed) return out;
  const scenario::Scenario& s = p.base;
  for (const auto& t : p.targets) {
    if (t.tolerance_from_monte_carlo && !s.uncertainty) {
      InputLocation w = t.def.where;
      if (w.file.empty()) w.file = s.file;
      w.key = w.key.empty() ? "tolerance" : w.key + ".tolerance";
      throw InputError(w, "an edr_dv target without a tolerance takes the Monte Carlo's spread of its EDR, which needs "
                          "an [uncertainty] section; add one or give tolerance = \"1 mph\"");
    }
  }
  uncertainty::McConfig cfg;
  cfg.trials = s.uncertainty->trials ? *s.uncertainty->trials : uncertainty::mc_defaults().trials;
  cfg.threads = threads;
  cfg.corridors = {uncertainty::default_corridor(s)};
  const uncertainty::McResult r = uncertainty::run_monte_carlo(s, cfg);
  for (auto& t : p.targets) {
    if (!t.tolerance_from_monte_carlo) continue;
    const uncertainty::RunResult* run = nullptr;
    for (const auto& rr : r.runs)
      if (rr.edr_id == t.def.edr && rr.vehicle_id == t.def.vehicle) run = &rr;
    EdrSpread e;
    e.vehicle = t.def.vehicle;
    e.edr = t.def.edr;
    switch (cfg.corridors[0].model) {
      case scenario::CorridorModel::None: e.corridor = "none"; break;
      case scenario::CorridorModel::Paper: e.corridor = "paper"; break;
      case scenario::CorridorModel::Custom: e.corridor = "custom"; break;
    }
    if (run != nullptr) {
      e.sigma_x_mps = central_sigma(run->stats[uncertainty::kDvX]);
      e.sigma_y_mps = central_sigma(run->stats[uncertainty::kDvY]);
      e.trials_ok = run->stats[uncertainty::kDvX].count;
      e.trials_failed = run->failed_total();
    }
    if (!(e.sigma_x_mps > 0.0 && e.sigma_y_mps > 0.0)) {
      InputLocation w = t.def.where;
      if (w.file.empty()) w.file = s.file;
      throw InputError(w, "the Monte Carlo gives EDR \"" + t.def.edr + "\" of \"" + t.def.vehicle +
                              "\" no spread (no uncertain input moves its corrected Δv): give the target a tolerance");
    }
    t.edr_tolerance_B_mps = {e.sigma_x_mps, e.sigma_y_mps};
    out.push_back(e);
  }
  return out;
}

}  // namespace crashfit::inference
