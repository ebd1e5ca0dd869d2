// The position maps of the paper's "Threshold Effects" section (Figures 27-32) on the bundled IPTM
// 2018 test 3: the R0 line's crossing of the Chevy's centre line, the zero corridors and box, what
// eqs. (81)-(82) give inside the box with corrections, exactness without degradation, and mirror
// symmetry.
#include "edr/position_map.h"
#include "tests/support/mirror.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scenario/scenario.h"
#include "tests/support/defaults.h"
#include "tests/support/conversions.h"
#include "tests/support/bundled.h"

namespace crashfit::edr {
namespace edr_position_map_test {

using crashfit::test::kMph, crashfit::test::kKph, crashfit::test::kIn, crashfit::test::kIptm;

const MapFigure& figure(const std::vector<MapFigure>& f, const std::string& id) {
  for (const auto& x : f)
    if (x.id == id) return x;
  throw std::runtime_error("no figure " + id);
}

// The bundled scenario, the truth of one of its CG accelerometers ("": the first) and the paper's
// Figures 27-32 computed from them on the default grid. The truth points into the scenario, so the
// fixture is not copied.
struct Figures {
  explicit Figures(const std::string& truth = "")
      : s(scenario::load_scenario_file(kIptm)), t(map_truth(s, truth)), figs(paper_figures(s, t, position_map_defaults())) {}
  Figures(const Figures&) = delete;
  Figures& operator=(const Figures&) = delete;
  const PositionMap& map(const std::string& id) const { return figure(figs, id).map; }

  scenario::Scenario s;
  MapTruth t;
  std::vector<MapFigure> figs;
};

// Every default of PositionMapDef is its in-class value and what position_map_defaults() returns.
TEST(PositionMapDefaults, InClassValuesAreTheDocumentedDefaults) {
  using test::expect_default;
  const PositionMapDef in_class{}, fn = position_map_defaults();
  expect_default(in_class.grid_step_m, fn.grid_step_m, 0.0254, "grid_step_m");  // 1 in
  expect_default(in_class.singular_det_R, fn.singular_det_R, 0.01, "singular_det_R");
}

// The corridor's EDR model (Figures 19-20): no reading below 4.4 kph, 2.9 kph less above it, the
// 17 % branch beyond 2.9/0.17 kph of reading; and the correction is its inverse.
TEST(PositionMap, UpperCorridorReadingFollowsFigures19And20) {
  const auto c = scenario::paper_corridor();
  EXPECT_EQ(upper_corridor_reading(4.39 * kKph, c), 0.0);
  EXPECT_EQ(upper_corridor_reading(-4.39 * kKph, c), 0.0);
  EXPECT_NEAR(upper_corridor_reading(4.4 * kKph, c) / kKph, 1.5, 1e-12);    // 1.5 exactly
  EXPECT_NEAR(upper_corridor_reading(-10.0 * kKph, c) / kKph, -7.1, 1e-12);  // −7.1
  EXPECT_NEAR(upper_corridor_reading(30.0 * kKph, c) / kKph, 30.0 / 1.17, 1e-12);
  // Continuous at the breakpoint, true = 1.17·2.9/0.17 = 19.959 kph, reading 17.059 kph.
  const double t_break = 1.17 * 2.9 / 0.17 * kKph;
  EXPECT_NEAR(upper_corridor_reading(t_break * (1 - 1e-12), c), upper_corridor_reading(t_break * (1 + 1e-12), c), 1e-10);
  for (double t_kph : {-40.0, -19.0, -5.0, 4.4, 6.0, 17.0, 19.9, 20.1, 55.0}) {
    const double t = t_kph * kKph;
    EXPECT_NEAR(corrected_reading(upper_corridor_reading(t, c), c), t, 1e-12) << t_kph;  // round trip, ~1e-15
  }
  EXPECT_NEAR(corrected_reading(0.0, c) / kKph, 2.9, 1e-12);  // Figure 30: 0 -> 2.9 kph
}

// The paper's check: the R0 line crosses the Chevy's centre line about 9 in behind the front
// axle. By the equations: x = −k²/r_Px with k² = 1836.7 slug·ft²/(2832 lbf/g) = 20.87 ft² and
// r_Px = −8.2 ft gives x = 2.545 ft = 30.54 in ahead of the CG, 38.76 − 30.54 = 8.2 in behind the
// axle.
TEST(PositionMap, R0LineCrossesCentreLineBehindFrontAxle) {
  const Figures f;
  const MapTruth& t = f.t;
  ASSERT_EQ(t.accelerometer->id, "cg-global");
  const PositionMap& m = f.map("fig29");
  ASSERT_TRUE(m.r0_line);
  const R0Line& l = *m.r0_line;
  const double x_cross = l.point_m.x() - l.point_m.y() * l.direction.x() / l.direction.y();
  const double behind_axle_in = (t.vehicle->cg_to_front_axle_m - x_cross) / kIn;
  EXPECT_NEAR(behind_axle_in, 8.2, 0.05);  // 8.228 in
  EXPECT_NEAR(x_cross, -t.k_sq_m2 / t.r_P_m.x(), 1e-12);
}

// Issue 7, section 4: an EDR on the R0 line reads a Δv perpendicular to it.
TEST(PositionMap, ReadingOnR0LineIsPerpendicularToIt) {
  const auto s = scenario::load_scenario_file(kIptm);
  const MapTruth t = map_truth(s, "");
  const R0Line l = r0_line(t.r_P_m, t.k_sq_m2);
  // The R0 point lies on the line and reads zero (eq. 117); sample the line on either side of it.
  const Vec2 p0 = *r0_point(t.accelerometer->dv_mps, t.r_P_m, t.k_sq_m2);
  EXPECT_NEAR((p0 - l.point_m).dot(Vec2(-l.direction.y(), l.direction.x())), 0.0, 1e-12);
  for (double u : {-1.5, -0.5, 0.5, 1.0}) {
    const Vec2 r_A = p0 + u * l.direction;
    const Vec2 reading = reading_at(t.accelerometer->dv_mps, t.r_P_m, r_A, t.k_sq_m2);
    EXPECT_GT(reading.norm(), 0.5) << u;  // |Δω|·|u|: 1.7 m/s and more
    EXPECT_NEAR(reading.dot(l.direction) / reading.norm(), 0.0, 1e-12) << u;  // ~1e-16
  }
}

// The zero box's side is 2·Δv_thr/Δω1 with Δω1 from eq. (67); every EDR inside reads zero on both
// components, and it is centred on the R0 point.
TEST(PositionMap, ZeroBoxSideMatchesFormula) {
  const Figures f;
  const MapTruth& t = f.t;
  const PositionMap& m = f.map("fig29");
  ASSERT_TRUE(m.zero);
  const Vec2 dv = t.accelerometer->dv_mps, rP = t.r_P_m;
  const double domega = (rP.x() * dv.y() - rP.y() * dv.x()) / t.k_sq_m2;  // eq. (67)
  EXPECT_NEAR(domega * 180.0 / 3.141592653589793, 195.1, 0.1);               // 195.06 deg/s
  EXPECT_NEAR(m.zero->box_side_m, 2.0 * 4.4 * kKph / domega, 1e-12);
  EXPECT_NEAR(m.zero->box_side_m / kIn, 28.27, 0.01);                       // 28.268 in
  EXPECT_NEAR(m.zero->x_hi_m - m.zero->x_lo_m, m.zero->box_side_m, 1e-12);
  EXPECT_NEAR(m.zero->y_hi_m - m.zero->y_lo_m, m.zero->box_side_m, 1e-12);
  ASSERT_TRUE(m.r0_point_m);
  EXPECT_NEAR((m.zero->box_centre_m - *m.r0_point_m).norm(), 0.0, 1e-12);

  int inside = 0, outside_checked = 0;
  for (int j = 0; j < m.grid.ny; ++j) {
    for (int i = 0; i < m.grid.nx; ++i) {
      const Vec2 p = m.grid.position(i, j);
      const MapCell& c = m.cells[j * m.grid.nx + i];
      const bool in_x = p.x() > m.zero->x_lo_m + 1e-9 && p.x() < m.zero->x_hi_m - 1e-9;
      const bool in_y = p.y() > m.zero->y_lo_m + 1e-9 && p.y() < m.zero->y_hi_m - 1e-9;
      const bool out_x = p.x() < m.zero->x_lo_m - 1e-9 || p.x() > m.zero->x_hi_m + 1e-9;
      const bool out_y = p.y() < m.zero->y_lo_m - 1e-9 || p.y() > m.zero->y_hi_m + 1e-9;
      if (in_x) {
        EXPECT_EQ(c.reading_est_mps.y(), 0.0);  // the Δv_A,y zero corridor, along x
      }
      if (in_y) {
        EXPECT_EQ(c.reading_est_mps.x(), 0.0);  // the Δv_A,x zero corridor, along y
      }
      if (out_x) {
        EXPECT_NE(c.reading_est_mps.y(), 0.0);
      }
      if (out_y) {
        EXPECT_NE(c.reading_est_mps.x(), 0.0);
      }
      if (in_x && in_y) {
        ++inside;
        // Figure 29: both readings zero give the trivial solution.
        if (c.defined) {
          EXPECT_EQ(c.dv_cg_est_mps.norm(), 0.0);
        }
      }
      outside_checked += out_x || out_y;
    }
  }
  EXPECT_GT(inside, 600);  // a 28.3 in box on a 1 in grid: about 800 points
  EXPECT_GT(outside_checked, 10000);
}

// Figure 30: inside the box the corrected readings are 2.9 kph on both components, and eqs.
// (81)-(82) turn (o, o) into Δv_CG,Est = o·((d − b), (a − c))/|R| with R of eq. (74): the error
// amplification of eqs. (124)-(125), position-dependent, not the truth.
TEST(PositionMap, InsideZeroBoxCorrectedReadingsAreTheOffset) {
  const Figures f;
  const MapTruth& t = f.t;
  const PositionMap& m = f.map("fig30");
  ASSERT_TRUE(m.zero);
  const double o = 2.9 * kKph, k2 = t.k_sq_m2;
  const Vec2 rP = t.r_P_m;
  int checked = 0;
  double max_err = 0.0;
  for (int j = 0; j < m.grid.ny; ++j) {
    for (int i = 0; i < m.grid.nx; ++i) {
      const Vec2 p = m.grid.position(i, j);
      if (!(p.x() > m.zero->x_lo_m && p.x() < m.zero->x_hi_m && p.y() > m.zero->y_lo_m && p.y() < m.zero->y_hi_m)) continue;
      const MapCell& c = m.cells[j * m.grid.nx + i];
      EXPECT_NEAR(c.reading_est_mps.x() / kKph, 2.9, 1e-12);
      EXPECT_NEAR(c.reading_est_mps.y() / kKph, 2.9, 1e-12);
      if (!c.defined) continue;
      const double a = 1 + rP.y() * p.y() / k2, b = -rP.x() * p.y() / k2;  // eq. (74)
      const double cc = -rP.y() * p.x() / k2, d = 1 + rP.x() * p.x() / k2;
      const double det = a * d - b * cc;
      const Vec2 expected = o * Vec2(d - b, a - cc) / det;
      max_err = std::max(max_err, (c.dv_cg_est_mps - expected).norm() / expected.norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, 600);   // 795 with an estimate
  EXPECT_LT(max_err, 1e-12);  // 1.2e-14
}

// Figure 27: with no degradation the estimate is the truth wherever R is invertible.
TEST(PositionMap, NoDegradationRecoversTruthOffR0Line) {
  const Figures f("cg-local");
  const PositionMap& m = f.map("fig27");
  EXPECT_NEAR(m.input.dv_cg_true_mps.x() / kMph, 1.04, 1e-12);
  int defined = 0, undefined = 0;
  double max_err = 0.0;
  for (const MapCell& c : m.cells) {
    if (!c.defined) {
      ++undefined;
      EXPECT_LE(std::abs(c.det_R), 0.01);
      continue;
    }
    ++defined;
    max_err = std::max(max_err, (c.dv_cg_est_mps - m.input.dv_cg_true_mps).norm() / m.input.dv_cg_true_mps.norm());
  }
  EXPECT_EQ(defined + undefined, m.grid.nx * m.grid.ny);  // 191 x 69
  EXPECT_GT(undefined, 0);                                // the cells on the R0 line
  EXPECT_LT(max_err, 1e-12);                              // 2.6e-14
}

// Mirroring the scenario left-right mirrors every map: the cell at (x, −y) has (Δv_x, −Δv_y). The
// one exception is Figure 30's zero reading on the y component, which the paper corrects to +2.9
// kph whatever the side: those cells are skipped.
TEST(PositionMap, MirrorSymmetry) {
  const auto s = scenario::load_scenario_file(kIptm);
  const auto sm = test::mirrored(s);
  const auto figs = paper_figures(s, map_truth(s, ""), position_map_defaults());
  const auto figs_m = paper_figures(sm, map_truth(sm, ""), position_map_defaults());
  ASSERT_EQ(figs.size(), figs_m.size());
  const double thr = 4.4 * kKph;
  for (std::size_t f = 0; f < figs.size(); ++f) {
    const PositionMap& a = figs[f].map;
    const PositionMap& b = figs_m[f].map;
    ASSERT_EQ(a.grid.nx, b.grid.nx);
    ASSERT_EQ(a.grid.ny, b.grid.ny);
    double max_err = 0.0;
    for (int j = 0; j < a.grid.ny; ++j) {
      for (int i = 0; i < a.grid.nx; ++i) {
        const int jm = a.grid.ny - 1 - j;
        ASSERT_NEAR(a.grid.position(i, j).y(), -b.grid.position(i, jm).y(), 1e-12);
        const MapCell& ca = a.cells[j * a.grid.nx + i];
        const MapCell& cb = b.cells[jm * b.grid.nx + i];
        if (figs[f].map.input.add_corrections && figs[f].map.input.degradation == MapDegradation::UpperCorridor &&
            std::abs(ca.reading_true_mps.y()) < thr)
          continue;
        ASSERT_EQ(ca.defined, cb.defined);
        const Vec2 mirrored(cb.dv_cg_est_mps.x(), -cb.dv_cg_est_mps.y());
        max_err = std::max(max_err, (ca.dv_cg_est_mps - mirrored).norm() / (1.0 + ca.dv_cg_est_mps.norm()));
      }
    }
    EXPECT_LT(max_err, 1e-12) << figs[f].id;  // 7e-16 .. 5.3e-15
  }
}

TEST(PositionMap, TruthErrors) {
  auto s = scenario::load_scenario_file(kIptm);
  EXPECT_THROW(map_truth(s, "no-such-accelerometer"), InputError);
  for (auto& a : s.evidence.accelerometers) a.r_BA_m = Vec2(0.5, 0.0);
  EXPECT_THROW(map_truth(s, "cg-global"), InputError);
  EXPECT_THROW(map_truth(s, ""), InputError);
  s.impact.reset();
  EXPECT_THROW(map_truth(s, ""), InputError);
}

}  // namespace edr_position_map_test
}  // namespace crashfit::edr
