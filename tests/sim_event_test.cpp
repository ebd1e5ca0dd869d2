// The whole event: impact, then each vehicle's trajectory to rest, on the bundled scenario and on
// variants whose rest positions have closed forms.
#include "sim/event.h"
#include "tests/support/mirror.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vehicle/crush_profile.h"
#include "tests/support/defaults.h"
#include "tests/support/fixed_object.h"
#include "tests/support/iptm.h"
#include "tests/support/conversions.h"

namespace crashfit::sim {
namespace sim_event_test {

using crashfit::test::kFt, crashfit::test::kDeg;
scenario::Scenario iptm() { return test::iptm_scenario(); }

void set_all(scenario::VehicleSpec& v, scenario::WheelMode mode) {
  for (auto& w : *v.wheels) w = scenario::WheelSpec{mode, 0.0, 0.0, 0.0, {}};
}

// With all four of the Chevy's wheels locked, two independent fixed-step implementations stop it
// after 5.1-5.2 ft of CG travel and 85-86° of rotation in about 0.9 s (models.md).
// Every default of EventDef is its in-class value and what event_defaults() returns.
TEST(EventDefaults, InClassValuesAreTheDocumentedDefaults) {
  using test::expect_default;
  const EventDef in_class{}, fn = event_defaults();
  expect_default(in_class.resolve_secondary_contacts, fn.resolve_secondary_contacts, false, "resolve_secondary_contacts");
  expect_default(in_class.max_secondary_contacts, fn.max_secondary_contacts, 5, "max_secondary_contacts");
}

TEST(Event, IptmChevyAllLockedMatchesIndependentImplementations) {
  auto s = iptm();
  set_all(s.vehicles[0], scenario::WheelMode::Locked);
  const EventResult e = simulate_event(s);
  ASSERT_EQ(e.vehicles.size(), 2u);
  const TrajectoryResult& chevy = e.vehicles[0].trajectory;
  EXPECT_EQ(chevy.status, TrajectoryStatus::AtRest);
  EXPECT_NEAR(chevy.cg_displacement_m / kFt, 5.15, 0.1);        // measured 5.15 ft
  EXPECT_NEAR(chevy.total_rotation_rad / kDeg, 85.5, 1.0);      // measured 85.6°
  EXPECT_NEAR(chevy.time_to_rest_s, 0.9, 0.15);                 // measured 0.9 s
}

// The bundled scenario runs to rest for both vehicles. The Chevy's run carries its documented rest
// ([[evidence.rest]], the pointer the reports compare against), the Buick's none (the paper
// documents no rest of it). The rest the run reports is its path's end: the CG displacement is the
// distance from the impact position, the total rotation the unwrapped heading change, and the
// kinetic energy never rises along the path (every tire force opposes its patch's slip). Whether
// the bundled wheel assumption reaches the documented rest is not asserted here: it does not
// (measured 14.10 ft and 99.5° against 15.3 ft and 135°, docs/validation.md), which is why the
// fit frees the wheel states (tests/optimizer_fit_test.cpp, where the fitted event meets it).
TEST(Event, IptmBundledRunsToRest) {
  const auto s = iptm();
  const EventResult e = simulate_event(s);
  ASSERT_EQ(e.vehicles.size(), 2u);
  for (const auto& run : e.vehicles) EXPECT_EQ(run.trajectory.status, TrajectoryStatus::AtRest) << run.vehicle->id;
  EXPECT_EQ(e.vehicles[0].rest_evidence, &s.evidence.rests[0]);
  EXPECT_EQ(e.vehicles[1].rest_evidence, nullptr);
  for (const auto& run : e.vehicles) {
    SCOPED_TRACE(run.vehicle->id);
    const TrajectoryResult& t = run.trajectory;
    const PathSample &first = t.path.front(), &last = t.path.back();
    EXPECT_NEAR(t.cg_displacement_m, (last.r_W_m - first.r_W_m).norm(), 1e-12);
    EXPECT_NEAR(t.total_rotation_rad, last.heading_rad - first.heading_rad, 1e-12);
    EXPECT_GE(t.path_length_m, t.cg_displacement_m);
    const auto ke = [&](const PathSample& q) {
      return 0.5 * run.model.mass_kg * q.v_W_mps.squaredNorm() + 0.5 * run.model.yaw_inertia_kgm2 * q.yaw_rate_radps * q.yaw_rate_radps;
    };
    double rise = 0.0;
    for (std::size_t i = 1; i < t.path.size(); ++i) rise = std::max(rise, ke(t.path[i]) - ke(t.path[i - 1]));
    EXPECT_LE(rise, 1e-7 * ke(first));  // measured 0
  }
  // The post-impact state handed to the trajectory is the impulse model's: the path starts at the
  // impact pose with the post-impact velocity.
  const auto& p0 = e.vehicles[0].trajectory.path.front();
  EXPECT_LT((p0.v_W_mps - e.impact.result.body_1.v_W_post_mps).norm(), 1e-12);
  EXPECT_NEAR(p0.yaw_rate_radps, e.impact.result.body_1.yaw_rate_post_radps, 1e-12);
  std::printf("chevy: %.2f ft, %.1f deg (documented 15.3 ft, 135 deg)\n", e.vehicles[0].trajectory.cg_displacement_m / kFt,
              e.vehicles[0].trajectory.total_rotation_rad / kDeg);
}

// A vehicle that slides straight with locked wheels stops at v²/(2μg) whatever the impact that
// launched it: give the Buick a head-on push along its heading, with no yaw (the centroid on its
// axis), and check its CG travel.
TEST(Event, BuickLockedSlideIsNearlyStraight) {
  auto s = iptm();
  set_all(s.vehicles[1], scenario::WheelMode::Locked);
  const EventResult e = simulate_event(s);
  const auto& buick = e.vehicles[1];
  const double v = e.impact.result.body_2.v_W_post_mps.norm();
  const double w = std::abs(e.impact.result.body_2.yaw_rate_post_radps);
  // The Buick barely yaws (−8 deg/s): its slide is nearly straight, so it stops close to v²/(2μg).
  ASSERT_LT(w, 0.2);
  EXPECT_NEAR(buick.trajectory.path_length_m, v * v / (2 * 0.75 * 9.80665), 0.02 * v * v / (2 * 0.75 * 9.80665));
}

// Mirroring the scenario mirrors both paths.
TEST(Event, MirrorSymmetry) {
  const auto s = iptm();
  const EventResult a = simulate_event(s);
  const EventResult b = simulate_event(test::mirrored(s));
  for (int k = 0; k < 2; ++k) {
    const auto& ta = a.vehicles[static_cast<std::size_t>(k)].trajectory;
    const auto& tb = b.vehicles[static_cast<std::size_t>(k)].trajectory;
    EXPECT_NEAR(ta.rest_position_W_m.x(), tb.rest_position_W_m.x(), 1e-6);
    EXPECT_NEAR(ta.rest_position_W_m.y(), -tb.rest_position_W_m.y(), 1e-6);
    EXPECT_NEAR(ta.total_rotation_rad, -tb.total_rotation_rad, 1e-6);
  }
}

TEST(Event, MissingRoadOrWheelsIsAnInputError) {
  {
    auto s = iptm();
    s.road.reset();
    EXPECT_THROW(simulate_event(s), InputError);
  }
  {
    auto s = iptm();
    s.vehicles[1].wheels.reset();
    try {
      simulate_event(s);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("wheels"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("buick"), std::string::npos) << e.what();
    }
  }
}

// A fixed obstacle in the Chevy's path is reported as a secondary contact, with the time and the
// bodies; the path is not altered by it (the contact is reported, not resolved).
TEST(Event, SecondaryContactWithAnObstacle) {
  auto s = iptm();
  const EventResult free_run = simulate_event(s);
  const Vec2 rest = free_run.vehicles[0].trajectory.rest_position_W_m;
  scenario::ObstacleSpec pole;
  pole.name = "pole";
  pole.polygon_W_m = {rest + Vec2(-0.15, -0.15), rest + Vec2(0.15, -0.15), rest + Vec2(0.15, 0.15), rest + Vec2(-0.15, 0.15)};
  s.road->obstacles.push_back(pole);
  const EventResult e = simulate_event(s);
  ASSERT_TRUE(e.secondary_contact);
  EXPECT_EQ(e.secondary_contact->body_a, "chevy");
  EXPECT_EQ(e.secondary_contact->body_b, "pole");
  EXPECT_GT(e.secondary_contact->t_s, 0.0);
  EXPECT_LE(e.secondary_contact->t_s, free_run.vehicles[0].trajectory.time_to_rest_s + 0.01);
}

// Resolving a secondary contact with a fixed obstacle: a wall across the Chevy's path turns it
// back with a second impulse (the obstacle is immovable, so the Chevy's kinetic energy can only
// drop), and the path carries on from the contact.
TEST(Event, SecondaryContactWithAWallIsResolved) {
  auto s = iptm();
  const EventResult free_run = simulate_event(s);
  const auto& path = free_run.vehicles[0].trajectory.path;
  // A wall 0.5 m beyond where the Chevy's CG is after 0.5 s, across its direction of travel.
  const PathSample at = path[50];
  const Vec2 dir = at.v_W_mps.normalized(), across(-dir.y(), dir.x());
  const Vec2 c = at.r_W_m + dir * 3.0;
  scenario::ObstacleSpec wall;
  wall.name = "wall";
  wall.polygon_W_m = {c - 5.0 * across, c + 5.0 * across, c + 5.0 * across + 0.3 * dir, c - 5.0 * across + 0.3 * dir};
  s.road->obstacles.push_back(wall);
  EventDef def = event_defaults();
  def.resolve_secondary_contacts = true;
  const EventResult e = simulate_event(s, def);
  ASSERT_FALSE(e.resolved_contacts.empty());
  const ResolvedContact& rc = e.resolved_contacts.front();
  EXPECT_EQ(rc.contact.body_a, "chevy");
  EXPECT_EQ(rc.contact.body_b, "wall");
  ASSERT_EQ(rc.impulse.status, ImpactStatus::Ok);
  // The wall does not move, so the impulse can only take kinetic energy out of the Chevy: compare
  // the samples at the contact (before the impulse) and the next one (after it).
  const auto ke = [&](const PathSample& q) {
    return 0.5 * e.vehicles[0].model.mass_kg * q.v_W_mps.squaredNorm() +
           0.5 * e.vehicles[0].model.yaw_inertia_kgm2 * q.yaw_rate_radps * q.yaw_rate_radps;
  };
  const auto k = static_cast<std::size_t>(std::lround(rc.contact.t_s / e.vehicles[0].model.def.output_interval_s));
  EXPECT_GE(rc.impulse.energy_lost_J, 0.0);
  EXPECT_LT(ke(e.vehicles[0].trajectory.path[k + 1]), ke(free_run.vehicles[0].trajectory.path[k]));
  // The Chevy ends up on the near side of the wall, not through it.
  const Vec2 rest = e.vehicles[0].trajectory.rest_position_W_m;
  EXPECT_LT((rest - c).dot(dir), 0.0);
  EXPECT_EQ(e.vehicles[0].trajectory.status, TrajectoryStatus::AtRest);
  // The path is continuous in time through the contact.
  const auto& p = e.vehicles[0].trajectory.path;
  for (std::size_t i = 1; i < p.size(); ++i) ASSERT_GT(p[i].t_s, p[i - 1].t_s);
}

// An impact with a fixed object: one vehicle runs to rest. Its object is an obstacle of the
// secondary contacts once the vehicle has left it: in a central wall impact the car rebounds and
// never returns (no contact, although it starts in the wall); in an oblique impact of its front
// right corner with a wall along X, it yaws to the left and its rear swings into the wall (measured
// at t = 0.31 s), which a second impulse resolves, the car staying on its side of the wall.
TEST(Event, FixedObjectImpactAndItsSecondaryContact) {
  {
    const auto s = test::object_scenario("model = \"full\"\nfriction = 0.6\n",
                                         "position = [\"0 m\", \"0 m\"]\nheading = \"0 deg\"\nspeed = \"15 m/s\"\nyaw_rate = \"0 deg/s\"\n",
                                         test::wall_at(1.7));
    const EventResult e = simulate_event(s);
    ASSERT_EQ(e.impact.result.status, ImpactStatus::Ok);
    ASSERT_EQ(e.vehicles.size(), 1u);
    EXPECT_FALSE(e.secondary_contact);
    // It rebounds along −X at e·v (e = 0.1) and rolls back, never through the wall.
    EXPECT_NEAR(e.vehicles[0].trajectory.path.front().v_W_mps.x(), -1.5, 1e-9);
    EXPECT_LT(e.vehicles[0].trajectory.rest_position_W_m.x(), 0.0);
  }
  auto s = test::object_scenario("model = \"full\"\nfriction = 0.6\n",
                                 "position = [\"0 m\", \"0 m\"]\nheading = \"20 deg\"\nspeed = \"15 m/s\"\nyaw_rate = \"0 deg/s\"\n",
                                 "name = \"guard wall\"\nkind = \"wall\"\nline = [[\"-20 m\", \"1.5 m\"], [\"20 m\", \"1.5 m\"]]\n");
  auto& wheels = *s.vehicles[0].wheels;
  wheels[0].mode = wheels[2].mode = scenario::WheelMode::Locked;
  const EventResult e = simulate_event(s);
  ASSERT_EQ(e.impact.result.status, ImpactStatus::Ok);
  EXPECT_LT(e.impact.result.body_1.dyaw_rate_radps, 0.0);  // the nose pushed away from the wall
  ASSERT_TRUE(e.secondary_contact);
  EXPECT_EQ(e.secondary_contact->body_a, "car");
  EXPECT_EQ(e.secondary_contact->body_b, "guard wall");
  EXPECT_GT(e.secondary_contact->t_s, 0.05);
  EventDef def = event_defaults();
  def.resolve_secondary_contacts = true;
  const EventResult r = simulate_event(s, def);
  ASSERT_FALSE(r.resolved_contacts.empty());
  EXPECT_EQ(r.resolved_contacts.front().impulse.status, ImpactStatus::Ok);
  EXPECT_GE(r.resolved_contacts.front().impulse.energy_lost_J, 0.0);
  EXPECT_EQ(r.vehicles[0].trajectory.status, TrajectoryStatus::AtRest);
  EXPECT_LT(r.vehicles[0].trajectory.rest_position_W_m.y(), 1.5);  // the CG stays on its side
}

}  // namespace sim_event_test
}  // namespace crashfit::sim
