// The posterior of the event (inference/event_posterior.h) on the full simulator: a conjugate
// normal problem whose posterior is known in closed form (a recorded pre-crash speed ± σ and a
// normal prior on the speed), the target's own σ replacing its tolerance, failed simulations
// counted and excluded, the same draws for any thread count, and the statements of --probability.
#include "inference/event_posterior.h"

#include <gtest/gtest.h>

#include <cmath>

#include "optimizer/fit.h"
#include "tests/support/iptm.h"
#include "vehicle/crush_profile.h"
#include "vehicle/inertia.h"
#include "tests/support/conversions.h"

namespace crashfit::inference {
namespace inference_event_posterior_test {

using scenario::FitParameterKind;
using scenario::FitTargetKind;

using crashfit::test::kMph;

scenario::FitParameterSpec speed_parameter(double lower, double upper) {
  scenario::FitParameterSpec d;
  d.kind = FitParameterKind::Speed;
  d.vehicle = "buick";
  d.initial = 0.5 * (lower + upper);
  d.lower = lower;
  d.upper = upper;
  return d;
}

scenario::FitTargetSpec recorded_speed(double v_mps, double tolerance_mps) {
  scenario::FitTargetSpec t;
  t.kind = FitTargetKind::Speed;
  t.vehicle = "buick";
  t.speed_mps = v_mps;
  t.tolerance = tolerance_mps;
  return t;
}

optimizer::FitProblem problem_of(const std::vector<scenario::FitParameterSpec>& params,
                                 const std::vector<scenario::FitTargetSpec>& targets) {
  scenario::FitSpec f;
  f.parameters = params;
  f.targets = targets;
  return optimizer::make_fit_problem(test::iptm_scenario(), f);
}

EventPosterior run(const optimizer::FitProblem& p, std::uint64_t draws, std::uint64_t warmup, unsigned threads,
                   const std::vector<Statement>& statements = {}) {
  PosteriorDef def = posterior_defaults();
  // 2·max(d, 4) walkers, fewer than the default's 20·d, for short runs of many steps; the KDE
  // moves then have one cluster of kernels.
  def.walkers = 2 * std::max<std::size_t>(p.parameters.size(), 4);
  def.draws = draws;
  def.warmup_steps = warmup;
  def.threads = threads;
  def.predictive_draws = 32;
  def.prior_draws = 400;
  uncertainty::SamplerConfig cfg = sampler_config(p, def);
  cfg.seed = 20180;
  return run_event_posterior(p, def, cfg, statements);
}

// Normal prior N(μ0, σ0²) on the Buick's speed and a recorded speed d ± σ: the posterior is
// N(μ, s²) with 1/s² = 1/σ0² + 1/σ² and μ = s²(μ0/σ0² + d/σ²) (the bounds, 8σ0 away, do not cut
// it). Checked within 4 Monte Carlo standard errors, on the full simulator (every evaluation
// runs the impulse model and both trajectories to rest).
void expect_conjugate(const EventPosterior& r, double mean, double sd) {
  ASSERT_EQ(r.parameters.size(), 1u);
  const uncertainty::Summary& s = r.parameters[0].summary;
  EXPECT_NEAR(s.mean, mean, 4.0 * s.mcse_mean) << "mcse " << s.mcse_mean;
  EXPECT_NEAR(s.quantiles[0], mean - 1.959964 * sd, 4.0 * s.mcse_quantiles[0]);
  EXPECT_NEAR(s.quantiles[4], mean + 1.959964 * sd, 4.0 * s.mcse_quantiles[4]);
  EXPECT_NEAR(s.sd / sd, 1.0, 0.15);  // measured 0.976 (tolerance) and 0.984 (sigma) at 3200 draws
}

scenario::FitParameterSpec normal_prior_speed() {
  scenario::FitParameterSpec q = speed_parameter(3.0, 20.0);
  q.prior.kind = scenario::FitPriorKind::Normal;
  q.prior.mean = 11.0;
  q.prior.sd = 1.0;
  q.prior.source = "test";
  return q;
}

TEST(EventPosterior, NormalPriorAndRecordedSpeedGiveTheConjugatePosterior) {
  const optimizer::FitProblem p = problem_of({normal_prior_speed()}, {recorded_speed(12.5, 0.5)});
  const EventPosterior r = run(p, 3200, 100, 2);
  // 1/s² = 1 + 4 = 5: s = 0.4472 m/s, μ = (11 + 12.5·4)/5 = 12.2 m/s.
  expect_conjugate(r, 12.2, std::sqrt(1.0 / 5.0));
  EXPECT_EQ(r.failed, 0u);
  // The derived impact speed of the Buick is the parameter itself; the Chevy was at rest.
  EXPECT_EQ(r.derived[6].name, "buick.impact_speed_mps");
  EXPECT_NEAR(r.derived[6].summary.mean, r.parameters[0].summary.mean, 1e-9);
  EXPECT_EQ(r.derived[0].summary.sd, 0.0);
  EXPECT_TRUE(is_constant(r.derived[0].summary));  // no R̂ and no ESS for it
  EXPECT_FALSE(is_constant(r.parameters[0].summary));
  // The predictive of the recorded speed is the posterior of the speed: documented 12.5 m/s.
  ASSERT_EQ(r.predictive.size(), 1u);
  EXPECT_EQ(r.predictive[0].documented, 12.5);
  EXPECT_NEAR(r.predictive[0].mean, 12.2, 0.25);  // 32 draws of sd 0.45: ±0.08 m/s at one sd
}

TEST(EventPosterior, ATargetsSigmaReplacesItsTolerance) {
  scenario::FitTargetSpec t = recorded_speed(12.5, 0.5);
  t.sigma = 1.0;  // the likelihood's σ: 1/s² = 1 + 1, μ = (11 + 12.5)/2
  const optimizer::FitProblem p = problem_of({normal_prior_speed()}, {t});
  expect_conjugate(run(p, 3200, 100, 2), 11.75, std::sqrt(0.5));
}

TEST(EventPosterior, FailedSimulationsAreCountedAndExcluded) {
  // An impact point shifted up to 3 m along the Chevy's right side: beyond its body the impact
  // stage refuses the point (sim/impact_stage.h), so that part of the box has no posterior mass
  // and its evaluations are counted, never fatal.
  scenario::FitParameterSpec offset;
  offset.kind = FitParameterKind::ImpactOffset;
  offset.crush = "contact damage only";
  offset.initial = 0.0;
  offset.lower = -3.0;
  offset.upper = 3.0;
  const optimizer::FitProblem p = problem_of({speed_parameter(5.0, 20.0), offset}, {recorded_speed(12.5, 1.0)});
  const EventPosterior r = run(p, 1024, 16, 2);
  EXPECT_GT(r.failed, 0u);
  std::size_t checked = 0;
  for (const auto& run : r.part.runs) {
    for (std::size_t k = 0; k < run.theta.size() && checked < 64; k += 2 * 7, ++checked) {
      EXPECT_TRUE(log_posterior(p, &run.theta[k]).ok) << "a stored draw whose event fails";
    }
  }
}

TEST(EventPosterior, TheDrawsDoNotDependOnTheThreadCount) {
  const optimizer::FitProblem p = problem_of({speed_parameter(5.0, 20.0)}, {recorded_speed(12.5, 1.0)});
  const EventPosterior one = run(p, 256, 8, 1), two = run(p, 256, 8, 2);
  EXPECT_TRUE(uncertainty::same_result(one.part, two.part));
  ASSERT_EQ(one.derived.size(), two.derived.size());
  for (std::size_t j = 0; j < one.derived.size(); ++j) {
    EXPECT_EQ(one.derived[j].summary.mean, two.derived[j].summary.mean) << one.derived[j].name;
  }
  ASSERT_EQ(one.predictive.size(), two.predictive.size());
  EXPECT_EQ(one.predictive[0].mean, two.predictive[0].mean);
}

TEST(EventPosterior, StatementsParseWithUnitsAndRefuseWhatIsNotOne) {
  const optimizer::FitProblem p = problem_of({speed_parameter(5.0, 20.0)}, {recorded_speed(12.5, 1.0)});
  const Statement a = parse_statement("buick.speed > 30 mph", p);
  EXPECT_EQ(a.quantity, 0u);
  EXPECT_TRUE(a.greater);
  EXPECT_NEAR(a.value_si, 30 * kMph, 1e-12);
  const Statement b = parse_statement("buick.impact_speed <= 25 mph", p);  // a derived quantity without its suffix
  EXPECT_EQ(b.quantity, 1u + 6u);
  EXPECT_FALSE(b.greater);
  EXPECT_THROW(parse_statement("buick.speed 30 mph", p), InputError);    // no operator
  EXPECT_THROW(parse_statement("ford.speed > 30 mph", p), InputError);   // unknown quantity
  EXPECT_THROW(parse_statement("buick.speed > 30 ft", p), InputError);   // wrong dimension
  EXPECT_THROW(parse_statement("buick.speed > 30", p), InputError);      // no unit
  try {
    parse_statement("ford.speed > 30 mph", p);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("buick.speed"), std::string::npos) << e.what();  // names the choices
  }
}

TEST(EventPosterior, TheProbabilityOfAStatementIsTheShareOfDraws) {
  // With a flat prior and a recorded speed 12.5 ± 1 m/s, P(speed > 12.5 m/s) = 1/2.
  const optimizer::FitProblem p = problem_of({speed_parameter(5.0, 20.0)}, {recorded_speed(12.5, 1.0)});
  const EventPosterior r = run(p, 1600, 50, 2, {parse_statement("buick.speed > 12.5 m/s", p)});
  ASSERT_EQ(r.probabilities.size(), 1u);
  EXPECT_NEAR(r.probabilities[0].probability.p, 0.5, 4.0 * r.probabilities[0].probability.mcse);
}

TEST(EventPosterior, PriorsHaveTheirLogDensity) {
  scenario::FitParameterSpec q = speed_parameter(5.0, 20.0);
  q.prior.kind = scenario::FitPriorKind::Triangular;
  q.prior.mode = 10.0;
  q.prior.source = "test";
  const optimizer::FitProblem p = problem_of({q}, {recorded_speed(12.5, 1.0)});
  // log p(θ) − log p(θ') = log(f(θ)/f(θ')) + the likelihood's difference, both known here.
  const double a = 8.0, b = 16.0;
  const double la = log_posterior(p, &a).log_density, lb = log_posterior(p, &b).log_density;
  const double fa = 2 * (a - 5) / (15.0 * 5.0), fb = 2 * (20 - b) / (15.0 * 10.0);
  const double like = -0.5 * ((a - 12.5) * (a - 12.5) - (b - 12.5) * (b - 12.5));
  EXPECT_NEAR(la - lb, std::log(fa / fb) + like, 1e-9);
  const double outside = 4.0;
  EXPECT_EQ(log_posterior(p, &outside).log_density, -std::numeric_limits<double>::infinity());
}

}  // namespace inference_event_posterior_test
}  // namespace crashfit::inference

namespace crashfit::inference {
namespace inference_event_posterior_test {

// An estimated yaw inertia as a free parameter takes the estimate's measured accuracy as its
// prior (normal, sd 7.86 % of the estimate: vehicle/inertia.h). With evidence that does not
// involve it (a recorded speed only), its posterior is that prior: mean and sd within 4 MCSE and
// 15 %.
TEST(EventPosterior, AnEstimatedYawInertiaHasTheMeasuredSpreadAsItsPrior) {
  scenario::Scenario s = test::iptm_scenario();
  scenario::VehicleSpec& chevy = s.vehicles[0].id == "chevy" ? s.vehicles[0] : s.vehicles[1];
  chevy.yaw_inertia_kgm2.reset();  // yaw_inertia = "estimate"
  const double est = vehicle::yaw_inertia(chevy).value_kgm2;
  scenario::FitParameterSpec inertia;
  inertia.kind = FitParameterKind::YawInertia;
  inertia.vehicle = "chevy";
  inertia.initial = est;
  inertia.lower = 0.7 * est;  // ±3.8 sd: the truncation moves the mean and sd by < 1e-3
  inertia.upper = 1.3 * est;
  scenario::FitSpec f;
  f.parameters = {speed_parameter(5.0, 20.0), inertia};
  f.targets = {recorded_speed(12.5, 1.0)};
  const optimizer::FitProblem p = optimizer::make_fit_problem(s, f);
  ASSERT_EQ(p.parameters[1].def.prior.kind, scenario::FitPriorKind::Normal);
  EXPECT_NEAR(p.parameters[1].def.prior.sd / est, 0.0786, 1e-12);
  const EventPosterior r = run(p, 3200, 100, 2);
  const uncertainty::Summary& q = r.parameters[1].summary;
  EXPECT_NEAR(q.mean, est, 4.0 * q.mcse_mean);
  EXPECT_NEAR(q.sd / (0.0786 * est), 1.0, 0.15);  // measured 0.981
  EXPECT_EQ(r.parameters[1].prior, "normal");
}

}  // namespace inference_event_posterior_test
}  // namespace crashfit::inference

#include "tests/support/defaults.h"

namespace crashfit::inference {
namespace inference_event_posterior_test {

// Every default of PosteriorDef is its in-class value and what posterior_defaults() returns, as
// event_posterior.h documents them.
TEST(EventPosterior, DefaultsAreTheInClassValues) {
  const PosteriorDef in_class{}, fn = posterior_defaults();
  using test::expect_default;
  expect_default<std::size_t>(in_class.walkers, fn.walkers, 0, "walkers");
  expect_default<std::uint64_t>(in_class.ensembles, fn.ensembles, 4, "ensembles");
  expect_default<std::uint64_t>(in_class.draws, fn.draws, 64000, "draws");
  expect_default<std::uint64_t>(in_class.warmup_steps, fn.warmup_steps, 0, "warmup_steps");
  EXPECT_FALSE(in_class.target_ess.has_value());
  EXPECT_FALSE(fn.target_ess.has_value());
  expect_default(in_class.threads, fn.threads, 0u, "threads");
  expect_default<std::size_t>(in_class.predictive_draws, fn.predictive_draws, 200, "predictive_draws");
  expect_default<std::size_t>(in_class.prior_draws, fn.prior_draws, 4000, "prior_draws");
  expect_default(in_class.rhat_warn, fn.rhat_warn, 1.01, "rhat_warn");
  expect_default(in_class.mode_jump_fraction, fn.mode_jump_fraction, 0.0, "mode_jump_fraction");
  expect_default(in_class.kde_fraction, fn.kde_fraction, 1.0, "kde_fraction");
  expect_default<std::uint64_t>(in_class.warmup_kernels, fn.warmup_kernels, 1024, "warmup_kernels");
  expect_default<std::size_t>(in_class.sampling_walkers, fn.sampling_walkers, 8, "sampling_walkers");
}

}  // namespace inference_event_posterior_test
}  // namespace crashfit::inference
