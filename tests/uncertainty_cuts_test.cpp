// The selection cuts from post-impact simulation (uncertainty/cuts.h): accepted samples really
// come to rest within the tolerances of the documented rest; on a synthetic case made from a known
// post-impact state the bounds contain the truth; the cuts narrow the Monte Carlo's closing-speed
// range; the result is bit-identical for 1 and 2 threads; failed simulations are counted; bad
// input is an InputError naming file, line and key; the weighted statistics have their closed
// forms and the likelihood weighting is thread-invariant.
#include "uncertainty/cuts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "sim/event.h"
#include "tests/support/fixed_object.h"
#include "vehicle/crush_profile.h"
#include "vehicle/inertia.h"
#include "tests/support/conversions.h"
#include "tests/support/bundled.h"

namespace crashfit::uncertainty {
namespace uncertainty_cuts_test {

using crashfit::test::kFt, crashfit::test::kMph, crashfit::test::kDeg, crashfit::test::kIptm;

std::string iptm_text() {
  std::ifstream f(kIptm, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("no \"" + from + "\" in the scenario");
  return text.replace(at, from.size(), to);
}

scenario::Scenario parse(const std::string& text) {
  scenario::Scenario s = scenario::parse_scenario(text, "cuts-test.toml");
  vehicle::resolve_impulse_centroids(s);
  return s;
}

scenario::Scenario iptm() { return parse(iptm_text()); }

CutsConfig config(std::uint64_t samples, unsigned threads) {
  CutsConfig c;
  c.samples = samples;
  c.threads = threads;
  return c;
}

std::string fmt(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

TEST(Cuts, AcceptedSamplesComeToRestWithinTheTolerances) {
  const scenario::Scenario s = iptm();
  const CutsPlan plan = make_cuts_plan(s);
  const CutsResult r = run_cuts(plan, config(600, 2));
  ASSERT_GT(r.accepted, 0u);  // measured: 62 of 600
  const double k1_sq = vehicle::yaw_inertia(s.vehicles[0]).value_kgm2 / s.vehicles[0].mass_kg;
  const edr::Vec2 rP = s.impact->r_1P_m;
  int checked = 0;
  for (const CutSample& x : r.sample_results) {
    ASSERT_EQ(x.status, CutSampleStatus::Ok);
    // The sample is consistent with eq. (67): Δω1 = (r_1P × Δv1)/k1².
    const edr::Vec2 dv = x.dv1_mag_mps * edr::Vec2(std::cos(x.dv1_direction_rad), std::sin(x.dv1_direction_rad));
    EXPECT_NEAR(x.domega1_radps, (rP.x() * dv.y() - rP.y() * dv.x()) / k1_sq, 1e-12);
    const bool within = std::abs(x.cg_displacement_m[0] - 15.3 * kFt) <= 3.0 * kFt &&
                        std::abs(x.total_rotation_rad[0] - 135.0 * kDeg) <= 40.0 * kDeg;
    EXPECT_EQ(x.accepted, within);
    if (!x.accepted || checked >= 3) continue;
    // Simulated again here, independently of the plan: the Chevy from rest at the origin (heading
    // 0) with the sample's Δv and Δω stops within 3 ft and 40 deg of 15.3 ft and 135 deg.
    ++checked;
    sim::TrajectoryModel m = sim::trajectory_model_of(s, s.vehicles[0]);
    const sim::TrajectoryResult t =
        sim::simulate_trajectory(m, sim::initial_state(edr::Vec2::Zero(), 0.0, dv, x.domega1_radps));
    ASSERT_EQ(t.status, sim::TrajectoryStatus::AtRest);
    EXPECT_LE(std::abs(t.cg_displacement_m - 15.3 * kFt), 3.0 * kFt);
    EXPECT_LE(std::abs(t.total_rotation_rad - 135.0 * kDeg), 40.0 * kDeg);
    // The plan keeps only the end of the run; the rest pose is the same to the integrator's noise
    // (CVODE's steps do not depend on the output interval, trajectory.cpp).
    EXPECT_NEAR(t.cg_displacement_m, x.cg_displacement_m[0], 1e-9);
  }
  EXPECT_EQ(checked, 3);
  // The bounds are the extremes of the accepted samples, inside the sampled ranges.
  ASSERT_TRUE(r.cut);
  EXPECT_GE(r.cut->dv1_mag_mps.lo, 2.0 * kMph);
  EXPECT_LE(r.cut->dv1_mag_mps.hi, 12.0 * kMph);
  EXPECT_EQ(r.cut->domega2_abs_radps.lo, 0.0);  // the Buick's rest is not documented
  EXPECT_TRUE(std::isinf(r.cut->domega2_abs_radps.hi));
}

// A synthetic case: both vehicles' rests made by simulating a known post-impact state; the
// bounds from the cuts must contain it, and be narrower than the sampled ranges.
TEST(Cuts, BoundsContainTheTruthOfASyntheticCase) {
  const scenario::Scenario base = iptm();
  const double dv_true = 6.5 * kMph, dir_true = -78.0 * kDeg, w2_true = -20.0 * kDeg;
  const edr::Vec2 dv1(dv_true * std::cos(dir_true), dv_true * std::sin(dir_true));
  const CutsPlan p0 = make_cuts_plan(base);
  const double w1_true = (p0.r_1P_m.x() * dv1.y() - p0.r_1P_m.y() * dv1.x()) / p0.k1_sq_m2;  // eq. (67)
  // The truth's rests, simulated with the same models.
  sim::TrajectoryModel m1 = sim::trajectory_model_of(base, base.vehicles[0]);
  sim::TrajectoryModel m2 = sim::trajectory_model_of(base, base.vehicles[1]);
  sim::TrajectoryState y1 = p0.pre[0], y2 = p0.pre[1];
  y1[sim::kStateVX] += dv1.x();  // the Chevy's heading is 0: its frame is the earth frame
  y1[sim::kStateVY] += dv1.y();
  y1[sim::kStateYawRate] += w1_true;
  const edr::Vec2 dv2 = -(p0.m1_kg / p0.m2_kg) * dv1;  // eq. (102)
  y2[sim::kStateVX] += dv2.x();
  y2[sim::kStateVY] += dv2.y();
  y2[sim::kStateYawRate] += w2_true;
  const sim::TrajectoryResult t1 = sim::simulate_trajectory(m1, y1), t2 = sim::simulate_trajectory(m2, y2);
  ASSERT_EQ(t1.status, sim::TrajectoryStatus::AtRest);
  ASSERT_EQ(t2.status, sim::TrajectoryStatus::AtRest);

  std::string text = iptm_text();
  text = replace(text, "cg_displacement = \"15.3 ft\"", "cg_displacement = \"" + fmt(t1.cg_displacement_m) + " m\"");
  text = replace(text, "rotation = \"135 deg\"", "rotation = \"" + fmt(t1.total_rotation_rad) + " rad\"");
  text = replace(text, "# The laboratory accelerometer at the CG",
                 "[[evidence.rest]]\nvehicle = \"buick\"\ncg_displacement = \"" + fmt(t2.cg_displacement_m) +
                     " m\"\nrotation = \"" + fmt(t2.total_rotation_rad) + " rad\"\nsource = \"synthetic\"\n\n" +
                     "# The laboratory accelerometer at the CG");
  text = replace(text, "dv1 = [\"2 mph\", \"12 mph\"]", "dv1 = [\"4 mph\", \"9 mph\"]");
  text = replace(text, "dv1_direction = [\"-120 deg\", \"-40 deg\"]", "dv1_direction = [\"-100 deg\", \"-55 deg\"]");
  text = replace(text, "tolerance_displacement = \"3 ft\"", "tolerance_displacement = \"1.5 ft\"");
  text = replace(text, "tolerance_rotation = \"40 deg\"",
                 "tolerance_rotation = \"15 deg\"\ndomega2 = [\"-60 deg/s\", \"60 deg/s\"]");
  const scenario::Scenario s = parse(text);
  const CutsResult r = run_cuts(s, config(3000, 2));
  EXPECT_TRUE(r.domega2_simulated);
  ASSERT_TRUE(r.cut);
  EXPECT_GT(r.accepted, 20u);  // measured: 83 of 3000
  EXPECT_EQ(r.failed(), 0u);
  const SelectionCut& c = *r.cut;
  EXPECT_LE(c.dv1_mag_mps.lo, dv_true);
  EXPECT_GE(c.dv1_mag_mps.hi, dv_true);
  EXPECT_LE(c.domega1_abs_radps.lo, std::abs(w1_true));
  EXPECT_GE(c.domega1_abs_radps.hi, std::abs(w1_true));
  EXPECT_LE(c.domega2_abs_radps.lo, std::abs(w2_true));
  EXPECT_GE(c.domega2_abs_radps.hi, std::abs(w2_true));
  // Narrower than the sampled 5 mph of |Δv1| and 0-60 deg/s of |Δω2| (measured: |Δv1| in
  // [5.83, 7.78] mph around the true 6.5, |Δω1| in [193.1, 207.7] deg/s, |Δω2| in [0.2, 40.0]
  // deg/s around the true 20).
  EXPECT_LT(c.dv1_mag_mps.hi - c.dv1_mag_mps.lo, 3.0 * kMph);
  EXPECT_LT(c.domega2_abs_radps.hi - c.domega2_abs_radps.lo, 50.0 * kDeg);
}

// An impact with a fixed object: the test car (tests/support/fixed_object.h, wheels locked) hits a
// rigid pole off-centre at 40 mph. Its simulated rest is the evidence; the cuts sample |Δv1| and
// its direction with Δω1 from eq. (67) about the impulse centroid the impact stage takes (the
// overlap's area centroid), simulate the car alone (the object does not move: eq. 102 with
// m2 → ∞) and must keep the impact's own Δv and Δω within their bounds.
TEST(Cuts, FixedObjectBoundsContainTheImpactsDv) {
  const std::string pole = "name = \"pole\"\nkind = \"pole\"\ncenter = [\"2.05 m\", \"0.6 m\"]\ndiameter = \"0.3 m\"\n";
  const std::string motion = "position = [\"0 m\", \"0 m\"]\nheading = \"0 deg\"\nspeed = \"40 mph\"\nyaw_rate = \"0 deg/s\"\n";
  std::string text = test::object_scenario_text("model = \"full\"\nfriction = 0.6\n", motion, pole);
  for (int k = 0; k < 4; ++k) text = replace(text, "= \"free\"", "= \"locked\"");
  const scenario::Scenario truth = parse(text);
  const sim::EventResult e = sim::simulate_event(truth);
  ASSERT_EQ(e.impact.result.status, sim::ImpactStatus::Ok);
  ASSERT_EQ(e.vehicles.size(), 1u);
  ASSERT_EQ(e.vehicles[0].trajectory.status, sim::TrajectoryStatus::AtRest);
  const sim::BodyImpact& b = e.impact.result.body_1;
  const double dv_true = b.dv_B_mps.norm(), w_true = b.dyaw_rate_radps;
  const double dir_true = std::atan2(b.dv_B_mps.y(), b.dv_B_mps.x());
  const sim::TrajectoryResult& tr = e.vehicles[0].trajectory;
  text += "\n[[evidence.rest]]\nvehicle = \"car\"\ncg_displacement = \"" + fmt(tr.cg_displacement_m) + " m\"\nrotation = \"" +
          fmt(tr.total_rotation_rad) + " rad\"\nsource = \"synthetic\"\n\n[uncertainty.cuts]\nsamples = 100\ndv1 = [\"" +
          fmt((dv_true - 3 * kMph)) + " m/s\", \"" + fmt(dv_true + 3 * kMph) + " m/s\"]\ndv1_direction = [\"" +
          fmt(dir_true - 15 * kDeg) + " rad\", \"" + fmt(dir_true + 15 * kDeg) + " rad\"]\n"
          "tolerance_displacement = \"1 ft\"\ntolerance_rotation = \"10 deg\"\n";
  const scenario::Scenario s = parse(text);
  const CutsPlan plan = make_cuts_plan(s);
  // Eq. (67) about the plan's centroid reproduces the impulse model's Δω: the same point.
  const double w67 = (plan.r_1P_m.x() * b.dv_B_mps.y() - plan.r_1P_m.y() * b.dv_B_mps.x()) / plan.k1_sq_m2;
  EXPECT_NEAR(w67, w_true, 1e-9 * std::abs(w_true));  // measured 4.4e-16 relative
  const CutsResult r = run_cuts(s, config(2000, 2));
  EXPECT_FALSE(r.domega2_simulated);
  ASSERT_TRUE(r.cut);
  EXPECT_GT(r.accepted, 10u);  // measured: 209 of 2000
  EXPECT_EQ(r.failed(), 0u);
  // Measured: |Δv1| in [39.25, 44.73] mph around the impact's 42.23 mph, |Δω1| in [82.0, 172.6]
  // deg/s around its 115.3 deg/s.
  EXPECT_LE(r.cut->dv1_mag_mps.lo, dv_true);
  EXPECT_GE(r.cut->dv1_mag_mps.hi, dv_true);
  EXPECT_LE(r.cut->domega1_abs_radps.lo, std::abs(w_true));
  EXPECT_GE(r.cut->domega1_abs_radps.hi, std::abs(w_true));
  // A Δω2 range for an object that does not move is refused.
  EXPECT_THROW(make_cuts_plan(parse(text + "domega2 = [\"-10 deg/s\", \"10 deg/s\"]\n")), InputError);
}

TEST(Cuts, BitIdenticalForOneAndTwoThreads) {
  const scenario::Scenario s = iptm();
  const CutsResult a = run_cuts(s, config(300, 1));
  const CutsResult b = run_cuts(s, config(300, 2));
  EXPECT_EQ(a.threads, 1u);
  EXPECT_EQ(b.threads, 2u);
  EXPECT_EQ(a.sample_results, b.sample_results);
  ASSERT_EQ(a.cut.has_value(), b.cut.has_value());
  if (a.cut) {
    EXPECT_EQ(*a.cut, *b.cut);
  }
  EXPECT_EQ(a.accepted, b.accepted);
}

TEST(Cuts, FailedSimulationsAreCountedNotFatal) {
  const scenario::Scenario s = iptm();
  CutsPlan plan = make_cuts_plan(s);
  // A step budget of 3 CVODE steps: every run stops with CV_TOO_MUCH_WORK.
  plan.model[0].def.max_steps = 3;
  const CutsResult r = run_cuts(plan, config(50, 2));
  EXPECT_EQ(r.sim_failures, 50u);
  EXPECT_EQ(r.accepted, 0u);
  EXPECT_FALSE(r.cut);
  EXPECT_EQ(r.acceptance_fraction(), 0.0);
  // A time limit of 0.1 s: every run is still moving (a spin-out takes seconds).
  plan = make_cuts_plan(s);
  plan.model[0].def.t_max_s = 0.1;
  plan.model[0].def.output_interval_s = 0.1;
  const CutsResult t = run_cuts(plan, config(50, 2));
  EXPECT_EQ(t.not_at_rest, 50u);
  EXPECT_EQ(t.failed(), 50u);
}

// The cuts narrow the Monte Carlo's closing-speed range (the paper's Figure 25 against Figure 22).
TEST(Cuts, NarrowTheClosingSpeedRange) {
  const scenario::Scenario s = iptm();
  const CutsResult cr = run_cuts(s, config(2000, 2));
  ASSERT_TRUE(cr.cut);
  McConfig c;
  c.trials = 20000;
  c.threads = 2;
  c.corridors = {scenario::paper_corridor()};
  const McResult open = run_monte_carlo(s, c);
  c.cut = *cr.cut;
  const McResult cut = run_monte_carlo(s, c);
  for (std::size_t i = 0; i < open.runs.size(); ++i) {
    SCOPED_TRACE(open.runs[i].edr_id);
    const QuantityStats& a = open.runs[i].stats[kClosingSpeed];
    const QuantityStats& b = cut.runs[i].stats[kClosingSpeed];
    EXPECT_GT(cut.runs[i].cut, 0u);
    // The cut trials are a subset of the same trials, so their range cannot be wider; what can
    // fail is that the cut narrows it at all, and from below, where the |Δv1| bound acts (the
    // paper's Figure 25 against Figure 22). Measured (2000 cut samples, 20000 trials, the paper's
    // corridor), max − min in mph without and with the cuts: A 16.31 and 15.16, B 15.48 and 13.20,
    // C 18.72 and 12.78, D 29.79 and 25.90.
    EXPECT_LT(b.max - b.min, a.max - a.min);
    EXPECT_GT(b.min, a.min);
    // The independent check: the narrowed range still holds the true closing speed, the VBox's
    // 27 mph into the stationary Chevy (measured minima 21.4-22.3 mph).
    EXPECT_LT(b.min / kMph, 27.0);
    EXPECT_GT(b.max / kMph, 27.0);
    std::printf("%s: closing speed with the cuts [%.2f, %.2f] mph, without [%.2f, %.2f] mph\n", open.runs[i].edr_id.c_str(),
                b.min / kMph, b.max / kMph, a.min / kMph, a.max / kMph);
  }
}

TEST(Cuts, BadInputNamesFileLineAndKey) {
  const std::string text = iptm_text();
  auto error_of = [](const std::string& t) {
    try {
      make_cuts_plan(parse(t));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Negative samples: the loader refuses it at its line.
  try {
    parse(replace(text, "samples = 10000", "samples = -5"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cuts-test.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("uncertainty.cuts.samples"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-5"), std::string::npos) << e.what();
    EXPECT_GT(e.where().line, 0);
  }
  // Missing evidence: no documented rest of the Chevy.
  std::string no_rest = text;
  const auto from = no_rest.find("[[evidence.rest]]");
  no_rest.erase(from, no_rest.find("# The laboratory accelerometer") - from);
  const std::string e1 = error_of(no_rest);
  EXPECT_NE(e1.find("evidence.rest"), std::string::npos) << e1;
  EXPECT_NE(e1.find("missing evidence"), std::string::npos) << e1;
  // A documented component without its tolerance.
  const std::string e2 = error_of(replace(text, "tolerance_rotation = \"40 deg\"", ""));
  EXPECT_NE(e2.find("uncertainty.cuts.tolerance_rotation"), std::string::npos) << e2;
  // A bare number for a speed range, an empty range.
  try {
    parse(replace(text, "dv1 = [\"2 mph\", \"12 mph\"]", "dv1 = [\"12 mph\", \"2 mph\"]"));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "uncertainty.cuts.dv1");
    EXPECT_GT(e.where().line, 0);
  }
  // domega2 without a documented rest of the Buick.
  const std::string e3 = error_of(replace(text, "tolerance_rotation = \"40 deg\"",
                                          "tolerance_rotation = \"40 deg\"\ndomega2 = [\"-1 deg/s\", \"1 deg/s\"]"));
  EXPECT_NE(e3.find("uncertainty.cuts.domega2"), std::string::npos) << e3;
  // The likelihood weighting reports a closing speed, which needs impact.at_rest.
  McConfig c;
  c.trials = 10;
  c.corridors = {scenario::CorridorSpec{}};
  try {
    run_weighted(parse(replace(text, "at_rest = \"chevy\"", "")), c);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "impact.at_rest");
    EXPECT_GT(e.where().line, 0);
  }
}

TEST(Cuts, WeightedStatisticsHaveTheirClosedForms) {
  // Values 1..4 with weights 1, 0, 3, 0: the distribution is 1 (1/4) and 3 (3/4).
  const auto w = weighted_stats({4.0, 1.0, 3.0, 2.0}, {0.0, 1.0, 3.0, 0.0});
  ASSERT_TRUE(w);
  EXPECT_DOUBLE_EQ(w->mean, 2.5);
  EXPECT_DOUBLE_EQ(w->weight_sum, 4.0);
  EXPECT_DOUBLE_EQ(w->effective_samples, 16.0 / 10.0);
  EXPECT_EQ(w->p2_5, 1.0);
  EXPECT_EQ(w->p50, 3.0);
  EXPECT_EQ(w->p97_5, 3.0);
  EXPECT_EQ(w->min, 1.0);
  EXPECT_EQ(w->max, 3.0);
  EXPECT_FALSE(weighted_stats({1.0, 2.0}, {0.0, 0.0}));
  // Equal weights: the nearest-rank percentiles of 1..40.
  std::vector<double> v, ones;
  for (int i = 40; i >= 1; --i) {
    v.push_back(i);
    ones.push_back(1.0);
  }
  const auto u = weighted_stats(v, ones);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->p2_5, 1.0);
  EXPECT_EQ(u->p50, 20.0);
  EXPECT_EQ(u->p97_5, 39.0);
  EXPECT_DOUBLE_EQ(u->effective_samples, 40.0);
}

// The likelihood weighting: bit-identical for 1 and 2 threads; the weights differ between trials
// (Kish's effective size below the count); EDR C, whose corrected reading falls short of the
// accelerometer (the paper's Table 6: Δv_y 1.07 mph), is pulled up by the documented rest; and with
// the paper's corridor every posterior's 2.5-97.5 % range holds the true closing speed, 27 mph.
TEST(Cuts, LikelihoodWeightingIsThreadInvariantAndMovesTowardsTheTruth) {
  const scenario::Scenario s = iptm();
  McConfig c;
  c.trials = 150;
  c.corridors = {scenario::paper_corridor()};
  c.threads = 1;
  const WeightedResult a = run_weighted(s, c);
  c.threads = 2;
  const WeightedResult b = run_weighted(s, c);
  ASSERT_EQ(a.runs.size(), 4u);
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    SCOPED_TRACE(a.runs[i].edr_id);
    ASSERT_TRUE(a.runs[i].closing_speed_posterior && b.runs[i].closing_speed_posterior);
    const WeightedStats& x = *a.runs[i].closing_speed_posterior;
    const WeightedStats& y = *b.runs[i].closing_speed_posterior;
    EXPECT_EQ(x.mean, y.mean);
    EXPECT_EQ(x.p2_5, y.p2_5);
    EXPECT_EQ(x.p97_5, y.p97_5);
    EXPECT_EQ(x.effective_samples, y.effective_samples);
    const WeightedStats& prior = *a.runs[i].closing_speed_prior;
    // Measured effective sizes 108.9, 88.1, 48.1, 79.0 of 150.
    EXPECT_LT(x.effective_samples, 0.95 * static_cast<double>(x.count));
    // Measured posteriors (mph): A [24.15, 31.96], B [23.98, 32.99], C [22.85, 31.99], D [24.96, 41.29].
    EXPECT_LT(x.p2_5 / kMph, 27.0);
    EXPECT_GT(x.p97_5 / kMph, 27.0);
    if (a.runs[i].edr_id == "C") {
      EXPECT_GT(x.mean, prior.mean);  // measured 27.48 against 23.89 mph
    }
  }
}

}  // namespace uncertainty_cuts_test
}  // namespace crashfit::uncertainty

#include "tests/support/defaults.h"

namespace crashfit::uncertainty {
namespace uncertainty_cuts_test {

// Every default of CutsDef is its in-class value and what cuts_defaults() returns, as cuts.h
// documents them.
TEST(Cuts, DefaultsAreTheInClassValues) {
  const CutsDef in_class{}, fn = cuts_defaults();
  using test::expect_default;
  expect_default<std::uint64_t>(in_class.samples, fn.samples, 10000, "samples");
  expect_default<std::uint64_t>(in_class.chunk_samples, fn.chunk_samples, 16, "chunk_samples");
  expect_default<std::uint64_t>(in_class.weighted_trials, fn.weighted_trials, 2000, "weighted_trials");
}

}  // namespace uncertainty_cuts_test
}  // namespace crashfit::uncertainty
