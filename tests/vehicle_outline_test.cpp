// Vehicle outlines (vehicle/outline.h): the rectangle from a vehicle's dimensions (the IPTM 2018
// test 3 Chevy), the validation of a given polygon, and the placement in the earth frame. Every
// tolerance has the measured value beside it.
#include "vehicle/outline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "tests/support/conversions.h"

namespace crashfit::vehicle {
namespace vehicle_outline_test {

using crashfit::test::kIn, crashfit::test::kPi;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const std::vector<Vec2>& v) {
  double a2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) a2 += cross(v[i], v[(i + 1) % v.size()]);
  return a2 / 2;
}

scenario::VehicleSpec chevy() {
  scenario::VehicleSpec v;
  v.id = "chevy";
  v.length_m = 190 * kIn;                        // Appendix 2: OL1
  v.wheelbase_m = 107 * kIn;                     // Appendix 2: WB1
  v.width_m = 68.0 * kIn;                        // scenarios/iptm-2018-test3.toml
  v.front_bumper_to_cg_m = (38.0 + 38.76) * kIn;  // front overhang + CG behind the front axle
  v.where = InputLocation{"test.toml", 31, "vehicles[0]"};
  return v;
}

// Front bumper at x = FBtoCG = 76.76 in, rear at 76.76 − 190 = −113.24 in, sides at ±34 in, in the
// documented winding: front-left, front-right, rear-right, rear-left.
TEST(RectangleOutline, IptmChevy) {
  const Outline o = rectangle_outline(chevy());
  ASSERT_EQ(o.vertices_B_m.size(), 4u);
  const Vec2 expected[] = {{76.76 * kIn, -34 * kIn}, {76.76 * kIn, 34 * kIn}, {-113.24 * kIn, 34 * kIn},
                           {-113.24 * kIn, -34 * kIn}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR((o.vertices_B_m[static_cast<std::size_t>(i)] - expected[i]).norm(), 0.0, 1e-12);  // measured 0 to 4.4e-16 m
  }
  // Area L·W, positive in the winding of the Outline; centroid at (FBtoCG − L/2, 0) = (−18.24 in, 0).
  EXPECT_NEAR(signed_area(o.vertices_B_m), 190 * 68 * kIn * kIn, 1e-12);  // measured 1.8e-15 m²
  EXPECT_TRUE(is_valid_outline(o));
}

// The bundled scenario: the Chevy's front bumper is 38 in + a ahead of the CG, a = 107·1026/2832 in
// from the axle weights (38.763 in); the Buick's FBtoCG is given, 84.56 in.
TEST(RectangleOutline, FromTheBundledScenario) {
  const auto s = scenario::load_scenario_file(CRASHFIT_SOURCE_DIR "/scenarios/iptm-2018-test3.toml");
  const Outline chevy = rectangle_outline(*scenario::find_vehicle(s, "chevy"));
  const Outline buick = rectangle_outline(*scenario::find_vehicle(s, "buick"));
  const double a_in = 107.0 * 1026.0 / 2832.0;
  EXPECT_NEAR(chevy.vertices_B_m[0].x() / kIn, 38.0 + a_in, 1e-9);          // measured 0
  EXPECT_NEAR(chevy.vertices_B_m[2].x() / kIn, 38.0 + a_in - 190.0, 1e-9);  // measured 0
  EXPECT_NEAR(chevy.vertices_B_m[1].y() / kIn, 34.0, 1e-9);                 // measured 0
  EXPECT_NEAR(buick.vertices_B_m[0].x() / kIn, 84.56, 1e-9);                // measured 0
  EXPECT_NEAR(buick.vertices_B_m[2].x() / kIn, 84.56 - 200.0, 1e-9);        // measured 1.4e-14 in
  EXPECT_NEAR(buick.vertices_B_m[1].y() / kIn, 73.5 / 2, 1e-9);             // measured 0
}

TEST(RectangleOutline, MissingWidthNamesTheKeyAndTheVehicle) {
  scenario::VehicleSpec v = chevy();
  v.width_m.reset();
  try {
    rectangle_outline(v);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 31);
    EXPECT_EQ(e.where().key, "vehicles[0]");
    const std::string what = e.what();
    EXPECT_NE(what.find("test.toml:31: vehicles[0]: "), std::string::npos) << what;
    EXPECT_NE(what.find("\"chevy\""), std::string::npos) << what;
    EXPECT_NE(what.find("`width`"), std::string::npos) << what;
  }
}

TEST(RectangleOutline, MissingFrontBumperNamesBothKeys) {
  scenario::VehicleSpec v = chevy();
  v.front_bumper_to_cg_m.reset();
  try {
    rectangle_outline(v);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("\"chevy\""), std::string::npos) << what;
    EXPECT_NE(what.find("`front_overhang`"), std::string::npos) << what;
    EXPECT_NE(what.find("`front_bumper_to_cg`"), std::string::npos) << what;
  }
}

TEST(RectangleOutline, RefusesABodyThatDoesNotSurroundTheCg) {
  for (const auto change : {+[](scenario::VehicleSpec& v) { v.width_m = 0.0; },
                            +[](scenario::VehicleSpec& v) { v.width_m = std::nan(""); },
                            +[](scenario::VehicleSpec& v) { v.length_m = 0.0; },
                            +[](scenario::VehicleSpec& v) { v.front_bumper_to_cg_m = v.length_m; },
                            +[](scenario::VehicleSpec& v) { v.front_bumper_to_cg_m = -0.1; }}) {
    scenario::VehicleSpec v = chevy();
    change(v);
    EXPECT_THROW(rectangle_outline(v), InputError);
  }
}

const InputLocation kWhere{"outline.toml", 7, "vehicles[1].outline"};

// The message of the InputError polygon_outline throws, or "" when it accepts the polygon.
std::string refusal(const std::vector<Vec2>& v) {
  try {
    polygon_outline(v, kWhere);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, kWhere.key);
    return e.what();
  }
  return "";
}

TEST(PolygonOutline, AcceptsAConvexPolygonInEitherWinding) {
  // An asymmetric pentagon: a body with a chamfered front-right corner.
  const std::vector<Vec2> pentagon = {{2.0, -0.9}, {2.0, 0.5}, {1.6, 0.9}, {-2.5, 0.9}, {-2.5, -0.9}};
  const Outline o = polygon_outline(pentagon, kWhere);
  EXPECT_EQ(o.vertices_B_m, pentagon);
  EXPECT_TRUE(is_valid_outline(o));
  // The same polygon listed the other way round is stored in the Outline winding.
  const std::vector<Vec2> reversed(pentagon.rbegin(), pentagon.rend());
  EXPECT_FALSE(is_valid_outline(Outline{reversed}));
  const Outline r = polygon_outline(reversed, kWhere);
  EXPECT_TRUE(is_valid_outline(r));
  EXPECT_GT(signed_area(r.vertices_B_m), 0.0);
  EXPECT_NEAR(signed_area(r.vertices_B_m), signed_area(pentagon), 1e-15);  // measured 0
  // Box2D's limit, 8 vertices: a regular octagon passes.
  std::vector<Vec2> octagon;
  for (int k = 0; k < 8; ++k) octagon.emplace_back(std::cos(k * kPi / 4), std::sin(k * kPi / 4));
  EXPECT_EQ(refusal(octagon), "");
}

TEST(PolygonOutline, RefusesInvalidPolygonsWithAReason) {
  const auto has = [](const std::string& what, const std::string& part) {
    return what.find(part) != std::string::npos && what.find("outline.toml:7: vehicles[1].outline: ") == 0;
  };
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 0}}), "3 to 8 vertices")) << refusal({{0, 0}, {1, 0}});
  std::vector<Vec2> nonagon;
  for (int k = 0; k < 9; ++k) nonagon.emplace_back(std::cos(k * 2 * kPi / 9), std::sin(k * 2 * kPi / 9));
  EXPECT_TRUE(has(refusal(nonagon), "got 9"));
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 0}, {1, std::nan("")}}), "vertex 3"));
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 0}, {1, 0}, {0, 1}}), "vertices 2 and 3"));
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 0}, {1, 0.0005}, {0, 1}}), "0.5 mm apart"));
  // A vertex in the middle of a side.
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 0}, {2, 0}, {2, 1}}), "vertex 2 (counting from 1) lies on the line"));
  // An arrowhead (a reflex corner), a bow tie and a pentagram.
  EXPECT_TRUE(has(refusal({{0, 0}, {2, 1}, {0, 2}, {0.5, 1}}), "not convex"));
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), "not convex"));
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) star.emplace_back(std::cos(k * 4 * kPi / 5), std::sin(k * 4 * kPi / 5));
  EXPECT_TRUE(has(refusal(star), "crosses itself")) << refusal(star);
  // Three points on a line: zero area.
  EXPECT_TRUE(has(refusal({{0, 0}, {1, 1}, {2, 2}}), "no area"));
}

// Heading +90°: B's x axis (forward) onto W's +Y, B's y axis (right) onto W's −X (CONVENTIONS.md:
// ψ from X towards Y).
// A given outline replaces the rectangle: the same vertices (in the documented winding, whichever
// the file used), at the key's location for any error; without one the rectangle is used.
TEST(VehicleOutline, AGivenPolygonReplacesTheRectangle) {
  scenario::VehicleSpec v = chevy();
  EXPECT_EQ(vehicle_outline(v).vertices_B_m, rectangle_outline(v).vertices_B_m);
  // A body with chamfered front corners, listed clockwise seen from above (the other winding).
  const std::vector<Vec2> chamfered = {Vec2(2.0, -0.6), Vec2(1.7, -0.85), Vec2(-2.8, -0.85), Vec2(-2.8, 0.85),
                                       Vec2(1.7, 0.85), Vec2(2.0, 0.6)};
  v.outline_B_m = chamfered;
  v.outline_where = InputLocation{"test.toml", 40, "vehicles[0].outline"};
  const Outline o = vehicle_outline(v);
  ASSERT_EQ(o.vertices_B_m.size(), 6u);
  EXPECT_GT(signed_area(o.vertices_B_m), 0.0);  // the documented winding
  EXPECT_NEAR(signed_area(o.vertices_B_m), 4.8 * 1.7 - 2 * (0.3 * 0.25 / 2), 1e-12);  // 8.085 m²
  for (const Vec2& p : chamfered) {
    EXPECT_NE(std::find(o.vertices_B_m.begin(), o.vertices_B_m.end(), p), o.vertices_B_m.end());
  }
}

TEST(VehicleOutline, APolygonThatDoesNotHoldTheCgIsAnInputError) {
  scenario::VehicleSpec v = chevy();
  // Measured from the rear bumper instead of the CG: the whole polygon lies ahead of x = 0.
  v.outline_B_m = std::vector<Vec2>{Vec2(0.5, -0.9), Vec2(5.3, -0.9), Vec2(5.3, 0.9), Vec2(0.5, 0.9)};
  v.outline_where = InputLocation{"test.toml", 40, "vehicles[0].outline"};
  try {
    vehicle_outline(v);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 40);
    EXPECT_EQ(e.where().key, "vehicles[0].outline");
    EXPECT_NE(std::string(e.what()).find("does not hold the CG"), std::string::npos) << e.what();
  }
  // The polygon checks of polygon_outline apply too: a non-convex body.
  v.outline_B_m = std::vector<Vec2>{Vec2(2, -1), Vec2(0.2, 0), Vec2(2, 1), Vec2(-2, 1), Vec2(-2, -1)};
  EXPECT_THROW(vehicle_outline(v), InputError);
}

// x_B = Rot(ψ)ᵀ·(x_W − r_W) recovers the outline; the placed polygon keeps the winding, the area
// and the distances from the CG.
TEST(Place, RoundTrip) {
  const Outline o = rectangle_outline(chevy());
  const Vec2 r_W(-42.7, 113.9);
  double worst = 0;
  for (const double psi : {-3.0, -kPi / 2, -0.3, 0.0, 0.7, kPi, 2.5}) {
    const std::vector<Vec2> w = place(o, r_W, psi);
    ASSERT_EQ(w.size(), o.vertices_B_m.size());
    const double c = std::cos(psi), s = std::sin(psi);
    for (std::size_t i = 0; i < w.size(); ++i) {
      const Vec2 d = w[i] - r_W;
      const Vec2 back(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
      worst = std::max(worst, (back - o.vertices_B_m[i]).norm());
    }
    EXPECT_NEAR(signed_area(w), signed_area(o.vertices_B_m), 1e-10);  // measured 5.0e-13 m² (worst heading)
  }
  EXPECT_LT(worst, 1e-13);  // measured 6.7e-15 m
}

}  // namespace vehicle_outline_test
}  // namespace crashfit::vehicle
