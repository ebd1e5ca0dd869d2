// Contact geometry of two placed outlines (sim/contact.h): closed-form overlaps and gaps of boxes
// and diamonds, the IPTM 2018 test 3 T-bone layout, the symmetries (rigid motion, mirror, swapped
// bodies), what Box2D's skin would have added, and a randomised check of the penetration depth.
// Every tolerance has the measured value beside it.
#include "sim/contact.h"

#include "geom/polygon.h"

#include <box2d/b2_collision.h>
#include <box2d/b2_polygon_shape.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "tests/support/conversions.h"

namespace crashfit::sim {
namespace sim_contact_test {

using vehicle::Outline;

using crashfit::test::kIn, crashfit::test::kFt, crashfit::test::kPi, crashfit::test::kDeg;

Vec2 rot(double psi, const Vec2& v) {
  const double c = std::cos(psi), s = std::sin(psi);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}
Vec2 mirror(const Vec2& v) { return Vec2(v.x(), -v.y()); }
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double area(std::span<const Vec2> v) {
  double a2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) a2 += cross(v[i], v[(i + 1) % v.size()]);
  return a2 / 2;
}

// A box of length 2·hx and width 2·hy centred on its CG.
Outline box(double hx, double hy) { return Outline{{{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}}}; }

// The largest distance from a point of `got` to the nearest point of `expected`, both ways: zero
// when the two lists hold the same points in any order.
double point_set_distance(std::span<const Vec2> got, const std::vector<Vec2>& expected) {
  if (got.size() != expected.size()) return std::numeric_limits<double>::infinity();
  double worst = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::span<const Vec2> a = pass == 0 ? got : std::span<const Vec2>(expected);
    const std::span<const Vec2> b = pass == 0 ? std::span<const Vec2>(expected) : got;
    for (const Vec2& p : a) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec2& q : b) nearest = std::min(nearest, (p - q).norm());
      worst = std::max(worst, nearest);
    }
  }
  return worst;
}

// Two boxes side by side along X, body 2 to the right of body 1, overlapping by d = 0.137 m (a
// number that float cannot hold). The overlap along X is d, along Y 1.5471 m, so the depth is d and
// the normal from body 2 into body 1 is −X. Contact points: the ends of the shared
// stretch of the faces, half-way into the overlap.
TEST(ContactGeometry, AxisAlignedBoxesOverlapByAKnownDepth) {
  const double d = 0.137;
  const Outline o1 = box(2.413, 0.8636), o2 = box(2.54, 0.9335);
  const Vec2 r1(1.1, -0.3), r2 = r1 + Vec2(2.413 + 2.54 - d, 0.25);
  const ContactGeometry g = contact_geometry(o1, r1, 0.0, o2, r2, 0.0);
  ASSERT_EQ(g.status, ContactStatus::Ok);
  EXPECT_TRUE(g.overlapping);
  EXPECT_TRUE(g.in_contact);
  EXPECT_NEAR(g.separation_m, -d, 1e-9);  // measured 1.3e-15 m
  ASSERT_TRUE(g.normal_W);
  EXPECT_TRUE(g.normal_from_box2d);
  EXPECT_NEAR((*g.normal_W - Vec2(-1, 0)).norm(), 0.0, 1e-15);  // measured 0
  // The faces x = r1.x + 2.413 (body 1) and x = r2.x − 2.54 (body 2) share Y from r2.y − 0.9335
  // to r1.y + 0.8636, 1.5471 m; the points lie half-way between the faces.
  const double x_mid = r1.x() + 2.413 - d / 2, y_lo = r2.y() - 0.9335, y_hi = r1.y() + 0.8636;
  EXPECT_LT(point_set_distance(g.manifold_points_W, {{x_mid, y_lo}, {x_mid, y_hi}}), 1e-12);  // measured 4.4e-16 m
  // The overlap region is the d × 1.5471 m rectangle.
  EXPECT_NEAR(area(g.overlap_W), d * (y_hi - y_lo), 1e-12);  // measured 2.3e-15 m²
}

// The same boxes a known gap apart: separation +gap, no contact, no overlap region.
TEST(ContactGeometry, AxisAlignedBoxesSeparatedByAKnownGap) {
  const double gap = 0.0731;
  const Outline o1 = box(2.413, 0.8636), o2 = box(2.54, 0.9335);
  const Vec2 r1(1.1, -0.3), r2 = r1 + Vec2(2.413 + 2.54 + gap, -0.4);
  const ContactGeometry g = contact_geometry(o1, r1, 0.0, o2, r2, 0.0);
  ASSERT_EQ(g.status, ContactStatus::Ok);
  EXPECT_FALSE(g.overlapping);
  EXPECT_FALSE(g.in_contact);
  EXPECT_NEAR(g.separation_m, gap, 1e-9);  // measured 7.2e-16 m
  EXPECT_FALSE(g.normal_W);
  EXPECT_TRUE(g.manifold_points_W.empty());
  EXPECT_TRUE(g.overlap_W.empty());
  EXPECT_FALSE(distance_to_overlap(g, r1));
}

// Boxes that share a stretch of a face: touching, separation 0, the normal of that face and the
// ends of the shared stretch as the contact points and as the overlap region (a segment).
TEST(ContactGeometry, TouchingBoxes) {
  const Outline o1 = box(2.0, 1.0), o2 = box(1.5, 0.75);
  // Body 2 sits on body 1's left side (y = −1 m), over x from −0.5 to 2.5 m.
  const ContactGeometry g = contact_geometry(o1, Vec2::Zero(), 0.0, o2, Vec2(1.0, -1.75), 0.0);
  ASSERT_EQ(g.status, ContactStatus::Ok);
  EXPECT_FALSE(g.overlapping);
  EXPECT_TRUE(g.in_contact);
  EXPECT_NEAR(g.separation_m, 0.0, 1e-9);  // measured 0
  ASSERT_TRUE(g.normal_W);
  EXPECT_NEAR((*g.normal_W - Vec2(0, 1)).norm(), 0.0, 1e-15);  // measured 0
  EXPECT_LT(point_set_distance(g.manifold_points_W, {{-0.5, -1.0}, {2.0, -1.0}}), 1e-12);  // measured 0
  EXPECT_EQ(g.overlap_W.size(), 2u);
  ASSERT_TRUE(distance_to_overlap(g, Vec2(1.0, 0.5)));
  EXPECT_NEAR(*distance_to_overlap(g, Vec2(1.0, 0.5)), 1.5, 1e-12);  // measured 0
}

// A square of half-diagonal h turned 45° (a diamond) on the −Y side of a wide box, its +Y corner
// pushed a depth d into the box's −Y face: the depth is d along the face normal, and the normal
// from body 2 into body 1 is +Y. With the corner a gap g short of the face the separation is +g
// (vertex to face).
TEST(ContactGeometry, DiamondCornerIntoAFace) {
  const double h = 0.9, d = 0.0437, gap = 0.0291;
  // A square of side h·√2 has half-diagonal h; heading 45° puts its corners on the axes.
  const Outline square = box(h / std::sqrt(2.0), h / std::sqrt(2.0));
  const Outline wide = box(3.0, 1.0);  // body 1, its −Y face at Y = −1 m
  const Vec2 corner_in(0.37, -1.0 + d);
  const ContactGeometry in = contact_geometry(wide, Vec2::Zero(), 0.0, square, corner_in - Vec2(0, h), 45 * kDeg);
  ASSERT_EQ(in.status, ContactStatus::Ok);
  EXPECT_NEAR(in.separation_m, -d, 1e-9);  // measured 1.5e-16 m
  ASSERT_TRUE(in.normal_W);
  EXPECT_NEAR((*in.normal_W - Vec2(0, 1)).norm(), 0.0, 1e-12);  // measured 0
  // One contact point: half-way between the corner and the face.
  EXPECT_LT(point_set_distance(in.manifold_points_W, {corner_in - Vec2(0, d / 2)}), 1e-12);  // measured 5.6e-17 m
  // The overlap is the triangle of the corner below the face: base 2·d, height d.
  EXPECT_NEAR(area(in.overlap_W), d * d, 1e-12);  // measured 3.6e-17 m²

  const Vec2 corner_out(0.37, -1.0 - gap);
  const ContactGeometry out = contact_geometry(wide, Vec2::Zero(), 0.0, square, corner_out - Vec2(0, h), 45 * kDeg);
  EXPECT_FALSE(out.in_contact);
  EXPECT_NEAR(out.separation_m, gap, 1e-9);  // measured 1.2e-16 m
}

// Two boxes apart diagonally: the closest points are two corners, and the separation is their
// distance, not the larger of the two axis gaps (which is all the separating axes give).
TEST(ContactGeometry, CornerToCornerGap) {
  const double gx = 0.03, gy = 0.04;
  const Outline o1 = box(2.0, 0.9), o2 = box(2.3, 0.95);
  const Vec2 r2(2.0 + 2.3 + gx, 0.9 + 0.95 + gy);
  const ContactGeometry g = contact_geometry(o1, Vec2::Zero(), 0.0, o2, r2, 0.0);
  EXPECT_FALSE(g.in_contact);
  EXPECT_NEAR(g.separation_m, 0.05, 1e-9);  // measured 2.6e-16 m (the 3-4-5 triangle)
}

// The IPTM 2018 test 3 layout at first contact (scenarios/iptm-2018-test3.toml): the Chevy at the
// origin, heading 0; the Buick heading −90° (travelling towards −Y), its front bumper 1 in into the
// Chevy's right side (y = +34 in), its CG at X = −8.2 ft − 1.3 ft = −114 in, so that the paper's
// impulse centroids of the two cars, (84.56 in, 1.3 ft) in the Buick's frame and (−8.2 ft,
// 1.46 ft) in the Chevy's, share the same X. The overlap is then X from the Chevy's rear,
// −113.24 in, to the Buick's right side, −114 + 36.75 = −77.25 in, and Y from 33 to 34 in.
struct TBone {
  Outline chevy, buick;
  Vec2 r_chevy = Vec2::Zero();
  double psi_chevy = 0.0;
  Vec2 r_buick = Vec2::Zero();
  double psi_buick = -90 * kDeg;
  Vec2 impact_B = Vec2(-8.2 * kFt, 1.46 * kFt);  // the paper's impulse centroid in the Chevy's frame
};

TBone tbone() {
  scenario::VehicleSpec chevy, buick;
  chevy.id = "chevy";
  chevy.length_m = 190 * kIn;
  chevy.width_m = 68.0 * kIn;
  chevy.front_bumper_to_cg_m = 76.76 * kIn;
  buick.id = "buick";
  buick.length_m = 200 * kIn;
  buick.width_m = 73.5 * kIn;
  buick.front_bumper_to_cg_m = 84.56 * kIn;
  TBone t;
  t.chevy = vehicle::rectangle_outline(chevy);
  t.buick = vehicle::rectangle_outline(buick);
  t.r_buick = Vec2(-8.2 * kFt - 1.3 * kFt, (34.0 - 1.0 + 84.56) * kIn);
  return t;
}

TEST(ContactGeometry, IptmTBone) {
  const TBone t = tbone();
  const ContactGeometry g = contact_geometry(t.chevy, t.r_chevy, t.psi_chevy, t.buick, t.r_buick, t.psi_buick);
  ASSERT_EQ(g.status, ContactStatus::Ok);
  EXPECT_TRUE(g.overlapping);
  EXPECT_NEAR(g.separation_m, -1.0 * kIn, 1e-9);  // measured 1.3e-16 m
  ASSERT_TRUE(g.normal_W);
  EXPECT_TRUE(g.normal_from_box2d);
  // From the Buick into the Chevy: the Chevy is pushed towards −Y.
  EXPECT_NEAR((*g.normal_W - Vec2(0, -1)).norm(), 0.0, 1e-15);  // measured 0
  EXPECT_LT(point_set_distance(g.manifold_points_W, {{-113.24 * kIn, 33.5 * kIn}, {-77.25 * kIn, 33.5 * kIn}}),
            1e-12);  // measured 4.4e-16 m
  EXPECT_NEAR(area(g.overlap_W), (113.24 - 77.25) * 1.0 * kIn * kIn, 1e-12);  // measured 2.4e-16 m²

  // The impulse centroid, at the point of maximum crush 16.5 in deep, is 33 − 17.52 = 15.48 in
  // from the undeformed overlap, and inside the Chevy only.
  const Vec2 p_W = geom::point_to_W(t.impact_B, t.r_chevy, t.psi_chevy);
  const auto d = distance_to_overlap(g, p_W);
  ASSERT_TRUE(d);
  EXPECT_NEAR(*d, 15.48 * kIn, 1e-9);  // measured 5.6e-17 m (d = 0.393192 m)
  EXPECT_TRUE(geom::inside(vehicle::place(t.chevy, t.r_chevy, t.psi_chevy), p_W));
  EXPECT_FALSE(geom::inside(vehicle::place(t.buick, t.r_buick, t.psi_buick), p_W));
  // A point inside the overlap, and one on its boundary, are 0 from it.
  EXPECT_EQ(*distance_to_overlap(g, Vec2(-90 * kIn, 33.5 * kIn)), 0.0);
  EXPECT_EQ(*distance_to_overlap(g, Vec2(-90 * kIn, 34.0 * kIn)), 0.0);
}

// Swapping the bodies flips the normal and keeps everything else.
TEST(ContactGeometry, SwappingTheBodiesFlipsTheNormal) {
  const TBone t = tbone();
  // The T-bone, and an oblique layout: the Buick turned 17° more (heading −73°) and moved so that
  // the Chevy's right-rear corner digs 14.1 mm into the Buick's front bumper (one contact point,
  // normal (0.29, −0.96)). The Chevy's right side overlaps the Buick by 14.7 mm, 0.6 mm more, so
  // Box2D takes the Buick's face in either order; within its 0.5 mm preference it would take
  // body 2's face both times, and the normals would not be opposite (sim/contact.h).
  for (const double extra_psi : {0.0, 17 * kDeg}) {
    const Vec2 r_buick = t.r_buick + (extra_psi == 0 ? Vec2::Zero() : Vec2(-0.5, -0.05));
    const ContactGeometry a =
        contact_geometry(t.chevy, t.r_chevy, t.psi_chevy, t.buick, r_buick, t.psi_buick + extra_psi);
    const ContactGeometry b =
        contact_geometry(t.buick, r_buick, t.psi_buick + extra_psi, t.chevy, t.r_chevy, t.psi_chevy);
    ASSERT_TRUE(a.normal_W && b.normal_W);
    EXPECT_TRUE(a.overlapping && b.overlapping);
    EXPECT_NEAR(a.separation_m, b.separation_m, 1e-12);               // measured 0 and 0
    EXPECT_NEAR((*a.normal_W + *b.normal_W).norm(), 0.0, 1e-15);      // measured 0 and 0
    EXPECT_LT(point_set_distance(a.manifold_points_W, {b.manifold_points_W.begin(), b.manifold_points_W.end()}), 1e-12);  // measured 0 and 0
    EXPECT_NEAR(area(a.overlap_W), area(b.overlap_W), 1e-12);         // measured 3.3e-16 and 2.2e-16 m²
  }
}

// A rigid motion of the whole layout (rotation by θ about a point, then a shift) moves the normal,
// points and overlap with it and leaves the separation and the distances unchanged.
TEST(ContactGeometry, RigidMotionOfTheLayout) {
  const TBone t = tbone();
  const ContactGeometry g0 = contact_geometry(t.chevy, t.r_chevy, t.psi_chevy, t.buick, t.r_buick, t.psi_buick);
  const Vec2 p0 = geom::point_to_W(t.impact_B, t.r_chevy, t.psi_chevy);
  for (const double theta : {33 * kDeg, -121 * kDeg, 180 * kDeg}) {
    const Vec2 shift(250.0, -75.0);
    auto move = [&](const Vec2& p) -> Vec2 { return rot(theta, p) + shift; };
    const ContactGeometry g = contact_geometry(t.chevy, move(t.r_chevy), t.psi_chevy + theta, t.buick,
                                               move(t.r_buick), t.psi_buick + theta);
    ASSERT_TRUE(g.normal_W);
    EXPECT_NEAR(g.separation_m, -1.0 * kIn, 1e-9);                          // measured 2.7e-15, 2.4e-14, 4.8e-15 m
    EXPECT_NEAR((*g.normal_W - rot(theta, *g0.normal_W)).norm(), 0.0, 1e-12);  // measured 3.1e-16, 7.5e-16, 1.2e-16
    std::vector<Vec2> moved;
    for (const Vec2& p : g0.manifold_points_W) moved.push_back(move(p));
    EXPECT_LT(point_set_distance(g.manifold_points_W, moved), 1e-9);  // measured 3.2e-14, 2.8e-14, 0 m
    EXPECT_NEAR(area(g.overlap_W), area(g0.overlap_W), 1e-9);          // measured 2.5e-12, 1.2e-12, 2.5e-12 m²
    EXPECT_NEAR(*distance_to_overlap(g, move(p0)), 15.48 * kIn, 1e-9);  // measured 2.6e-14, 2.7e-14, 8.9e-16 m
  }
}

// Mirror image (y → −y in both frames, headings negated; CONVENTIONS.md): the separation and the
// distance are kept, the normal and the points are mirrored. With an asymmetric polygon for body 2,
// whose mirror image is a different outline.
TEST(ContactGeometry, MirrorSymmetry) {
  const TBone t = tbone();
  const std::vector<Vec2> chamfered_B = {{2.6, -0.9}, {2.6, 0.45}, {2.1, 0.92}, {-2.5, 0.92}, {-2.5, -0.9}};
  const Outline chamfered = vehicle::polygon_outline(chamfered_B, {});
  std::vector<Vec2> mirrored_B;
  for (const Vec2& v : chamfered_B) mirrored_B.push_back(mirror(v));
  const Outline chamfered_mirrored = vehicle::polygon_outline(mirrored_B, {});  // given clockwise, reversed

  const Vec2 r2(-2.3, 3.2);
  const double psi2 = -70 * kDeg;
  const ContactGeometry g = contact_geometry(t.chevy, Vec2::Zero(), 0.0, chamfered, r2, psi2);
  const ContactGeometry m = contact_geometry(t.chevy, Vec2::Zero(), 0.0, chamfered_mirrored, mirror(r2), -psi2);
  ASSERT_TRUE(g.overlapping && m.overlapping);
  ASSERT_TRUE(g.normal_W && m.normal_W);
  EXPECT_NEAR(g.separation_m, m.separation_m, 1e-12);                          // measured 0
  EXPECT_NEAR((*m.normal_W - mirror(*g.normal_W)).norm(), 0.0, 1e-12);          // measured 0
  std::vector<Vec2> points;
  for (const Vec2& p : g.manifold_points_W) points.push_back(mirror(p));
  EXPECT_LT(point_set_distance(m.manifold_points_W, points), 1e-12);           // measured 0
  EXPECT_NEAR(area(m.overlap_W), area(g.overlap_W), 1e-12);                    // measured 1.1e-16 m²
  const Vec2 p(-2.0, 0.4);
  EXPECT_NEAR(*distance_to_overlap(m, mirror(p)), *distance_to_overlap(g, p), 1e-12);  // measured 5.6e-17 m
}

// Invalid input is a status with the defaults, never NaN: a NaN heading, an infinite position, a
// hand-built outline in the wrong winding, a polygon with too few vertices.
TEST(ContactGeometry, InvalidInputIsAStatus) {
  const Outline good = box(2.0, 0.9);
  const Outline clockwise{{{2.0, -0.9}, {-2.0, -0.9}, {-2.0, 0.9}, {2.0, 0.9}}};
  const Outline segment{{{0, 0}, {1, 0}}};
  const double inf = std::numeric_limits<double>::infinity();
  const ContactGeometry cases[] = {
      contact_geometry(good, Vec2::Zero(), std::nan(""), good, Vec2(1, 0), 0.0),
      contact_geometry(good, Vec2::Zero(), 0.0, good, Vec2(inf, 0), 0.0),
      contact_geometry(good, Vec2::Zero(), 0.0, clockwise, Vec2(1, 0), 0.0),
      contact_geometry(segment, Vec2::Zero(), 0.0, good, Vec2(1, 0), 0.0),
  };
  for (const ContactGeometry& g : cases) {
    EXPECT_EQ(g.status, ContactStatus::InvalidInput);
    EXPECT_EQ(g.separation_m, 0.0);
    EXPECT_FALSE(g.normal_W);
    EXPECT_FALSE(g.in_contact);
    EXPECT_FALSE(distance_to_overlap(g, Vec2::Zero()));
  }
}

// What Box2D itself reports for the same shapes (b2_polygonRadius skin, float): its manifold
// separations are the bare ones minus 2·b2_polygonRadius = 0.02 m, and it reports a manifold for
// outlines 0.015 m apart. contact_geometry reports the bare values.
TEST(ContactGeometry, Box2dSkinDoesNotLeak) {
  auto shape = [](double hx, double hy) {
    b2PolygonShape s;
    s.SetAsBox(static_cast<float>(hx), static_cast<float>(hy));
    return s;
  };
  const double d = 0.137;
  const b2PolygonShape a = shape(2.54, 0.9335), b = shape(2.413, 0.8636);
  for (const double overlap : {d, -0.015}) {
    const double dx = 2.413 + 2.54 - overlap;
    const b2Transform xf_a(b2Vec2(static_cast<float>(dx), 0.0f), b2Rot(0.0f));
    const b2Transform xf_b(b2Vec2(0.0f, 0.0f), b2Rot(0.0f));
    b2Manifold manifold;
    b2CollidePolygons(&manifold, &a, xf_a, &b, xf_b);
    ASSERT_EQ(manifold.pointCount, 2);
    b2WorldManifold world;
    world.Initialize(&manifold, xf_a, a.m_radius, xf_b, b.m_radius);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(world.separations[i], -overlap - 2 * b2_polygonRadius, 1e-6);  // measured 6.5e-8 m (overlap), 1.2e-7 m (gap)
    }
    const ContactGeometry g = contact_geometry(box(2.413, 0.8636), Vec2::Zero(), 0.0, box(2.54, 0.9335),
                                               Vec2(dx, 0.0), 0.0);
    EXPECT_NEAR(g.separation_m, -overlap, 1e-9);  // measured 8.9e-16 m, 7.6e-16 m
    EXPECT_EQ(g.in_contact, overlap > 0);
  }
}

// Random layouts of random convex outlines. Every in-contact layout has a normal and one or two
// contact points, no separated one has a normal. The overlap along the normal is at least the depth
// −separation_m, and exceeds it by at most Box2D's 0.5 mm preference for body 2's faces
// (sim/contact.h). When it equals the depth (the reference face is the deepest face), pushing body
// 1 out along the normal by the depth leaves the two touching; otherwise that push leaves them
// overlapping by no more than the excess.
TEST(ContactGeometry, RandomLayoutsPushOutAlongTheNormal) {
  std::mt19937_64 rng(20180521);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto random_outline = [&]() {
    for (;;) {
      const int n = 3 + static_cast<int>(u(rng) * 6);  // 3..8
      std::vector<double> angles;
      for (int k = 0; k < n; ++k) angles.push_back(2 * kPi * u(rng));
      std::sort(angles.begin(), angles.end());
      std::vector<Vec2> v;
      const double a = 1.0 + 2.0 * u(rng), b = 0.6 + 0.6 * u(rng);
      for (double t : angles) v.emplace_back(a * std::cos(t), b * std::sin(t) + 0.1);
      try {
        return vehicle::polygon_outline(v, {});
      } catch (const InputError&) {
        continue;  // an edge too short, or two vertices too close to collinear
      }
    }
  };
  int overlapping = 0, deepest_face = 0, fallback = 0;
  double worst_extra = 0, worst_exact = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Outline o1 = random_outline(), o2 = random_outline();
    const Vec2 r1(10 * u(rng), 10 * u(rng)), r2 = r1 + Vec2(6 * u(rng) - 3, 4 * u(rng) - 2);
    const double psi1 = 2 * kPi * u(rng), psi2 = 2 * kPi * u(rng);
    const ContactGeometry g = contact_geometry(o1, r1, psi1, o2, r2, psi2);
    ASSERT_EQ(g.status, ContactStatus::Ok);
    ASSERT_TRUE(std::isfinite(g.separation_m));
    ASSERT_EQ(g.in_contact, g.normal_W.has_value()) << "trial " << trial;
    if (!g.overlapping) continue;
    ++overlapping;
    fallback += g.normal_from_box2d ? 0 : 1;
    const Vec2 n = *g.normal_W;
    ASSERT_NEAR(n.norm(), 1.0, 1e-15);  // measured 2.2e-16
    ASSERT_GE(g.manifold_points_W.size(), 1u);
    ASSERT_LE(g.manifold_points_W.size(), 2u);
    // Overlap along n: how far body 2 reaches along n beyond body 1's lowest point along n.
    double reach_2 = -std::numeric_limits<double>::infinity(), low_1 = std::numeric_limits<double>::infinity();
    for (const Vec2& v : vehicle::place(o2, r2, psi2)) reach_2 = std::max(reach_2, n.dot(v));
    for (const Vec2& v : vehicle::place(o1, r1, psi1)) low_1 = std::min(low_1, n.dot(v));
    const double overlap_n = reach_2 - low_1;
    ASSERT_GE(overlap_n, -g.separation_m - 1e-12) << "trial " << trial;  // the depth is the least overlap
    worst_extra = std::max(worst_extra, overlap_n + g.separation_m);
    const double by_depth = contact_geometry(o1, r1 - g.separation_m * n, psi1, o2, r2, psi2).separation_m;
    ASSERT_GE(by_depth, -5e-4 - 1e-5) << "trial " << trial;
    ASSERT_LE(by_depth, 1e-9) << "trial " << trial;
    if (overlap_n + g.separation_m <= 1e-12) {
      ++deepest_face;
      worst_exact = std::max(worst_exact, std::abs(by_depth));
    }
  }
  EXPECT_GT(overlapping, 1000);  // measured 1920 of 4000
  EXPECT_LT(worst_exact, 1e-9);  // measured 2.5e-15 m
  EXPECT_LE(worst_extra, 5e-4 + 1e-5);  // measured 4.8e-4 m
  EXPECT_GT(deepest_face, overlapping * 9 / 10);  // measured 1913 of 1920
  EXPECT_EQ(fallback, 0);                         // measured 0
}

}  // namespace sim_contact_test
}  // namespace crashfit::sim
