// The two-stage fit (optimizer/fit.h): synthetic events whose answer is known are recovered from
// their own rest poses and impact point, a failing simulation inside the search is penalised and
// counted, the result is deterministic, and the IPTM 2018 test 3 acceptance.
#include "optimizer/fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/support/fit.h"
#include "tests/support/fixed_object.h"
#include "tests/support/iptm.h"
#include "vehicle/crush_profile.h"
#include "tests/support/conversions.h"

namespace crashfit::optimizer {
namespace optimizer_fit_test {

using scenario::FitParameterKind;
using scenario::FitTargetKind;

using crashfit::test::kMph, crashfit::test::kFt, crashfit::test::kIn, crashfit::test::kDeg;
using test::fit_parameter;

scenario::FitTargetSpec full_rest(const std::string& vehicle) {
  scenario::FitTargetSpec t;
  t.kind = FitTargetKind::Rest;
  t.vehicle = vehicle;
  t.tolerance_position_m = 1 * kFt;
  t.tolerance_heading_rad = 5 * kDeg;
  return t;
}

// The event simulated as the file gives it, each vehicle's rest pose added as its documented rest:
// the evidence of a synthetic case whose truth is the file's motion.
void add_simulated_rests(scenario::Scenario& s) {
  const sim::EventResult e = sim::simulate_event(s);
  EXPECT_EQ(e.impact.result.status, sim::ImpactStatus::Ok);
  for (const sim::VehicleRun& v : e.vehicles) {
    EXPECT_EQ(v.trajectory.status, sim::TrajectoryStatus::AtRest) << v.vehicle->id;
    scenario::RestEvidence r;
    r.vehicle = v.vehicle->id;
    r.position_W_m = v.trajectory.rest_position_W_m;
    r.heading_rad = v.trajectory.rest_heading_rad;
    r.source = "synthetic";
    s.evidence.rests.push_back(r);
  }
}

// [impact.motion_1] of the fixed-object tests: at the origin, heading along +X at v.
std::string motion_along_x(double v_mps) {
  char motion[160];
  std::snprintf(motion, sizeof motion, "position = [\"0 m\", \"0 m\"]\nheading = \"0 deg\"\nspeed = \"%.17g m/s\"\nyaw_rate = \"0 deg/s\"\n", v_mps);
  return motion;
}

// A synthetic case: the chevy (vehicle 1) carries a crush profile on `side` whose centroid is the
// impact point; both vehicles' speeds are known. The event is simulated, and its rest poses
// become the evidence.
struct Synthetic {
  scenario::Scenario s;
  double v1_mps = 0.0, v2_mps = 0.0;
};

Synthetic make_case(scenario::Side side, double profile_offset_m, double heading_2_rad, double normal_in_1_rad, const Vec2& r_2P_m,
                    double v1_mph, double v2_mph) {
  Synthetic c;
  c.s = test::iptm_scenario();
  c.v1_mps = v1_mph * kMph;
  c.v2_mps = v2_mph * kMph;
  scenario::Scenario& s = c.s;
  s.evidence.rests.clear();
  scenario::CrushProfileEvidence crush;
  crush.vehicle = "chevy";
  crush.label = "synthetic";
  crush.side = side;
  crush.length_m = 0.6;
  crush.offset_m = profile_offset_m;
  crush.depths_m = {0.10, 0.18, 0.15, 0.08};
  crush.source = "synthetic";
  s.evidence.crush_profiles.push_back(crush);
  const vehicle::CrushGeometry g = vehicle::crush_geometry(crush, s.vehicles[0]);
  auto& imp = *s.impact;
  imp.r_1P_m = g.centroid_B_m;
  imp.r_2P_m = r_2P_m;
  imp.normal_in_1_rad = normal_in_1_rad;
  imp.motion_1->v_W_mps = Vec2(c.v1_mps, 0.0);
  imp.motion_2->heading_rad = heading_2_rad;
  imp.motion_2->v_W_mps = c.v2_mps * Vec2(std::cos(heading_2_rad), std::sin(heading_2_rad));
  imp.heading_2_in_1_rad = heading_2_rad;
  imp.at_rest.reset();

  add_simulated_rests(s);
  return c;
}

// Both speeds and the impact offset free, starting far away; the rest poses of both vehicles and
// the crush centroid as targets.
scenario::FitSpec synthetic_fit(const Synthetic& c) {
  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "chevy", c.v1_mps + 12 * kMph, 0.0, 40 * kMph));
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "buick", c.v2_mps - 15 * kMph, 0.0, 60 * kMph));
  auto off = fit_parameter(FitParameterKind::ImpactOffset, "", 0.25, -0.4, 0.4);
  off.crush = "synthetic";
  f.parameters.push_back(off);
  f.targets.push_back(full_rest("chevy"));
  f.targets.push_back(full_rest("buick"));
  f.targets.push_back(test::impact_point_target("chevy", "synthetic", 2 * kIn));
  f.max_evaluations = 800;
  f.profile = scenario::FitProfileMode::None;
  return f;
}

void expect_recovered(const Synthetic& c, const char* label) {
  const FitProblem p = make_fit_problem(c.s, synthetic_fit(c));
  const FitResult r = run_fit(p, fit_options(synthetic_fit(c)));
  ASSERT_TRUE(r.best.ok) << label;
  // The only failures are boxes where the buick would not catch up with the chevy (rear-end).
  for (const auto& m : r.failure_examples) EXPECT_NE(m.find("not closing"), std::string::npos) << label << ": " << m;
  const double e1 = (r.x_best[0] - c.v1_mps) / kMph, e2 = (r.x_best[1] - c.v2_mps) / kMph;
  EXPECT_NEAR(e1, 0.0, 0.1) << label;
  EXPECT_NEAR(e2, 0.0, 0.1) << label;
  EXPECT_NEAR(r.x_best[2], 0.0, 0.01) << label;
  EXPECT_LT(r.best.objective, 1e-3) << label;
  std::printf("%s: chevy speed error %.2e mph, buick speed error %.2e mph, offset error %.2e m, objective %.2e, %d evaluations (%d failed), %.2f s\n",
              label, e1, e2, r.x_best[2], r.best.objective, r.evaluations, r.failed_evaluations, r.wall_s);
}

// An impact with a fixed object (a small-overlap hit of a rigid pole at 40 mph, the test car of
// tests/support/fixed_object.h with its wheels locked): simulated, its rest pose made the evidence,
// and the speed, the one unknown, fitted from 25 mph within [10, 60] mph against the rest alone.
TEST(Fit, SyntheticPoleImpactRecoversTheSpeed) {
  const double v0 = 40 * kMph;
  scenario::Scenario s = test::object_scenario("model = \"full\"\nfriction = 0.6\n", motion_along_x(v0),
                                               "name = \"pole\"\nkind = \"pole\"\ncenter = [\"2.05 m\", \"0.6 m\"]\ndiameter = \"0.3 m\"\n");
  for (auto& w : *s.vehicles[0].wheels) w.mode = scenario::WheelMode::Locked;
  add_simulated_rests(s);
  ASSERT_EQ(s.evidence.rests.size(), 1u);  // one vehicle: the object is not run
  const scenario::RestEvidence& rest = s.evidence.rests[0];

  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "car", 25 * kMph, 10 * kMph, 60 * kMph));
  f.targets.push_back(full_rest("car"));
  f.max_evaluations = 300;
  f.profile = scenario::FitProfileMode::None;
  const FitResult res = run_fit(make_fit_problem(s, f), fit_options(f));
  ASSERT_TRUE(res.best.ok);
  const double err = (res.x_best[0] - v0) / kMph;
  std::printf("pole impact: speed error %.2e mph, objective %.2e, %d evaluations (%d failed); rest (%.3f, %.3f) m, %.2f deg\n",
              err, res.best.objective, res.evaluations, res.failed_evaluations, rest.position_W_m->x(),
              rest.position_W_m->y(), *rest.heading_rad / kDeg);
  EXPECT_NEAR(err, 0.0, 0.1);  // the requirement for a recovered speed; measured 4.6e-9 mph
  EXPECT_LT(res.best.objective, 1e-3);

  // A vehicle the impact does not have is refused, naming the object.
  scenario::FitSpec g = f;
  g.parameters[0].vehicle = "truck";
  EXPECT_THROW(make_fit_problem(s, g), InputError);
}

// The crush as a target of a fixed-object impact: a small-overlap hit of a rigid barrier whose
// face is where the undeformed outline overlaps it by the crush (0.4 m behind the bumper), the
// impact point at the area centroid of the front crush profile. Speed and impact offset free from
// 25 mph and +0.15 m; targets: the rest and the impact point at the crush centroid.
TEST(Fit, SyntheticBarrierImpactRecoversSpeedAndImpactPoint) {
  const double v0 = 40 * kMph;
  const std::string crush =
      "[[evidence.crush]]\nvehicle = \"car\"\nlabel = \"front\"\nside = \"front\"\nlength = \"0.45 m\"\noffset = \"-0.675 m\"\n"
      "depths = [\"0.4 m\", \"0.38 m\", \"0.3 m\", \"0.15 m\"]\nsource = \"synthetic\"\n";
  scenario::Scenario s = test::object_scenario(
      "model = \"full\"\nfriction = 0.6\ncentroid_1 = { crush = \"front\", point = \"centroid\" }\n", motion_along_x(v0),
      "name = \"barrier\"\nkind = \"polygon\"\npolygon = [[\"1.6 m\", \"-0.45 m\"], [\"3 m\", \"-0.45 m\"], [\"3 m\", \"-3 m\"], [\"1.6 m\", \"-3 m\"]]\n",
      crush);
  for (auto& w : *s.vehicles[0].wheels) w.mode = scenario::WheelMode::Locked;
  add_simulated_rests(s);
  ASSERT_EQ(s.evidence.rests.size(), 1u);

  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "car", 25 * kMph, 10 * kMph, 60 * kMph));
  auto off = fit_parameter(FitParameterKind::ImpactOffset, "", 0.15, -0.2, 0.2);
  off.crush = "front";
  f.parameters.push_back(off);
  f.targets.push_back(full_rest("car"));
  f.targets.push_back(test::impact_point_target("car", "front", 2 * kIn));
  f.max_evaluations = 600;
  f.profile = scenario::FitProfileMode::None;
  const FitResult res = run_fit(make_fit_problem(s, f), fit_options(f));
  ASSERT_TRUE(res.best.ok);
  const double err = (res.x_best[0] - v0) / kMph;
  std::printf("barrier impact: speed error %.2e mph, offset error %.2e m, objective %.2e, %d evaluations (%d failed)\n", err,
              res.x_best[1], res.best.objective, res.evaluations, res.failed_evaluations);
  EXPECT_NEAR(err, 0.0, 0.1);              // as the two-vehicle synthetic cases; measured 4.7e-8 mph
  EXPECT_NEAR(res.x_best[1], 0.0, 0.01);   // m; measured 2.0e-9 m
  EXPECT_LT(res.best.objective, 1e-3);
}

// T-bone: the buick at 27 mph strikes the right side of the chevy, which moves at 8 mph (measured
// errors: see the test log; recovered to below 0.1 mph, the requirement).
TEST(Fit, SyntheticTBoneRecoversTheSpeeds) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  expect_recovered(c, "T-bone");
}

// Oblique front-to-front: the buick heading 150° from the chevy, both moving, the impact on the
// chevy's front right.
TEST(Fit, SyntheticObliqueFrontalRecoversTheSpeeds) {
  const Synthetic c = make_case(scenario::Side::Front, 0.35, 150 * kDeg, 180 * kDeg, Vec2(84.56 * kIn, -0.3), 20.0, 25.0);
  expect_recovered(c, "oblique front-to-front");
}

// Rear-end: the buick at 35 mph runs into the back of the chevy at 12 mph, a little off-centre.
TEST(Fit, SyntheticRearEndRecoversTheSpeeds) {
  const Synthetic c = make_case(scenario::Side::Rear, 0.2, 0.0, 0.0, Vec2(84.56 * kIn, 0.2), 12.0, 35.0);
  expect_recovered(c, "rear-end");
}

// The contact angle ranges over normals that do not close (v_rel·n >= 0 for angles in [0°, 40°]
// with the buick moving along the chevy's −y): those evaluations fail, are penalised and counted,
// and the fit still finishes at an angle that closes.
TEST(Fit, FailingSimulationsArePenalisedAndCounted) {
  auto s = test::iptm_scenario();
  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::ContactAngle, "", -60 * kDeg, -170 * kDeg, 40 * kDeg));
  scenario::FitTargetSpec rest;
  rest.kind = FitTargetKind::Rest;
  rest.vehicle = "chevy";
  rest.tolerance_displacement_m = 1 * kFt;
  rest.tolerance_rotation_rad = 5 * kDeg;
  f.targets.push_back(rest);
  f.max_evaluations = 120;
  f.profile = scenario::FitProfileMode::None;
  const FitProblem p = make_fit_problem(s, f);
  const FitOptions o = fit_options(f);
  const FitResult r = run_fit(p, o);
  EXPECT_GT(r.failed_evaluations, 0);
  ASSERT_FALSE(r.failure_examples.empty());
  EXPECT_NE(r.failure_examples[0].find("not closing"), std::string::npos) << r.failure_examples[0];
  int penalised = 0;
  for (const auto& t : r.trace) {
    if (t.failed) {
      ++penalised;
      EXPECT_EQ(t.objective, o.failure_penalty);
    }
  }
  EXPECT_EQ(penalised, r.failed_evaluations);
  ASSERT_TRUE(r.best.ok);
  EXPECT_LT(r.x_best[0], 0.0);
  EXPECT_LT(r.best.objective, o.failure_penalty);
}

// A CVODE failure inside a fit is an evaluation failure: with impossible tolerances (1e-300,
// CV_TOO_MUCH_ACC) every evaluation fails; each is penalised and counted, CVODE's own message is
// kept, and the fit still finishes and says that nothing succeeded.
TEST(Fit, CvodeFailuresInsideAFitAreCountedAndTheFitFinishes) {
  Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  c.s.trajectory.rtol = 1e-300;
  c.s.trajectory.atol = 1e-300;
  scenario::FitSpec f = synthetic_fit(c);
  f.max_evaluations = 40;
  const FitProblem p = make_fit_problem(c.s, f);
  const FitResult r = run_fit(p, fit_options(f));
  EXPECT_EQ(r.failed_evaluations, r.evaluations);  // measured 40 of 40
  EXPECT_EQ(r.evaluations, 40);
  ASSERT_FALSE(r.failure_examples.empty());
  EXPECT_NE(r.failure_examples[0].find("CV_TOO_MUCH_ACC"), std::string::npos) << r.failure_examples[0];
  EXPECT_FALSE(r.best.ok);
  EXPECT_NE(r.best.failure.find("CV_TOO_MUCH_ACC"), std::string::npos) << r.best.failure;
}

// An NLopt failure is a status, not a crash: a zero initial trust radius is refused by NLopt itself
// (NLOPT_INVALID_ARGS; its C++ wrapper throws std::invalid_argument "zero step size"). The fit still
// finishes, keeps the global stage's best point, and says which stage failed with NLopt's message.
TEST(Fit, NloptFailureIsAStatusWithNloptsMessage) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f = synthetic_fit(c);
  f.max_evaluations = 200;
  const FitProblem p = make_fit_problem(c.s, f);
  FitOptions o = fit_options(f);
  o.local_initial_step = 0.0;
  const FitResult r = run_fit(p, o);
  EXPECT_EQ(r.global_status, "evaluation budget reached");
  EXPECT_NE(r.local_status.find("zero step size"), std::string::npos) << r.local_status;
  EXPECT_NE(r.solver_failure.find("NLopt's local stage"), std::string::npos) << r.solver_failure;
  EXPECT_NE(r.solver_failure.find("zero step size"), std::string::npos) << r.solver_failure;
  ASSERT_TRUE(r.best.ok);
  EXPECT_EQ(r.x_best, r.x_global);
  EXPECT_TRUE(r.profiles.empty());
  // The same options that work give no failure.
  o.local_initial_step = fit_options_defaults().local_initial_step;
  EXPECT_TRUE(run_fit(p, o).solver_failure.empty());
}

// The progress report a terminal shows: the search's evaluations in steps, never beyond the budget,
// then each parameter's profile, ending at n of n; and the answer does not depend on it.
TEST(Fit, ProgressIsReportedAndChangesNothing) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f = synthetic_fit(c);
  f.max_evaluations = 200;
  f.profile = scenario::FitProfileMode::Fixed;
  const FitProblem p = make_fit_problem(c.s, f);
  const FitOptions o = fit_options(f);
  std::vector<std::pair<std::string, int>> calls;
  const FitResult with = run_fit(p, o, [&](const char* stage, int done, int budget) {
    calls.emplace_back(stage, done);
    EXPECT_LE(done, budget) << stage;
  });
  const FitResult without = run_fit(p, o);
  EXPECT_EQ(with.x_best, without.x_best);
  ASSERT_FALSE(calls.empty());
  EXPECT_EQ(calls.front().first, "global");
  EXPECT_EQ(calls.back(), (std::pair<std::string, int>{"profiles", static_cast<int>(p.parameters.size())}));
  int search_calls = 0;
  for (const auto& [stage, done] : calls) search_calls += stage != "profiles";
  EXPECT_EQ(search_calls, with.evaluations / 20);  // one call every 20 evaluations
}

// The same scenario gives the same answer, for the deterministic DIRECT-L and for the stochastic
// CRS2, whose generator is seeded from the scenario's seed.
TEST(Fit, Deterministic) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  for (auto global : {scenario::FitGlobalAlgorithm::DirectL, scenario::FitGlobalAlgorithm::Crs2Lm}) {
    scenario::FitSpec f = synthetic_fit(c);
    f.global = global;
    f.max_evaluations = 200;
    const FitProblem p = make_fit_problem(c.s, f);
    const FitResult a = run_fit(p, fit_options(f));
    const FitResult b = run_fit(p, fit_options(f));
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (std::size_t i = 0; i < a.x_best.size(); ++i) EXPECT_EQ(a.x_best[i], b.x_best[i]);
    EXPECT_EQ(a.best.objective, b.best.objective);
  }
}

// The profiles run in parallel (FitOptions::threads), each parameter's on its own workspace: one
// thread and two give the same profiles bit for bit, re-optimised points and evaluation counts
// included.
TEST(Fit, ProfilesAreTheSameForAnyThreadCount) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f = synthetic_fit(c);
  f.max_evaluations = 200;
  f.profile = scenario::FitProfileMode::Reoptimize;
  const FitProblem p = make_fit_problem(c.s, f);
  FitOptions o = fit_options(f);
  o.threads = 1;
  const FitResult one = run_fit(p, o);
  o.threads = 2;
  const FitResult two = run_fit(p, o);
  ASSERT_GE(one.profiles.size(), 2u);
  ASSERT_EQ(one.profiles.size(), two.profiles.size());
  EXPECT_EQ(one.profile_evaluations, two.profile_evaluations);
  EXPECT_EQ(one.profile_failed_evaluations, two.profile_failed_evaluations);
  for (std::size_t i = 0; i < one.profiles.size(); ++i) {
    const Profile &a = one.profiles[i], &b = two.profiles[i];
    EXPECT_EQ(a.lower, b.lower) << i;
    EXPECT_EQ(a.upper, b.upper) << i;
    EXPECT_EQ(a.evaluations, b.evaluations) << i;
    ASSERT_EQ(a.points.size(), b.points.size()) << i;
    for (std::size_t k = 0; k < a.points.size(); ++k) {
      EXPECT_EQ(a.points[k].value, b.points[k].value) << i << " " << k;
      EXPECT_EQ(a.points[k].objective, b.points[k].objective) << i << " " << k;
    }
  }
}

// The evaluation budget is respected by both stages together, and the trace records every
// evaluation with a best-so-far that never increases.
TEST(Fit, BudgetAndTrace) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f = synthetic_fit(c);
  f.max_evaluations = 150;
  const FitResult r = run_fit(make_fit_problem(c.s, f), fit_options(f));
  EXPECT_LE(r.evaluations, 150);
  EXPECT_EQ(static_cast<int>(r.trace.size()), r.evaluations);
  for (std::size_t i = 1; i < r.trace.size(); ++i) EXPECT_LE(r.trace[i].best, r.trace[i - 1].best);
  EXPECT_EQ(r.trace.back().best, r.best.objective);
}

// A profile of a parameter that alone sets a residual: with the chevy's speed and the buick's in a
// synthetic T-bone, and only the buick's speed free, the profile edges are where the objective has
// risen by 1 (checked by evaluating there).
TEST(Fit, ProfileEdgesAreWhereTheObjectiveRisesByOne) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "buick", 20 * kMph, 10 * kMph, 50 * kMph));
  f.targets.push_back(full_rest("chevy"));
  f.max_evaluations = 200;
  f.profile = scenario::FitProfileMode::Fixed;
  const FitProblem p = make_fit_problem(c.s, f);
  const FitOptions o = fit_options(f);
  const FitResult r = run_fit(p, o);
  ASSERT_EQ(r.profiles.size(), 1u);
  const Profile& pr = r.profiles[0];
  EXPECT_LT(pr.lower, r.x_best[0]);
  EXPECT_GT(pr.upper, r.x_best[0]);
  EXPECT_FALSE(pr.lower_at_bound);
  EXPECT_FALSE(pr.upper_at_bound);
  // Inside at the edges, and the edges bisected to 1/32 of the last step: just beyond them the
  // objective is above best + 1.
  for (double edge : {pr.lower, pr.upper}) {
    EXPECT_LE(evaluate(p, {edge}).objective, r.best.objective + 1.0);
  }
  const double width = 40 * kMph;
  EXPECT_GT(evaluate(p, {pr.lower - width / 64}).objective, r.best.objective + 1.0);
  EXPECT_GT(evaluate(p, {pr.upper + width / 64}).objective, r.best.objective + 1.0);
  std::printf("buick speed %.3f mph, profile [%.3f, %.3f] mph\n", r.x_best[0] / kMph, pr.lower / kMph, pr.upper / kMph);
}

// A parameter the targets do not see (the Buick's rear-left braking, with only the Chevy's rest as
// a target): its profile spans its bounds and its objective is flat, so it is not determined for
// all three reasons; the speed, which alone sets the rest, is determined, with the quadratic rise
// (a quarter of the threshold half-way to each edge: measured 0.25, 0.25).
TEST(Fit, DeterminedFlagsFollowTheProfiles) {
  const Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "buick", 20 * kMph, 10 * kMph, 50 * kMph));
  f.parameters.push_back(fit_parameter(FitParameterKind::Brake, "buick", 0.5, 0.0, 1.0, 2));
  f.targets.push_back(full_rest("chevy"));
  f.max_evaluations = 200;
  f.profile = scenario::FitProfileMode::Fixed;
  const FitProblem p = make_fit_problem(c.s, f);
  const FitResult r = run_fit(p, fit_options(f));
  ASSERT_EQ(r.profiles.size(), 2u);
  const Profile& speed = r.profiles[0];
  EXPECT_TRUE(speed.determined);
  EXPECT_TRUE(speed.reasons.empty());
  EXPECT_NEAR(speed.rise_lower, 0.25, 0.05);
  EXPECT_NEAR(speed.rise_upper, 0.25, 0.05);
  const Profile& brake = r.profiles[1];
  EXPECT_FALSE(brake.determined);
  EXPECT_TRUE(brake.lower_at_bound && brake.upper_at_bound);
  EXPECT_EQ(brake.reasons, (std::vector<Undetermined>{Undetermined::ReachesBound, Undetermined::Wide, Undetermined::Flat}));
  // The scanned points are the profile: sorted by value, each inside the bounds, the best among them.
  for (const Profile& pr : r.profiles) {
    ASSERT_FALSE(pr.points.empty());
    for (std::size_t k = 1; k < pr.points.size(); ++k) EXPECT_LE(pr.points[k - 1].value, pr.points[k].value);
  }
  std::printf("speed rises %.3f, %.3f; brake rises %.2e, %.2e\n", speed.rise_lower, speed.rise_upper, brake.rise_lower,
              brake.rise_upper);
}

// A fit that cannot reach its evidence says so: the Chevy's documented rest moved to 600 ft, which
// no speed in [10, 50] mph reaches, leaves a residual far beyond three tolerances.
TEST(Fit, QualityFlagsAFitThatMissesItsEvidence) {
  Synthetic c = make_case(scenario::Side::Right, -1.5, -90 * kDeg, -90 * kDeg, Vec2(84.56 * kIn, 0.3), 8.0, 27.0);
  scenario::FitSpec f;
  f.parameters.push_back(fit_parameter(FitParameterKind::Speed, "buick", 20 * kMph, 10 * kMph, 50 * kMph));
  f.targets.push_back(full_rest("chevy"));
  f.max_evaluations = 100;
  f.profile = scenario::FitProfileMode::None;
  const FitResult good = run_fit(make_fit_problem(c.s, f), fit_options(f));
  EXPECT_TRUE(good.quality.consistent) << good.quality.reason;
  EXPECT_EQ(good.quality.residuals, 2);  // the rest's position and heading
  c.s.evidence.rests[0].position_W_m = Vec2(600 * kFt, 0.0);
  const FitResult bad = run_fit(make_fit_problem(c.s, f), fit_options(f));
  ASSERT_TRUE(bad.best.ok);
  EXPECT_FALSE(bad.quality.consistent);
  EXPECT_GT(bad.quality.max_abs_residual, 3.0);
  EXPECT_EQ(bad.quality.worst, "chevy.rest.position");
  EXPECT_NE(bad.quality.reason.find("chevy.rest.position"), std::string::npos) << bad.quality.reason;
}

// [fit.variants.NAME] adds its targets to [fit]; an unknown name is an InputError at [fit].
TEST(Fit, VariantsAddTheirTargets) {
  const auto s = test::iptm_scenario();
  const scenario::FitSpec base = fit_configuration(s, "");
  const scenario::FitSpec lab = fit_configuration(s, "laboratory");
  EXPECT_EQ(base.variant, "");
  EXPECT_EQ(lab.variant, "laboratory");
  EXPECT_EQ(lab.parameters.size(), base.parameters.size());
  ASSERT_EQ(lab.targets.size(), base.targets.size() + 1);
  EXPECT_EQ(lab.targets.back().kind, FitTargetKind::Domega);
  EXPECT_NE(lab.description.find("laboratory"), std::string::npos) << lab.description;
  EXPECT_TRUE(cross_check_independence(make_fit_problem(s, base)).independent);
  const CrossCheckIndependence li = cross_check_independence(make_fit_problem(s, lab));
  EXPECT_FALSE(li.independent);
  EXPECT_EQ(li.targets, std::vector<std::string>{"chevy.domega"});
  // An EDR's corrected Δv measures the impact too.
  const CrossCheckIndependence ei = cross_check_independence(make_fit_problem(s, fit_configuration(s, "edr_A")));
  EXPECT_FALSE(ei.independent);
  EXPECT_EQ(ei.targets, std::vector<std::string>{"chevy.edr_A"});
  try {
    (void)fit_configuration(s, "lab");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown fit variant \"lab\": expected one of \"edr_A\", \"edr_B\", \"edr_C\", \"edr_D\", \"edr_all\", \"laboratory\""), std::string::npos) << e.what();
    EXPECT_EQ(e.where().line, s.fit->where.line);
  }
}

// IPTM 2018 test 3 (issue 12's acceptance). Both configurations search the Buick's speed in
// [10, 50] mph (from 20 mph); the Chevy's post-impact wheel states, the real unknown (models.md):
// the braking fraction of the jammed rear-right wheel in [0, 1] and the steer of the free front
// wheels (one angle for both) in ±30°; the road friction in [0.55, 0.9] (not measured); and the
// impact point's offset along the damaged side within Table 3's ±4.6 in. Restitution and the
// Buick's heading stay at Table 3's best estimates.
struct IptmFit {
  FitProblem problem;
  FitResult result;
};

IptmFit iptm_fit(const std::string& variant) {
  const auto s = test::iptm_scenario();
  scenario::FitSpec f = fit_configuration(s, variant);
  // The evaluation budget decides where the fit stops, not the clock: the time budget is a safety
  // stop, and a slow (sanitizer) build must reach the same answer.
  f.time_budget_s = 600.0;
  IptmFit out{make_fit_problem(s, f), {}};
  out.result = run_fit(out.problem, fit_options(f));
  return out;
}

void print_fit(const char* label, const IptmFit& k) {
  const FitResult& r = k.result;
  std::printf("%s: buick %.4f mph, profile [%.4f, %.4f] mph (width %.2f), determined:", label, r.x_best[0] / kMph,
              r.profiles[0].lower / kMph, r.profiles[0].upper / kMph, (r.profiles[0].upper - r.profiles[0].lower) / kMph);
  for (std::size_t i = 0; i < r.profiles.size(); ++i) std::printf(" %s %d", k.problem.parameters[i].name.c_str(), r.profiles[i].determined);
  std::printf("; objective %.2e; %d evaluations, %.2f s; profiles %d evaluations, %.2f s\n", r.best.objective, r.evaluations, r.wall_s,
              r.profile_evaluations, r.profile_wall_s);
}

// What both IPTM acceptances require: the best point simulated, the fit consistent, a profile for
// each of the five parameters, and the speed's profile holding the VBox's 27 mph.
void expect_speed_profile_holds_the_vbox(const FitResult& r) {
  ASSERT_TRUE(r.best.ok);
  EXPECT_TRUE(r.quality.consistent) << r.quality.reason;
  ASSERT_EQ(r.profiles.size(), 5u);
  EXPECT_LT(r.profiles[0].lower / kMph, 27.0);
  EXPECT_GT(r.profiles[0].upper / kMph, 27.0);
}

// The speed's best point and profile edges (mph) at this code's regression values, within `tol_mph`.
void expect_speed_regression(const FitResult& r, double best_mph, double lower_mph, double upper_mph, double tol_mph) {
  EXPECT_NEAR(r.x_best[0] / kMph, best_mph, tol_mph);
  EXPECT_NEAR(r.profiles[0].lower / kMph, lower_mph, tol_mph);
  EXPECT_NEAR(r.profiles[0].upper / kMph, upper_mph, tol_mph);
}

// Every one of the fit's `targets` is met at the best point (each scaled residual within 0.05);
// then the fit is printed.
void expect_targets_met(const IptmFit& k, std::size_t targets, const char* label) {
  const FitResult& r = k.result;
  ASSERT_EQ(r.best.targets.size(), targets);
  for (const auto& t : r.best.targets)
    for (const auto& res : t.residuals) EXPECT_LT(std::abs(res.scaled), 0.05) << res.name;
  print_fit(label, k);
}

// The bundled [fit]: the evidence of a real case (the Chevy's documented rest, 15.3 ft and 135°,
// tolerances 1 ft and 5°; the impact point at the maximum crush, tolerance 4.6 in), no laboratory
// target. The objective is flat along the speed between steep walls: the profile bounds the
// speed, and holds the VBox's 27 mph, but the evidence picks no value inside it; the best point is
// where the search met the flat bottom (near 30 mph, the centre of the bounds and DIRECT's first
// sample), and is reported as not determined.
TEST(Fit, IptmRealCaseAcceptance) {
  const IptmFit k = iptm_fit("");
  const FitResult& r = k.result;
  for (const auto& t : k.problem.targets) {
    EXPECT_NE(t.def.kind, FitTargetKind::Domega) << t.name;
    EXPECT_NE(t.def.kind, FitTargetKind::Dv) << t.name;
  }
  EXPECT_TRUE(cross_check_independence(k.problem).independent);
  // The independent check: the profile holds the VBox's 27 mph.
  ASSERT_NO_FATAL_FAILURE(expect_speed_profile_holds_the_vbox(r));
  const Profile& speed = r.profiles[0];
  // Regression values (this code's own answer), at the tolerance of numerical noise: with CVODE's
  // rtol and atol at 1e-9 and 3e-8 instead of 1e-8 the best point moved by +0.0003 and -0.0033 mph
  // and the profile edges by less than 0.0035 mph. Measured: 30.0022 mph, profile
  // [22.6587, 33.1271] mph (width 10.47 mph, 26 % of the bounds).
  expect_speed_regression(r, 30.0022, 22.6587, 33.1271, 0.01);
  // Not determined: the objective half-way from the best point to either edge is within 1/16 of
  // the best (measured rises 0.0074 and 6.5e-6 against a quadratic's 0.25).
  EXPECT_FALSE(speed.determined);
  EXPECT_EQ(speed.reasons, std::vector<Undetermined>{Undetermined::Flat});
  // The road friction's profile spans its bounds [0.55, 0.9]: not determined.
  const Profile& mu = r.profiles[3];
  EXPECT_EQ(k.problem.parameters[3].name, "road.friction");
  EXPECT_TRUE(mu.lower_at_bound && mu.upper_at_bound);
  EXPECT_FALSE(mu.determined);
  // Every target is met at the best point (measured residuals 0.000, 0.000; 0.000, 0.004).
  expect_targets_met(k, 2u, "IPTM, real case");
#if !defined(__SANITIZE_ADDRESS__)
  // Under 10 s on one core (measured 1.5-2.2 s; the sanitizer build is not timed).
  EXPECT_LT(r.wall_s, 10.0);
#endif
}

// [fit.variants.laboratory]: the same and the rate gyro's peak yaw rate 204.5 deg/s as the
// Chevy's Δω (tolerance 10 deg/s). The gyro pins the moment of the impulse (eq. 67), and with it the
// speed: a quadratic profile, determined. The Δv cross-check is then not independent of the fit.
// The finite-duration impact puts the final yaw rate 1.5 % above the instantaneous Δω
// (tests/sim_finite_impact_test.cpp), about 0.4 mph at this speed: no finer precision is claimed.
TEST(Fit, IptmLaboratoryAcceptance) {
  const IptmFit k = iptm_fit("laboratory");
  const FitResult& r = k.result;
  EXPECT_FALSE(cross_check_independence(k.problem).independent);
  ASSERT_NO_FATAL_FAILURE(expect_speed_profile_holds_the_vbox(r));
  const Profile& speed = r.profiles[0];
  // Regression values at the noise measured as above (2e-5 mph for the point and the edges):
  // 27.1276 mph (+0.13 from the VBox), profile [25.7995, 28.4948] mph (width 2.70 mph).
  expect_speed_regression(r, 27.1276, 25.7995, 28.4948, 0.001);
  EXPECT_TRUE(speed.determined);
  // The profile's rise half-way to each edge is a quadratic's quarter of the threshold (measured
  // 0.237, 0.249).
  EXPECT_NEAR(speed.rise_lower, 0.25, 0.05);
  EXPECT_NEAR(speed.rise_upper, 0.25, 0.05);
  expect_targets_met(k, 3u, "IPTM, laboratory");
}

}  // namespace optimizer_fit_test
}  // namespace crashfit::optimizer

#include "tests/support/defaults.h"

namespace crashfit::optimizer {
namespace optimizer_fit_test {

// Every default of FitOptions is its in-class value and what fit_options_defaults() returns, as
// fit.h documents them.
TEST(Fit, OptionDefaultsAreTheInClassValues) {
  const FitOptions in_class{}, fn = fit_options_defaults();
  using test::expect_default;
  expect_default(in_class.global, fn.global, scenario::FitGlobalAlgorithm::DirectL, "global");
  expect_default(in_class.local, fn.local, scenario::FitLocalAlgorithm::Bobyqa, "local");
  expect_default(in_class.max_evaluations, fn.max_evaluations, 2000, "max_evaluations");
  expect_default(in_class.time_budget_s, fn.time_budget_s, 10.0, "time_budget_s");
  expect_default(in_class.global_share, fn.global_share, 0.5, "global_share");
  expect_default(in_class.multistart, fn.multistart, 16, "multistart");
  expect_default(in_class.local_xtol, fn.local_xtol, 1e-7, "local_xtol");
  expect_default(in_class.local_initial_step, fn.local_initial_step, 0.05, "local_initial_step");
  expect_default(in_class.failure_penalty, fn.failure_penalty, 1e6, "failure_penalty");
  expect_default(in_class.profile, fn.profile, scenario::FitProfileMode::Reoptimize, "profile");
  expect_default(in_class.profile_threshold, fn.profile_threshold, 1.0, "profile_threshold");
  expect_default(in_class.profile_evaluations, fn.profile_evaluations, 60, "profile_evaluations");
  expect_default(in_class.profile_first_step, fn.profile_first_step, 1.0 / 64.0, "profile_first_step");
  expect_default(in_class.profile_bisections, fn.profile_bisections, 5, "profile_bisections");
  expect_default(in_class.undetermined_width, fn.undetermined_width, 0.5, "undetermined_width");
  expect_default(in_class.flat_rise, fn.flat_rise, 1.0 / 16.0, "flat_rise");
  expect_default(in_class.inconsistent_residual, fn.inconsistent_residual, 3.0, "inconsistent_residual");
  expect_default(in_class.inconsistent_probability, fn.inconsistent_probability, 1e-3, "inconsistent_probability");
}

}  // namespace optimizer_fit_test
}  // namespace crashfit::optimizer
