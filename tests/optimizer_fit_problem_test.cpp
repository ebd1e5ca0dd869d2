// The fit as a function of its parameters (optimizer/fit_problem.h): what each parameter sets, the
// residuals' closed forms, and the InputErrors for bad fit input.
#include "optimizer/fit_problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/allocation_counter.h"
#include "tests/support/fit.h"
#include "tests/support/iptm.h"
#include "vehicle/crush_profile.h"
#include "tests/support/conversions.h"

namespace crashfit::optimizer {
namespace optimizer_fit_problem_test {

using scenario::FitParameterKind;
using scenario::FitTargetKind;

using crashfit::test::kMph, crashfit::test::kFt, crashfit::test::kIn, crashfit::test::kDeg;
// The bundled scenario as read (the impulse centroids not yet resolved from the crush profiles).
scenario::Scenario iptm() { return scenario::load_scenario_file(test::kIptm); }

// A free parameter at line 7 of the file.
scenario::FitParameterSpec param(FitParameterKind kind, const std::string& vehicle, double initial, double lower, double upper,
                                int wheel = -1) {
  return test::fit_parameter(kind, vehicle, initial, lower, upper, wheel, {"", 7, "fit.parameters[0]"});
}

scenario::FitTargetSpec partial_rest() {
  scenario::FitTargetSpec t;
  t.kind = FitTargetKind::Rest;
  t.vehicle = "chevy";
  t.tolerance_displacement_m = 1 * kFt;
  t.tolerance_rotation_rad = 5 * kDeg;
  t.where = {"", 20, "fit.targets[0]"};
  return t;
}

scenario::FitSpec speed_fit() {
  scenario::FitSpec f;
  f.where = {"", 3, "fit"};
  f.parameters.push_back(param(FitParameterKind::Speed, "buick", 20 * kMph, 10 * kMph, 50 * kMph));
  f.targets.push_back(partial_rest());
  return f;
}

// The InputError's message and location (file:line:key) for a bad fit.
std::string error_of(const scenario::Scenario& s, const scenario::FitSpec& f) {
  try {
    make_fit_problem(s, f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The Buick's speed and heading, the contact angle, restitution, inter-vehicle and road friction,
// the Chevy's right-rear braking and front steer, and the impact offset.
scenario::FitSpec every_kind_fit() {
  scenario::FitSpec f = speed_fit();
  f.parameters.push_back(param(FitParameterKind::Heading, "buick", -90 * kDeg, -100 * kDeg, -80 * kDeg));
  f.parameters.push_back(param(FitParameterKind::ContactAngle, "", -90 * kDeg, -120 * kDeg, -60 * kDeg));
  f.parameters.push_back(param(FitParameterKind::Restitution, "", 0.15, 0.05, 0.25));
  f.parameters.push_back(param(FitParameterKind::Friction, "", 0.6, 0.02, 1.0));
  f.parameters.push_back(param(FitParameterKind::RoadFriction, "", 0.75, 0.7, 0.8));
  f.parameters.push_back(param(FitParameterKind::Brake, "chevy", 1.0, 0.0, 1.0, 3));
  f.parameters.push_back(param(FitParameterKind::Steer, "chevy", 0.0, -0.5, 0.5, scenario::kFitFrontWheels));
  auto off = param(FitParameterKind::ImpactOffset, "", 0.0, -0.2, 0.2);
  off.crush = "contact damage only";
  f.parameters.push_back(off);
  return f;
}

TEST(FitProblem, EachParameterSetsItsField) {
  const auto s = iptm();
  const FitProblem p = make_fit_problem(s, every_kind_fit());
  const std::vector<double> x = {25 * kMph, -85 * kDeg, -95 * kDeg, 0.2, 0.5, 0.72, 0.4, -0.1, 0.05};
  const scenario::Scenario a = apply_parameters(p, x);
  const auto& m2 = *a.impact->motion_2;
  EXPECT_NEAR(m2.heading_rad, -85 * kDeg, 1e-15);
  // The speed along the new heading: v_W = 25 mph·(cos ψ, sin ψ).
  EXPECT_NEAR(m2.v_W_mps.x(), 25 * kMph * std::cos(-85 * kDeg), 1e-12);
  EXPECT_NEAR(m2.v_W_mps.y(), 25 * kMph * std::sin(-85 * kDeg), 1e-12);
  EXPECT_NEAR(a.impact->heading_2_in_1_rad, -85 * kDeg, 1e-15);  // ψ2 − ψ1, ψ1 = 0
  EXPECT_EQ(*a.impact->normal_in_1_rad, -95 * kDeg);
  EXPECT_EQ(a.impact->restitution, 0.2);
  EXPECT_EQ(*a.impact->friction_cap, 0.5);
  EXPECT_EQ(a.road->friction, 0.72);
  const auto& w = *a.vehicles[0].wheels;
  EXPECT_EQ(w[3].mode, scenario::WheelMode::Braked);
  EXPECT_EQ(w[3].brake_fraction, 0.4);
  EXPECT_EQ(w[0].steer_rad, -0.1);
  EXPECT_EQ(w[1].steer_rad, -0.1);
  EXPECT_EQ(w[2].steer_rad, 0.0);
  // The contact damage is on the right side: the offset moves centroid_1 along x only.
  EXPECT_NEAR(a.impact->r_1P_m.x(), p.base.impact->r_1P_m.x() + 0.05, 1e-15);
  EXPECT_EQ(a.impact->r_1P_m.y(), p.base.impact->r_1P_m.y());
  EXPECT_EQ(p.parameters[6].name, "chevy.rear_right.brake");
  EXPECT_EQ(p.parameters[7].name, "chevy.front.steer");
}

// The evaluation's event model (set_parameters on a copy of problem.model) against the fitted
// scenario (apply_parameters, then the whole validation again): every kind of parameter, on both
// vehicles, at three points, gives the same impact and the same rests bit for bit. The workspace is
// reused across the points, in both orders, so a field left over from the point before would show.
TEST(FitProblem, SetParametersGivesTheEventOfTheFittedScenario) {
  const auto s = iptm();
  scenario::FitSpec f = every_kind_fit();
  f.parameters.push_back(param(FitParameterKind::Steer, "buick", 0.0, -0.5, 0.5, 1));
  f.parameters.push_back(param(FitParameterKind::YawInertia, "chevy", 2500.0, 2000.0, 3500.0));
  f.parameters.push_back(param(FitParameterKind::YawInertia, "buick", 2800.0, 2000.0, 3500.0));
  f.targets.push_back(test::impact_point_target("chevy", "contact damage only", 1 * kIn));
  // A target on the Buick's motion after the impact, so that its trajectory runs too.
  scenario::FitTargetSpec buick_path;
  buick_path.kind = FitTargetKind::Bound;
  buick_path.vehicle = "buick";
  buick_path.quantity = scenario::FitBoundQuantity::PathLength;
  buick_path.upper = 30 * kFt;
  buick_path.tolerance = 1 * kFt;
  f.targets.push_back(buick_path);
  const FitProblem p = make_fit_problem(s, f);
  const std::vector<std::vector<double>> points = {
      {25 * kMph, -85 * kDeg, -95 * kDeg, 0.2, 0.5, 0.72, 0.4, -0.1, 0.05, 0.05, 2400.0, 3000.0},
      {31 * kMph, -93 * kDeg, -88 * kDeg, 0.1, 0.05, 0.78, 0.0, 0.2, -0.04, -0.3, 3100.0, 2200.0},
      initial_values(p)};
  Workspace ws = make_workspace(p);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t n = 0; n < points.size(); ++n) {
      const std::vector<double>& x = points[pass == 0 ? n : points.size() - 1 - n];
      const sim::EventResult ref = sim::simulate_event(apply_parameters(p, x));
      const Evaluation ref_ev = evaluate_targets(p, ref);
      const Evaluation& ev = evaluate(p, x.data(), ws);
      ASSERT_TRUE(ev.ok) << ev.failure;
      EXPECT_EQ(ev.objective, ref_ev.objective);
      EXPECT_EQ(ev.chi_square, ref_ev.chi_square);
      const sim::EventResult& e = ws.event;
      EXPECT_EQ(e.impact.input.state_2.r_W_m, ref.impact.input.state_2.r_W_m);
      EXPECT_EQ(e.impact.input.contact.n_W, ref.impact.input.contact.n_W);
      EXPECT_EQ(e.impact.result.body_1.dv_B_mps, ref.impact.result.body_1.dv_B_mps);
      EXPECT_EQ(e.impact.result.body_2.dyaw_rate_radps, ref.impact.result.body_2.dyaw_rate_radps);
      EXPECT_EQ(e.impact.inertia_2.value_kgm2, ref.impact.inertia_2.value_kgm2);
      EXPECT_EQ(e.impact.result.sliding, ref.impact.result.sliding);
      // The second point's inter-vehicle friction, 0.05, caps the impulse ratio, so a friction not
      // set on the model would show there.
      if (&x == &points[1]) {
        EXPECT_TRUE(e.impact.result.sliding);
      }
      ASSERT_EQ(e.vehicles.size(), 2u);
      for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(e.vehicles[k].trajectory.rest_position_W_m, ref.vehicles[k].trajectory.rest_position_W_m) << k;
        EXPECT_EQ(e.vehicles[k].trajectory.rest_heading_rad, ref.vehicles[k].trajectory.rest_heading_rad) << k;
        EXPECT_EQ(e.vehicles[k].trajectory.steps, ref.vehicles[k].trajectory.steps) << k;
        // Without path targets the evaluation records no path (the fitted scenario's run does).
        EXPECT_TRUE(e.vehicles[k].trajectory.path.empty());
        EXPECT_FALSE(ref.vehicles[k].trajectory.path.empty());
      }
    }
  }
}

// An evaluation runs only the trajectories its targets read: with targets on the Chevy's rest and
// the impact point, the Buick's trajectory is skipped, and the objective is that of the whole event.
TEST(FitProblem, AnEvaluationSkipsTheTrajectoriesNoTargetReads) {
  const auto s = iptm();
  scenario::FitSpec f = speed_fit();
  f.targets.push_back(test::impact_point_target("chevy", "contact damage only", 1 * kIn));
  const FitProblem p = make_fit_problem(s, f);
  Workspace ws = make_workspace(p);
  const double x[] = {27 * kMph};
  const Evaluation& ev = evaluate(p, x, ws);
  ASSERT_TRUE(ev.ok) << ev.failure;
  ASSERT_EQ(ws.event.vehicles.size(), 2u);
  EXPECT_TRUE(ws.event.vehicles[0].simulated);   // the Chevy: its rest is a target
  EXPECT_FALSE(ws.event.vehicles[1].simulated);  // the Buick
  EXPECT_EQ(ws.event.vehicles[1].trajectory.steps, 0);
  const sim::EventResult full = sim::simulate_event(apply_parameters(p, {27 * kMph}));
  EXPECT_GT(full.vehicles[1].trajectory.steps, 0);
  EXPECT_EQ(ev.objective, evaluate_targets(p, full).objective);
}

// One evaluation on a workspace after the first allocates nothing, as a Monte Carlo trial: the
// event model is set, not copied from the scenario, and the event and the residuals are written in
// place.
TEST(FitProblem, AnEvaluationOnAWorkspaceAllocatesNothingAfterTheFirst) {
  auto s = iptm();
  // A friction zone somewhere on the road: each run's copy of the trajectory model holds its polygon.
  s.road->zones.push_back({"wet patch", 0.5, {Vec2(-40, -40), Vec2(-30, -40), Vec2(-30, -30), Vec2(-40, -30)}, {}});
  scenario::FitSpec f = speed_fit();
  f.parameters.push_back(param(FitParameterKind::RoadFriction, "", 0.75, 0.6, 0.9));
  auto off = param(FitParameterKind::ImpactOffset, "", 0.0, -0.1, 0.1);
  off.crush = "contact damage only";
  f.parameters.push_back(off);
  f.targets.push_back(test::impact_point_target("chevy", "contact damage only", 1 * kIn));
  const FitProblem p = make_fit_problem(s, f);
  Workspace ws = make_workspace(p);
  const double x0[] = {27 * kMph, 0.75, 0.0};
  const double x1[] = {29 * kMph, 0.70, 0.03};
  ASSERT_TRUE(evaluate(p, x0, ws).ok);
  const long before = test::allocations();
  const bool ok = evaluate(p, x1, ws).ok;
  const long used = test::allocations() - before;
  ASSERT_TRUE(ok) << ws.evaluation.failure;
  EXPECT_EQ(used, 0);
}

// With the scenario's own values the residuals are those of the simulated event (sim::simulate_event
// on the same scenario, the stage `crashfit simulate` runs): (simulated − documented)/tolerance with
// the documented 15.3 ft and 135° of the file. (The bundled wheel assumption gives 14.10 ft and
// 99.5°: measured, not asserted, docs/validation.md; the trajectory model itself is tested against
// closed forms in tests/sim_trajectory_test.cpp.)
TEST(FitProblem, RestResidualsAreScaledDifferences) {
  const auto s = iptm();
  scenario::FitSpec f = speed_fit();
  f.parameters[0].initial = 27 * kMph;
  const FitProblem p = make_fit_problem(s, f);
  const Evaluation e = evaluate(p, initial_values(p));
  ASSERT_TRUE(e.ok) << e.failure;
  scenario::Scenario direct = s;
  vehicle::resolve_impulse_centroids(direct);
  const sim::EventResult ev = sim::simulate_event(direct);
  const auto& chevy = ev.vehicles[0].trajectory;
  const auto& r = e.targets[0].residuals;
  ASSERT_EQ(r.size(), 2u);
  EXPECT_NEAR(r[0].simulated, chevy.cg_displacement_m, 1e-9 * chevy.cg_displacement_m);
  EXPECT_EQ(r[0].documented, 15.3 * kFt);
  EXPECT_NEAR(r[0].scaled, (r[0].simulated - 15.3 * kFt) / (1 * kFt), 1e-12);
  EXPECT_NEAR(r[1].simulated, chevy.total_rotation_rad, 1e-9 * chevy.total_rotation_rad);
  EXPECT_NEAR(r[1].documented, 135 * kDeg, 1e-15);
  EXPECT_NEAR(r[1].scaled, (r[1].simulated - 135 * kDeg) / (5 * kDeg), 1e-12);
  EXPECT_NEAR(e.objective, r[0].scaled * r[0].scaled + r[1].scaled * r[1].scaled, 1e-12);
}

// The impact point target: with centroid_1 at the maximum crush of the contact damage (Table 3's
// (-8.2 ft, 1.46 ft)), the crush centroid is (6.03 in, 9.5 in) away (models.md: centroid at
// x = -92.37 in, y = 27.0 in; maximum crush at -98.4 in, 17.5 in). The offset that moves the point
// 6.03 in forward zeroes the x residual.
TEST(FitProblem, ImpactPointResidualAgainstTheCrushCentroid) {
  const auto s = iptm();
  scenario::FitSpec f;
  auto off = param(FitParameterKind::ImpactOffset, "", 0.0, -0.3, 0.3);
  off.crush = "contact damage only";
  f.parameters.push_back(off);
  f.targets.push_back(test::impact_point_target("chevy", "contact damage only", 1 * kIn));
  const FitProblem p = make_fit_problem(s, f);
  const Evaluation e0 = evaluate(p, {0.0});
  ASSERT_TRUE(e0.ok) << e0.failure;
  EXPECT_NEAR(e0.targets[0].residuals[0].scaled, -8.2 * 12 - (-92.37), 0.05);  // measured -6.03 in
  EXPECT_NEAR(e0.targets[0].residuals[1].scaled, 1.46 * 12 - 27.0, 0.05);      // measured -9.5 in
  const double dx = p.targets[0].crush_point_B_m.x() - p.base.impact->r_1P_m.x();
  const Evaluation e1 = evaluate(p, {dx});
  EXPECT_NEAR(e1.targets[0].residuals[0].scaled, 0.0, 1e-9);
}

// A bound target is zero inside its limits and the distance outside them over the tolerance.
TEST(FitProblem, BoundTarget) {
  const auto s = iptm();
  scenario::FitSpec f = speed_fit();
  f.targets.clear();
  scenario::FitTargetSpec b;
  b.kind = FitTargetKind::Bound;
  b.vehicle = "buick";
  b.quantity = scenario::FitBoundQuantity::ImpactSpeed;
  b.lower = 22 * kMph;
  b.upper = 30 * kMph;
  b.tolerance = 1 * kMph;
  f.targets.push_back(b);
  const FitProblem p = make_fit_problem(s, f);
  EXPECT_NEAR(evaluate(p, {25 * kMph}).objective, 0.0, 1e-12);
  EXPECT_NEAR(evaluate(p, {32 * kMph}).targets[0].residuals[0].scaled, 2.0, 1e-9);
  EXPECT_NEAR(evaluate(p, {19 * kMph}).targets[0].residuals[0].scaled, -3.0, 1e-9);
}

// A failing simulation is an evaluation that is not ok, with the reason; never an exception.
TEST(FitProblem, FailingSimulationIsNotOkAndDoesNotThrow) {
  const auto s = iptm();
  scenario::FitSpec f = speed_fit();
  f.parameters.push_back(param(FitParameterKind::ContactAngle, "", -90 * kDeg, -180 * kDeg, 180 * kDeg));
  const FitProblem p = make_fit_problem(s, f);
  // A normal along the chevy's +y: the buick moving towards −y separates at P (v_rel·n > 0).
  const Evaluation e = evaluate(p, {27 * kMph, 90 * kDeg});
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.failure.find("not closing"), std::string::npos) << e.failure;
}

TEST(FitProblem, BadInputIsAnInputErrorNamingTheEntry) {
  auto s = iptm();
  {
    scenario::FitSpec f = speed_fit();
    f.parameters.clear();
    const std::string m = error_of(s, f);
    EXPECT_NE(m.find("fit"), std::string::npos) << m;
    EXPECT_NE(m.find("no free parameters"), std::string::npos) << m;
    EXPECT_NE(m.find(":3:"), std::string::npos) << m;
  }
  {
    scenario::FitSpec f = speed_fit();
    f.parameters[0].initial = 60 * kMph;
    const std::string m = error_of(s, f);
    EXPECT_NE(m.find("fit.parameters[0].initial"), std::string::npos) << m;
    EXPECT_NE(m.find("outside its bounds"), std::string::npos) << m;
    EXPECT_NE(m.find(":7:"), std::string::npos) << m;
  }
  {
    scenario::FitSpec f = speed_fit();
    f.parameters[0].lower = 50 * kMph;
    f.parameters[0].upper = 10 * kMph;
    EXPECT_NE(error_of(s, f).find("lower < upper"), std::string::npos);
  }
  {
    scenario::FitSpec f = speed_fit();
    f.targets[0].tolerance_rotation_rad.reset();
    const std::string m = error_of(s, f);
    EXPECT_NE(m.find("fit.targets[0].tolerance_rotation"), std::string::npos) << m;
    EXPECT_NE(m.find("missing tolerance"), std::string::npos) << m;
  }
  {
    scenario::FitSpec f = speed_fit();
    f.targets[0].tolerance_displacement_m = -1.0;
    EXPECT_NE(error_of(s, f).find("> 0"), std::string::npos);
  }
  {
    scenario::FitSpec f = speed_fit();
    f.parameters[0].vehicle = "buik";
    const std::string m = error_of(s, f);
    EXPECT_NE(m.find("unknown vehicle \"buik\""), std::string::npos) << m;
    EXPECT_NE(m.find("fit.parameters[0].vehicle"), std::string::npos) << m;
  }
  {
    scenario::FitSpec f = speed_fit();
    f.parameters.push_back(param(FitParameterKind::Brake, "chevy", 0.5, 0.0, 1.0, 7));
    EXPECT_NE(error_of(s, f).find("wheel"), std::string::npos);
  }
  {
    scenario::FitSpec f = speed_fit();
    f.targets.push_back(test::impact_point_target("chevy", "contact damage", 0.05));
    const std::string m = error_of(s, f);
    EXPECT_NE(m.find("unknown crush profile \"contact damage\""), std::string::npos) << m;
  }
  {
    scenario::FitSpec f = speed_fit();
    f.parameters.push_back(param(FitParameterKind::Speed, "buick", 20 * kMph, 10 * kMph, 50 * kMph));
    EXPECT_NE(error_of(s, f).find("listed twice"), std::string::npos);
  }
  {
    scenario::FitSpec f = speed_fit();
    f.targets[0].vehicle = "buick";  // no documented rest
    EXPECT_NE(error_of(s, f).find("no [[evidence.rest]]"), std::string::npos);
  }
  {
    scenario::FitSpec f = speed_fit();
    f.parameters.push_back(param(FitParameterKind::ImpactOffset, "", 0.0, -0.1, 0.1));  // no crush named
    f.parameters.back().crush = "";
    EXPECT_NE(error_of(s, f).find("crush"), std::string::npos);
  }
}

}  // namespace optimizer_fit_problem_test
}  // namespace crashfit::optimizer
