// The impact stage on whole scenarios: the IPTM 2018 test 3 result beside the paper's
// measurements, the placement of vehicle 2 by its centroid, mirror symmetry, the round trip
// through the paper's correction, and the stage's input errors.
#include "sim/impact_stage.h"
#include "tests/support/mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "edr/scenario_correction.h"
#include "vehicle/crush_profile.h"
#include "vehicle/outline.h"
#include "tests/support/defaults.h"
#include "tests/support/fixed_object.h"
#include "tests/support/iptm.h"
#include "tests/support/conversions.h"

namespace crashfit::sim {
namespace sim_impact_stage_test {

using crashfit::test::kMph, crashfit::test::kDeg;
scenario::Scenario iptm() { return test::iptm_scenario(); }

Mat2 rot(double psi) {
  Mat2 r;
  r << std::cos(psi), -std::sin(psi), std::sin(psi), std::cos(psi);
  return r;
}

// IPTM 2018 test 3 at 27 mph, e = 0.15, full impact. The Chevy's simulated Δv and Δω beside the
// measurements (also in docs/validation.md): accelerometer (1.31, −6.14) mph global, EDR A
// corrected (1.62, −6.17) mph (Table 5), rate gyro peak 204.5 deg/s; an independent
// implementation (models.md) gave (1.62, −6.45) mph and 203.5 deg/s.
// Every default of ImpactStageDef is its in-class value and what impact_stage_defaults() returns.
TEST(ImpactStageDefaults, InClassValuesAreTheDocumentedDefaults) {
  using test::expect_default;
  const ImpactStageDef in_class{}, fn = impact_stage_defaults();
  expect_default(in_class.centroid_mismatch_warn_m, fn.centroid_mismatch_warn_m, 0.05, "centroid_mismatch_warn_m");
  expect_default(in_class.point_overlap_warn_m, fn.point_overlap_warn_m, 0.01, "point_overlap_warn_m");
  expect_default(in_class.point_outside_error_m, fn.point_outside_error_m, 0.05, "point_outside_error_m");
  expect_default(in_class.gap_error_m, fn.gap_error_m, 0.1, "gap_error_m");
}

TEST(ImpactStage, IptmTest3) {
  const auto s = iptm();
  const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
  ASSERT_EQ(st.result.status, ImpactStatus::Ok);
  const BodyImpact& chevy = st.result.body_1;
  EXPECT_NEAR(chevy.dv_B_mps.x() / kMph, 1.62, 0.01);    // measured 1.618
  EXPECT_NEAR(chevy.dv_B_mps.y() / kMph, -6.45, 0.01);   // measured −6.452
  EXPECT_NEAR(chevy.dyaw_rate_radps / kDeg, 203.5, 0.5);  // measured 203.54; gyro peak 204.5
  // Within 2 % of the rate gyro's peak (measured 0.47 %). Against the global accelerometer
  // (1.31 ± 0.27, −6.14 ± 0.27 mph, Table 4): each component within the expanded uncertainty
  // (coverage factor k = 2, GUM) of the measurement; measured differences +0.308 and −0.312 mph,
  // 1.14 and 1.16 of its stated uncertainty (the accelerometer integrates the whole pulse, tire
  // forces and the 12.3° of rotation during it; the model is instantaneous).
  EXPECT_LT(std::abs(chevy.dyaw_rate_radps / kDeg - 204.5) / 204.5, 0.02);
  EXPECT_LT(std::abs(chevy.dv_B_mps.x() / kMph - 1.31), 2 * 0.27);
  EXPECT_LT(std::abs(chevy.dv_B_mps.y() / kMph - -6.14), 2 * 0.27);
  EXPECT_FALSE(st.result.sliding);
  ASSERT_TRUE(st.result.critical_ratio);
  EXPECT_NEAR(*st.result.critical_ratio, 0.2508, 0.0005);  // below the 0.6 friction cap
  // The closing speed at P is the Buick's 27 mph: the Chevy was at rest.
  EXPECT_NEAR(-st.result.closing_n_mps / kMph, 27.0, 1e-9);
}

// Without motion_2.position the Buick's CG is placed so that both centroids meet at P.
TEST(ImpactStage, Vehicle2PlacedByItsCentroid) {
  const auto s = iptm();
  const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
  const Vec2 p_from_2 = st.input.state_2.r_W_m + rot(st.input.state_2.heading_rad) * s.impact->r_2P_m;
  EXPECT_LT((p_from_2 - st.input.contact.p_W_m).norm(), 1e-12);
  EXPECT_EQ(st.centroid_mismatch_m, 0.0);
}

// A given position that misses the other centroid is used as given and reported.
TEST(ImpactStage, CentroidMismatchIsReported) {
  auto s = iptm();
  const ImpactStage base = run_impact_stage(s, impact_stage_defaults());
  s.impact->motion_2->position_W_m = base.input.state_2.r_W_m + Vec2(0.2, 0.0);
  const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
  EXPECT_NEAR(st.centroid_mismatch_m, 0.2, 1e-12);
  ASSERT_FALSE(st.warnings.empty());
  EXPECT_NE(st.warnings[0].find("miss each other"), std::string::npos);
}

// Mirroring the scenario left to right mirrors the impact: Δv_y, Δω and PDOF change sign.
TEST(ImpactStage, MirrorSymmetry) {
  const auto s = iptm();
  const ImpactStage a = run_impact_stage(s, impact_stage_defaults());
  const ImpactStage b = run_impact_stage(test::mirrored(s), impact_stage_defaults());
  ASSERT_EQ(b.result.status, ImpactStatus::Ok);
  for (int k = 0; k < 2; ++k) {
    const BodyImpact& x = k == 0 ? a.result.body_1 : a.result.body_2;
    const BodyImpact& y = k == 0 ? b.result.body_1 : b.result.body_2;
    EXPECT_NEAR(x.dv_B_mps.x(), y.dv_B_mps.x(), 1e-12);
    EXPECT_NEAR(x.dv_B_mps.y(), -y.dv_B_mps.y(), 1e-12);
    EXPECT_NEAR(x.dyaw_rate_radps, -y.dyaw_rate_radps, 1e-12);
    EXPECT_NEAR(x.pdof_rad, -y.pdof_rad, 1e-12);
  }
  EXPECT_NEAR(a.result.energy_lost_J, b.result.energy_lost_J, 1e-9);
}

// Round trip with `crashfit correct`: the EDR readings an ideal module would record at EDRs A-D
// (eq. 76 with the simulated Δv and Δω) corrected by the paper's equations give back the
// simulated Δv at the CG, and eq. (101) the simulated closing component along the PDOF (the
// isotropic model, for which eq. 98 holds exactly).
TEST(ImpactStage, RoundTripThroughTheEdrCorrection) {
  auto s = iptm();
  s.impact->model = scenario::ImpactModel::Isotropic;
  const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
  ASSERT_EQ(st.result.status, ImpactStatus::Ok);
  const BodyImpact& chevy = st.result.body_1;
  for (auto& e : s.vehicles[0].edrs) {
    const Vec2 r = e.r_BA_m;
    e.dv_A_B_mps = chevy.dv_B_mps + chevy.dyaw_rate_radps * Vec2(-r.y(), r.x());  // eq. (55)
  }
  const auto c = edr::correct_scenario(s, std::nullopt, edr::correction_defaults());
  const Vec2 v_rel = st.result.v_rel_closing_W_mps;
  for (const auto& e : c.edrs) {
    ASSERT_TRUE(e.result.corrected) << e.edr->id;
    EXPECT_LT((e.result.corrected->dv_1_mps - chevy.dv_B_mps).norm(), 1e-12) << e.edr->id;
    EXPECT_NEAR(e.result.corrected->domega_1_radps, chevy.dyaw_rate_radps, 1e-12) << e.edr->id;
    const Vec2 u = chevy.dv_W_mps.normalized();
    EXPECT_NEAR(e.result.corrected->closing_speed_pdof_mps, std::abs(v_rel.dot(u)), 1e-9) << e.edr->id;
    ASSERT_TRUE(e.closing_speed_mps);
    EXPECT_NEAR(*e.closing_speed_mps, 27.0 * kMph, 1e-9) << e.edr->id;
  }
}

void expect_input_error(const scenario::Scenario& s, const std::string& key, const std::string& part) {
  try {
    run_impact_stage(s, impact_stage_defaults());
    ADD_FAILURE() << "expected an InputError at " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, key) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ImpactStage, MissingInputsAreInputErrors) {
  {
    auto s = iptm();
    s.impact->model.reset();
    expect_input_error(s, "impact.model", "\"full\"");
  }
  {
    auto s = iptm();
    s.impact->friction_cap.reset();
    expect_input_error(s, "impact.friction", "\"none\"");
  }
  {
    auto s = iptm();
    s.impact->motion_2.reset();
    expect_input_error(s, "impact.motion_2", "[impact.motion_2]");
  }
}

// The solver's refusals come back as statuses: no closing speed (the Buick at rest), a normal
// the bodies separate along, a tensile impulse from an impossible impulse ratio.
TEST(ImpactStage, PhysicalRefusalsAreStatuses) {
  {
    auto s = iptm();
    s.impact->motion_2->v_W_mps.setZero();
    EXPECT_EQ(run_impact_stage(s, impact_stage_defaults()).result.status, ImpactStatus::NotClosing);
  }
  {
    auto s = iptm();
    s.impact->normal_in_1_rad = 90 * kDeg;
    EXPECT_EQ(run_impact_stage(s, impact_stage_defaults()).result.status, ImpactStatus::NotClosing);
  }
  {
    auto s = iptm();
    s.impact->model = scenario::ImpactModel::GivenRatio;
    s.impact->impulse_ratio = 20.0;
    s.impact->friction_cap = std::numeric_limits<double>::infinity();
    EXPECT_EQ(run_impact_stage(s, impact_stage_defaults()).result.status, ImpactStatus::TensileImpulse);
  }
}

// Without impact.normal the contact plane comes from the outlines' contact manifold: for the
// T-bone, the Chevy's right side, so the normal impulse on the Chevy points along −Y.
TEST(ImpactStage, NormalFromTheOutlines) {
  auto s = iptm();
  s.impact->normal_in_1_rad.reset();
  const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
  EXPECT_LT((st.input.contact.n_W - Vec2(0.0, -1.0)).norm(), 1e-12);
  EXPECT_NE(st.normal_source.find("outlines"), std::string::npos);
  ASSERT_TRUE(st.point_to_overlap_m);
  EXPECT_LT(*st.point_to_overlap_m, 1e-9);  // the Buick's bumper is at the Chevy's point of maximum crush
  EXPECT_EQ(st.result.status, ImpactStatus::Ok);
}

// The outlines may be given as polygons ([[vehicles]] outline): the Chevy's rectangle written out as
// a polygon gives the same impact to the last bit, and a polygon with a chamfered front still
// gives the Chevy's right side as the contact plane, the point at the overlap.
TEST(ImpactStage, PolygonOutlines) {
  auto s = iptm();
  s.impact->normal_in_1_rad.reset();
  const ImpactStage rect = run_impact_stage(s, impact_stage_defaults());
  s.vehicles[0].outline_B_m = vehicle::rectangle_outline(s.vehicles[0]).vertices_B_m;
  const ImpactStage poly = run_impact_stage(s, impact_stage_defaults());
  EXPECT_EQ(poly.input.contact.n_W, rect.input.contact.n_W);
  EXPECT_EQ(poly.result.body_1.dv_B_mps, rect.result.body_1.dv_B_mps);
  EXPECT_EQ(poly.result.body_1.dyaw_rate_radps, rect.result.body_1.dyaw_rate_radps);

  const auto& r = vehicle::rectangle_outline(s.vehicles[0]).vertices_B_m;  // FL, FR, RR, RL
  const double c = 0.3;  // m of chamfer at each front corner
  s.vehicles[0].outline_B_m = std::vector<Vec2>{r[0] + Vec2(0, c), r[1] - Vec2(0, c), r[1] - Vec2(c, 0), r[2], r[3], r[0] - Vec2(c, 0)};
  const ImpactStage ch = run_impact_stage(s, impact_stage_defaults());
  EXPECT_EQ(ch.result.status, ImpactStatus::Ok);
  EXPECT_LT((ch.input.contact.n_W - Vec2(0.0, -1.0)).norm(), 1e-12);
  ASSERT_TRUE(ch.point_to_overlap_m);
  EXPECT_LT(*ch.point_to_overlap_m, 1e-9);
}

// An impact point off vehicle 1's outline is refused (vehicle::validate_scenario refuses the file's
// centroid; a fit's impact_offset can still move it).
TEST(ImpactStage, PointOffVehicle1IsRefused) {
  auto s = iptm();
  s.impact->r_1P_m = Vec2(-8.2 * 0.3048, 6.0);  // 5.1 m to the Chevy's right
  expect_input_error(s, "impact.centroid_1", "outside chevy's outline");
  // 0.04 m outside is within the 0.05 m of impact_stage_defaults().
  s.impact->r_1P_m = Vec2(-8.2 * 0.3048, 34.0 * 0.0254 + 0.04);
  EXPECT_NO_THROW(run_impact_stage(s, impact_stage_defaults()));
}

// Colliding bodies touch: with vehicle 2 moved away from the pose its centroid gives, the gap
// between the outlines is the shift less the overlap of 16.48 in (the Buick's front bumper at the
// Chevy's maximum crush, 34 − 17.52 in inside its right side). Up to gap_error_m (0.1 m) it is a
// warning, beyond it an InputError; the message gives the gap in the scenario's display units.
TEST(ImpactStage, OutlinesThatDoNotTouchAreRefused) {
  auto s = iptm();
  const ImpactStage base = run_impact_stage(s, impact_stage_defaults());
  const double overlap = (34.0 - 1.46 * 12.0) * 0.0254;
  s.impact->motion_2->position_W_m = base.input.state_2.r_W_m + Vec2(0.0, overlap + 0.05);
  const ImpactStage near = run_impact_stage(s, impact_stage_defaults());
  ASSERT_FALSE(near.point_to_overlap_m);  // apart: no overlap to measure from
  bool warned = false;
  for (const auto& w : near.warnings) warned = warned || w.find("do not touch at the impact pose (gap 0.164 ft)") != std::string::npos;
  EXPECT_TRUE(warned);  // 0.05 m = 0.164 ft
  s.impact->motion_2->position_W_m = base.input.state_2.r_W_m + Vec2(0.0, overlap + 0.3);
  expect_input_error(s, "impact.motion_2", "they are 0.9843 ft apart (at most 3.94 in");
  // Placed by its centroid instead, vehicle 2 touches (the key names centroid_2 then).
  s.impact->motion_2->position_W_m.reset();
  s.impact->r_2P_m.x() += overlap + 0.3;  // its centroid 0.3 m ahead of its front bumper
  expect_input_error(s, "impact.centroid_2", "do not touch");
}

// Without a width the outlines cannot be built: the point goes unchecked (and says so), and the
// normal must then be given.
TEST(ImpactStage, NoOutlinesNeedsANormal) {
  auto s = iptm();
  s.vehicles[0].width_m.reset();
  const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
  EXPECT_FALSE(st.point_to_overlap_m);
  ASSERT_FALSE(st.warnings.empty());
  EXPECT_NE(st.warnings.back().find("width"), std::string::npos);
  s.impact->normal_in_1_rad.reset();
  expect_input_error(s, "impact.normal", "width");
}


// ---------------------------------------------------------------------------------------------
// Impacts with a fixed object ([impact.object]): closed forms. The test car (tests/support/
// fixed_object.h): m = 1500 kg, I = 2500 kg·m², rectangle x ∈ [−2.8, 2.0] m, y ∈ [−0.9, 0.9] m.

void record(const char* name, double measured, double tolerance) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3g (tolerance %.3g)", measured, tolerance);
  ::testing::Test::RecordProperty(name, buf);
  std::printf("  %-52s %s\n", name, buf);
}

std::string motion_text(double vx, double vy, double heading_deg = 0.0, double yaw_rate_dps = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "position = [\"0 m\", \"0 m\"]\nheading = \"%.17g deg\"\nvelocity = [\"%.17g m/s\", \"%.17g m/s\"]\n"
                "yaw_rate = \"%.17g deg/s\"\n",
                heading_deg, vx, vy, yaw_rate_dps);
  return buf;
}

std::string model_keys(const std::string& model, const std::string& friction) {
  std::string k = "model = \"" + model + "\"\n";
  if (model == "ratio") k += "impulse_ratio = 0.0\n";
  if (model != "isotropic") k += "friction = " + friction + "\n";
  // restitution is the fixture's 0.1 unless replaced.
  return k;
}

scenario::Scenario with_restitution(scenario::Scenario s, double e) {
  s.impact->restitution = e;
  return s;
}

// A central impact with a rigid wall (the CG on the line of the normal through the impact point):
// Δv = −(1 + e)·v along the normal (Newton's restitution with an infinite mass) and no rotation,
// for every model; the impact point is the centroid of the outline's overlap with the wall.
TEST(ObjectImpact, CentralWallImpactIsNewtonsResult) {
  double worst_dv = 0, worst_domega = 0, worst_sep = 0;
  for (const std::string model : {"full", "ratio", "isotropic"}) {
    for (const double e : {0.0, 0.1, 0.5, 1.0}) {
      const double v = 15.0;
      const auto s = with_restitution(test::object_scenario(model_keys(model, "0.6"), motion_text(v, 0.0), test::wall_at(1.7)), e);
      const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
      ASSERT_EQ(st.result.status, ImpactStatus::Ok) << model << " e=" << e;
      EXPECT_EQ(st.object, &*s.impact->object);
      EXPECT_EQ(st.input.body_2.type, BodyType::FixedObstacle);
      // The overlap x ∈ [1.7, 2.0], y ∈ [−0.9, 0.9]: centroid (1.85, 0) in B.
      EXPECT_NEAR(st.r_1P_m.x(), 1.85, 1e-12);
      EXPECT_NEAR(st.r_1P_m.y(), 0.0, 1e-12);
      EXPECT_NEAR(*st.object_penetration_m, 0.3, 1e-12);
      const BodyImpact& b = st.result.body_1;
      worst_dv = std::max(worst_dv, (b.dv_B_mps - Vec2(-(1.0 + e) * v, 0.0)).norm() / v);
      worst_domega = std::max(worst_domega, std::abs(b.dyaw_rate_radps));
      worst_sep = std::max(worst_sep, std::abs(st.result.separation_n_mps + e * st.result.closing_n_mps) / v);
      EXPECT_EQ(st.result.body_2.dv_W_mps, Vec2::Zero());
      EXPECT_EQ(st.result.body_2.dyaw_rate_radps, 0.0);
      // All of the loss is the car's: ½·m·v²·(1 − e²).
      EXPECT_NEAR(st.result.energy_lost_J, 0.5 * test::kCarMass_kg * v * v * (1 - e * e), 1e-9 * test::kCarMass_kg * v * v);
      EXPECT_NEAR(b.ees_mps, v * std::sqrt(1 - e * e), 1e-9 * v);
    }
  }
  record("central wall: |dv - (-(1+e)v, 0)| / v", worst_dv, 1e-12);
  record("central wall: |domega| (rad/s)", worst_domega, 1e-12);
  record("central wall: restitution met, / v", worst_sep, 1e-12);
  EXPECT_LT(worst_dv, 1e-12);      // measured 2.7e-16
  EXPECT_LT(worst_domega, 1e-12);  // measured 6.0e-15 (the overlap centroid's y is 0 to rounding)
  EXPECT_LT(worst_sep, 1e-12);     // measured 2.4e-16
}

// An eccentric wall impact (small overlap: the impact point 0.6 m right of the CG on the front
// bumper). (a) The full impact without a friction cap against its closed form: with r the lever arm
// and u = (r_y, −r_x), K = 𝟙/m + u·uᵀ/I and, by Sherman–Morrison, K⁻¹ = m·(𝟙 − u·uᵀ/(I/m + |u|²));
// P = K⁻¹·(−(1 + e)·v_n·n − v_t·t), Δv = P/m, Δω = (r × P)/I. (b) The frictionless impact (ratio 0)
// against P_n = (1 + e)·|v_n|/(1/m + (r × n)²/I). (c) The two-body solution with body 2 a vehicle at
// rest of mass M and inertia M·(2 m)² converges to (a) as M → ∞, its error falling like m1/M.
TEST(ObjectImpact, EccentricWallImpactIsTheTwoBodyLimit) {
  const double v = 17.88, e = 0.1;  // 40 mph
  const std::string centroid = "centroid_1 = [\"2.0 m\", \"0.6 m\"]\n";
  const auto s_full = test::object_scenario(model_keys("full", "\"none\"") + centroid, motion_text(v, 0.0), test::wall_at(1.7));
  const ImpactStage st = run_impact_stage(s_full, impact_stage_defaults());
  ASSERT_EQ(st.result.status, ImpactStatus::Ok);
  const double m = test::kCarMass_kg, I = test::kCarYawInertia_kgm2;
  const Vec2 r(2.0, 0.6), n(-1.0, 0.0), t(-n.y(), n.x()), v_W(v, 0.0);
  EXPECT_NEAR((st.input.contact.n_W - n).norm(), 0.0, 1e-15);
  const Vec2 u(r.y(), -r.x());
  const Mat2 K_inv = m * (Mat2::Identity() - u * u.transpose() / (I / m + u.squaredNorm()));
  const double v_n = v_W.dot(n), v_t = v_W.dot(t);  // the CG does not turn: v_P = v_CG
  const Vec2 P = K_inv * (-(1.0 + e) * v_n * n - v_t * t);
  const double dv_err = (st.result.body_1.dv_W_mps - P / m).norm() / v;
  const double dw_expected = (r.x() * P.y() - r.y() * P.x()) / I;
  const double dw_err = std::abs(st.result.body_1.dyaw_rate_radps - dw_expected) / std::abs(dw_expected);
  record("eccentric wall, full: |dv - closed form| / v", dv_err, 1e-12);
  record("eccentric wall, full: |domega - closed form| / |domega|", dw_err, 1e-12);
  EXPECT_LT(dv_err, 1e-12);  // measured 4.0e-16
  EXPECT_LT(dw_err, 1e-12);  // measured 7.9e-16
  EXPECT_GT(std::abs(dw_expected), 1.0);  // a real rotation: about 1.96 rad/s, clockwise
  EXPECT_NEAR(st.result.separation_t_mps, 0.0, 1e-12 * v);  // full impact: no slip at separation

  // (b) Frictionless: the impulse along n only.
  const auto s_ratio = test::object_scenario(model_keys("ratio", "\"none\"") + centroid, motion_text(v, 0.0), test::wall_at(1.7));
  const ImpactStage sr = run_impact_stage(s_ratio, impact_stage_defaults());
  ASSERT_EQ(sr.result.status, ImpactStatus::Ok);
  const double rxn = r.x() * n.y() - r.y() * n.x();
  const double Pn = (1.0 + e) * std::abs(v_n) / (1.0 / m + rxn * rxn / I);
  const double pn_err = std::abs(sr.result.impulse_n_ns - Pn) / Pn;
  const double w_err = std::abs(sr.result.body_1.dyaw_rate_radps - rxn * Pn / I) / std::abs(rxn * Pn / I);
  record("eccentric wall, ratio 0: |P_n - closed form| / P_n", pn_err, 1e-12);
  record("eccentric wall, ratio 0: |domega - closed form| / |domega|", w_err, 1e-12);
  EXPECT_LT(pn_err, 1e-12);  // measured 0
  EXPECT_LT(w_err, 1e-12);   // measured 0
  EXPECT_NEAR(sr.result.impulse_t_ns, 0.0, 1e-12 * Pn);

  // (c) The two-body limit.
  double previous = 1.0;
  for (const double M : {1e5, 1e7, 1e9}) {
    ImpactInput two = st.input;
    two.body_2 = {BodyType::Vehicle, M, M * 4.0};
    two.state_2 = {st.input.contact.p_W_m + Vec2(1.0, 0.3), 0.0, Vec2::Zero(), 0.0};
    const ImpactResult b = solve_impact(two, st.def);
    ASSERT_EQ(b.status, ImpactStatus::Ok);
    const double err = std::max((b.body_1.dv_W_mps - st.result.body_1.dv_W_mps).norm() / v,
                                std::abs(b.body_1.dyaw_rate_radps - st.result.body_1.dyaw_rate_radps) /
                                    std::abs(st.result.body_1.dyaw_rate_radps));
    // δ = (m1/M)·(1 + |r2|²/k2²) bounds the relative change of K (tests/sim_impulse_test.cpp).
    const double delta = m / M * (1.0 + (1.0 + 0.09) / 4.0);
    char name[80];
    std::snprintf(name, sizeof name, "eccentric wall: two-body M=%.0e, error / delta", M);
    record(name, err / delta, 10.0);
    EXPECT_LT(err, 10.0 * delta);  // measured 0.82-0.83·δ at each M
    EXPECT_LT(err, previous);
    previous = err;
  }
}

// An oblique impact of the car's right side with a wall along X (the car at 30° or 60° to it, the
// impact point at the middle of the right side, r = (0, 0.9 m) parallel to n). There nᵀK·t = 0, so
// the full impact has P_n = −(1 + e)·m·v_n, P_t = −v_t/(1/m + |r|²/I) and the critical ratio
// μ0 = P_t/P_n = v_t/((1 + e)·v_n·(1 + m·|r|²/I)). With a friction cap below |μ0| the impact slides:
// P_t = sign(μ0)·μ·P_n with the same P_n; above it, it sticks (no slip at separation).
TEST(ObjectImpact, ObliqueWallFrictionCapAndCriticalRatio) {
  const double v = 15.0, e = 0.1, m = test::kCarMass_kg, I = test::kCarYawInertia_kgm2, r = 0.9;
  const std::string wall = "name = \"guard wall\"\nkind = \"wall\"\nline = [[\"-10 m\", \"0.85 m\"], [\"10 m\", \"0.85 m\"]]\n";
  const std::string centroid = "centroid_1 = [\"0 m\", \"0.9 m\"]\n";
  double worst = 0;
  for (const double theta_deg : {30.0, 60.0}) {
    const double th = theta_deg * kDeg;
    const Vec2 v_W(v * std::cos(th), v * std::sin(th)), n(0.0, -1.0), t(-n.y(), n.x());
    const double v_n = v_W.dot(n), v_t = v_W.dot(t);
    const double mu0 = v_t / ((1.0 + e) * v_n * (1.0 + m * r * r / I));
    for (const double factor : {0.5, 0.99, 1.01, 2.0}) {
      const double cap = factor * std::abs(mu0);
      const auto s = test::object_scenario(model_keys("full", std::to_string(cap)) + centroid,
                                           motion_text(v_W.x(), v_W.y()), wall);
      const ImpactStage st = run_impact_stage(s, impact_stage_defaults());
      ASSERT_EQ(st.result.status, ImpactStatus::Ok);
      const ImpactResult& res = st.result;
      ASSERT_TRUE(res.critical_ratio);
      worst = std::max(worst, std::abs(*res.critical_ratio - mu0) / std::abs(mu0));
      const double Pn = -(1.0 + e) * m * v_n;
      worst = std::max(worst, std::abs(res.impulse_n_ns - Pn) / Pn);
      // std::to_string rounds the cap to 6 decimals: compare with the cap as the file gives it.
      const double cap_file = *s.impact->friction_cap;
      if (factor < 1.0) {
        EXPECT_TRUE(res.sliding) << theta_deg << " " << factor;
        worst = std::max(worst, std::abs(res.impulse_ratio - std::copysign(cap_file, mu0)) / cap_file);
        EXPECT_GT(std::abs(res.separation_t_mps), 1e-3);  // still slipping at separation
      } else {
        EXPECT_FALSE(res.sliding) << theta_deg << " " << factor;
        worst = std::max(worst, std::abs(res.impulse_ratio - mu0) / std::abs(mu0));
        worst = std::max(worst, std::abs(res.separation_t_mps) / v);
      }
      // Δω = (r × P)/I with r = (0, r): r × P = −r·P_x = −r·P_t (t = +X).
      worst = std::max(worst, std::abs(res.body_1.dyaw_rate_radps - (-r * res.impulse_t_ns / I)) / std::abs(r * res.impulse_t_ns / I));
      EXPECT_GE(res.energy_lost_J, 0.0);
    }
  }
  record("oblique wall: worst rel. error of mu0, P_n, ratio, domega", worst, 1e-12);
  EXPECT_LT(worst, 1e-12);  // measured 1.9e-16
}

// Energy never increases: random impacts of the car with walls and poles at any heading, speed,
// yaw rate and penetration, every model, e and friction. The car's kinetic energy (½·m·v² + ½·I·ω²,
// the object has none) after the impact is never above the energy before, and the drop equals the
// solver's energy_lost_J.
TEST(ObjectImpact, EnergyNeverIncreases) {
  std::mt19937_64 rng(16);
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  scenario::Scenario s = test::object_scenario(model_keys("full", "0.6"), motion_text(10.0, 0.0), test::wall_at(1.7));
  const vehicle::Outline o = vehicle::vehicle_outline(s.vehicles[0]);
  const double m = test::kCarMass_kg, I = test::kCarYawInertia_kgm2;
  double worst_gain = 0, worst_book = 0;
  int ok = 0, total = 0;
  for (int i = 0; i < 3000; ++i) {
    scenario::ImpactSpec& imp = *s.impact;
    const int model = i % 3;
    imp.model = model == 0 ? ImpactModel::FullImpact : model == 1 ? ImpactModel::GivenRatio : ImpactModel::Isotropic;
    imp.impulse_ratio = U(-0.8, 0.8);
    imp.friction_cap = U(0.0, 1.5);
    imp.restitution = U(0.0, 1.0);
    imp.centroid_1_given = false;
    scenario::MotionSpec& mo = *imp.motion_1;
    mo.heading_rad = U(-kDeg * 180, kDeg * 180);
    mo.yaw_rate_radps = U(-2, 2);
    // The object on a random side: a direction d from the CG, the outline's extreme point along d
    // penetrating it by up to 0.4 m; the car moving at up to 30 m/s within ±80° of d (mostly closing).
    const double a = U(-kDeg * 180, kDeg * 180);
    const Vec2 d(std::cos(a), std::sin(a));
    const double course = a + U(-80, 80) * kDeg;
    mo.v_W_mps = U(1, 30) * Vec2(std::cos(course), std::sin(course));
    double reach = -1e9;
    for (const Vec2& p : vehicle::place(o, *mo.position_W_m, mo.heading_rad)) reach = std::max(reach, d.dot(p));
    const double pen = U(0.01, 0.4);
    scenario::FixedObjectSpec& obj = *imp.object;
    if (i % 2 == 0) {
      obj.kind = scenario::FixedObjectKind::Wall;
      const Vec2 c = (reach - pen) * d, along(-d.y(), d.x());
      obj.a_W_m = c - 5.0 * along;
      obj.b_W_m = c + 5.0 * along;
    } else {
      obj.kind = scenario::FixedObjectKind::Pole;
      obj.diameter_m = U(0.1, 0.8);
      obj.center_W_m = (reach - pen + 0.5 * obj.diameter_m) * d + U(-0.3, 0.3) * Vec2(-d.y(), d.x());
    }
    ImpactStage st;
    try {
      st = run_impact_stage(s, impact_stage_defaults());
    } catch (const InputError&) {
      continue;  // a pole beside the outline rather than in it: no contact
    }
    ++total;
    if (st.result.status != ImpactStatus::Ok) continue;
    ++ok;
    const BodyImpact& b = st.result.body_1;
    const double T0 = 0.5 * m * mo.v_W_mps.squaredNorm() + 0.5 * I * mo.yaw_rate_radps * mo.yaw_rate_radps;
    const double T1 = 0.5 * m * b.v_W_post_mps.squaredNorm() + 0.5 * I * b.yaw_rate_post_radps * b.yaw_rate_post_radps;
    worst_gain = std::max(worst_gain, (T1 - T0) / T0);
    worst_book = std::max(worst_book, std::abs((T0 - T1) - st.result.energy_lost_J) / T0);
  }
  std::printf("  object impacts: %d of %d solved (the rest not closing or refused)\n", ok, total);
  record("object impacts: worst (T_after - T_before) / T_before", worst_gain, 1e-12);
  record("object impacts: |T drop - energy_lost| / T_before", worst_book, 1e-12);
  EXPECT_GT(2 * ok, total);         // coverage: most cases are real impacts
  EXPECT_LT(worst_gain, 1e-12);     // measured 0: a gain is refused as EnergyGain
  EXPECT_LT(worst_book, 1e-12);     // measured 1.3e-15
}

// Mirror symmetry: the mirror image of an eccentric, oblique, spinning impact with a wall, a pole
// and a polygon gives the mirror image of the result (Δv's y, Δω and the impact point's y change
// sign; the energy is the same).
TEST(ObjectImpact, MirrorSymmetry) {
  const std::string objects[] = {
      "name = \"wall\"\nkind = \"wall\"\nline = [[\"1.5 m\", \"-10 m\"], [\"2.3 m\", \"10 m\"]]\n",
      "name = \"pole\"\nkind = \"pole\"\ncenter = [\"2.1 m\", \"0.5 m\"]\ndiameter = \"0.3 m\"\n",
      "name = \"pier\"\nkind = \"polygon\"\npolygon = [[\"1.8 m\", \"0.2 m\"], [\"3 m\", \"0.2 m\"], [\"3 m\", \"2 m\"], [\"1.8 m\", \"2 m\"]]\n"};
  double worst = 0;
  for (const std::string& object : objects) {
    for (const std::string model : {"full", "ratio", "isotropic"}) {
      std::string keys = model_keys(model, "0.5");
      if (model == "ratio") keys = "model = \"ratio\"\nimpulse_ratio = 0.2\nfriction = 0.5\n";
      const auto s = test::object_scenario(keys, motion_text(16.0, 3.0, 5.0, 20.0), object);
      const ImpactStage a = run_impact_stage(s, impact_stage_defaults());
      const ImpactStage b = run_impact_stage(test::mirrored(s), impact_stage_defaults());
      ASSERT_EQ(a.result.status, ImpactStatus::Ok) << object << model;
      ASSERT_EQ(b.result.status, ImpactStatus::Ok) << object << model;
      const double dv = a.result.body_1.dv_B_mps.norm();
      worst = std::max(worst, (b.result.body_1.dv_B_mps - Vec2(a.result.body_1.dv_B_mps.x(), -a.result.body_1.dv_B_mps.y())).norm() / dv);
      worst = std::max(worst, std::abs(b.result.body_1.dyaw_rate_radps + a.result.body_1.dyaw_rate_radps) /
                                  (std::abs(a.result.body_1.dyaw_rate_radps) + 1e-300));
      worst = std::max(worst, (b.r_1P_m - Vec2(a.r_1P_m.x(), -a.r_1P_m.y())).norm());
      worst = std::max(worst, std::abs(b.result.energy_lost_J - a.result.energy_lost_J) / a.result.energy_lost_J);
      EXPECT_GT(std::abs(a.result.body_1.dyaw_rate_radps), 0.01);  // not a trivially symmetric case (smallest 0.096 rad/s)
    }
  }
  record("object impacts: mirror, worst rel. difference", worst, 1e-9);
  EXPECT_LT(worst, 1e-9);  // measured 6.1e-14 (Box2D picks the same face of the mirrored polygon)
}

// The object stage's input errors: an outline that does not reach the object, a wall through the CG.
TEST(ObjectImpact, InputErrors) {
  {
    const auto s = test::object_scenario(model_keys("full", "0.6"), motion_text(15.0, 0.0), test::wall_at(2.5));
    expect_input_error(s, "impact.motion_1.position", "does not touch rigid wall");
  }
  {
    const auto s = test::object_scenario(model_keys("full", "0.6"), motion_text(15.0, 0.0),
                                         "name = \"w\"\nkind = \"wall\"\nline = [[\"0 m\", \"-10 m\"], [\"0 m\", \"10 m\"]]\n");
    expect_input_error(s, "impact.object.line", "passes through the CG");
  }
  {
    auto s = test::object_scenario(model_keys("full", "0.6"), motion_text(15.0, 0.0), test::wall_at(1.7));
    s.impact->motion_1.reset();
    expect_input_error(s, "impact.motion_1", "[impact.motion_1]");
  }
  {
    // Moving away from the wall: not closing is a status, as for two vehicles.
    const auto s = test::object_scenario(model_keys("full", "0.6"), motion_text(-5.0, 0.0), test::wall_at(1.7));
    EXPECT_EQ(run_impact_stage(s, impact_stage_defaults()).result.status, ImpactStatus::NotClosing);
  }
}

}  // namespace sim_impact_stage_test
}  // namespace crashfit::sim
