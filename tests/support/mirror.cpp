// The left-right mirror image of a scenario (tests/support/mirror.h). Reflecting about the x-z
// plane negates y in every frame and reverses the sense of every rotation about z, so tests can
// check that a result and the result of the mirrored scenario are mirror images.
#include <algorithm>

#include "tests/support/mirror.h"

namespace crashfit::test {

using namespace scenario;
namespace {

Vec2 flip_y(const Vec2& v) { return Vec2(v.x(), -v.y()); }

Side mirror_side(Side side) {
  switch (side) {
    case Side::Left: return Side::Right;
    case Side::Right: return Side::Left;
    case Side::Front:
    case Side::Rear: break;
  }
  return side;
}

}  // namespace

Scenario mirrored(const Scenario& s) {
  Scenario m = s;
  for (VehicleSpec& v : m.vehicles) {
    for (EdrSpec& e : v.edrs) {
      e.r_BA_m = flip_y(e.r_BA_m);
      // In module axes the reading's y flips and the mounting yaw changes sign; the rotated
      // vehicle-axes reading is then the mirror image of the original one.
      e.mounting_yaw_rad = -e.mounting_yaw_rad;
      e.dv_reading_mps = flip_y(e.dv_reading_mps);
      e.dv_A_B_mps = flip_y(e.dv_A_B_mps);
    }
    if (v.outline_B_m) {
      for (Vec2& p : *v.outline_B_m) p = flip_y(p);
    }
    // Left and right wheels trade places; a steer angle changes sign.
    if (v.wheels) {
      std::array<WheelSpec, 4>& w = *v.wheels;
      std::swap(w[0], w[1]);
      std::swap(w[2], w[3]);
      for (WheelSpec& wheel : w) wheel.steer_rad = -wheel.steer_rad;
    }
  }
  if (m.road) {
    for (auto& z : m.road->zones)
      for (Vec2& p : z.polygon_W_m) p = flip_y(p);
    for (auto& o : m.road->obstacles)
      for (Vec2& p : o.polygon_W_m) p = flip_y(p);
  }
  if (m.impact) {
    m.impact->r_1P_m = flip_y(m.impact->r_1P_m);
    m.impact->r_2P_m = flip_y(m.impact->r_2P_m);
    m.impact->heading_2_in_1_rad = -m.impact->heading_2_in_1_rad;
    if (m.impact->departure_1_rad) m.impact->departure_1_rad = -*m.impact->departure_1_rad;
    if (m.impact->departure_2_rad) m.impact->departure_2_rad = -*m.impact->departure_2_rad;
    if (m.impact->normal_in_1_rad) m.impact->normal_in_1_rad = -*m.impact->normal_in_1_rad;
    // A given impulse ratio P_t/P_n changes sign with the tangent t = n turned +90°.
    if (m.impact->impulse_ratio) m.impact->impulse_ratio = -*m.impact->impulse_ratio;
    if (m.impact->object) {
      FixedObjectSpec& o = *m.impact->object;
      o.a_W_m = flip_y(o.a_W_m);
      o.b_W_m = flip_y(o.b_W_m);
      o.center_W_m = flip_y(o.center_W_m);
      for (Vec2& p : o.polygon_W_m) p = flip_y(p);
    }
    for (auto* motion : {&m.impact->motion_1, &m.impact->motion_2}) {
      if (!*motion) continue;
      MotionSpec& mo = **motion;
      if (mo.position_W_m) mo.position_W_m = flip_y(*mo.position_W_m);
      mo.heading_rad = -mo.heading_rad;
      mo.v_W_mps = flip_y(mo.v_W_mps);
      mo.yaw_rate_radps = -mo.yaw_rate_radps;
    }
  }
  if (m.uncertainty) {
    // An offset of a y component or of the relative heading is reflected: [lo, hi] -> [-hi, -lo].
    // A module-axes EDR offset flips its y component too, since the mounting yaw changes sign.
    auto reflect = [](UncertainInput& u, std::size_t c) {
      const double lo = u.lo[c];
      u.lo[c] = -u.hi[c];
      u.hi[c] = -lo;
    };
    for (UncertainInput& u : m.uncertainty->inputs) {
      if (u.kind == UncertainTarget::Heading2In1) reflect(u, 0);
      if (u.kind == UncertainTarget::Centroid1 || u.kind == UncertainTarget::Centroid2 ||
          u.kind == UncertainTarget::EdrPosition) {
        reflect(u, 1);
      }
    }
    if (m.uncertainty->cuts) {
      // The cuts' direction of Δv1 and their Δω2 are angles and a yaw rate: [lo, hi] -> [-hi, -lo].
      auto flip = [](std::array<double, 2>& r) { r = {-r[1], -r[0]}; };
      flip(m.uncertainty->cuts->dv1_direction_rad);
      if (m.uncertainty->cuts->domega2_radps) flip(*m.uncertainty->cuts->domega2_radps);
    }
  }
  for (RestEvidence& r : m.evidence.rests) {
    if (r.position_W_m) r.position_W_m = flip_y(*r.position_W_m);
    if (r.heading_rad) r.heading_rad = -*r.heading_rad;
    if (r.rotation_rad) r.rotation_rad = -*r.rotation_rad;
  }
  for (AccelerometerEvidence& a : m.evidence.accelerometers) {
    a.r_BA_m = flip_y(a.r_BA_m);
    a.dv_mps = flip_y(a.dv_mps);
  }
  for (YawRateEvidence& y : m.evidence.yaw_rates) {
    if (y.peak_radps) y.peak_radps = -*y.peak_radps;
    if (y.pulse_rotation_rad) y.pulse_rotation_rad = -*y.pulse_rotation_rad;
    if (y.total_rotation_rad) y.total_rotation_rad = -*y.total_rotation_rad;
  }
  for (CrushProfileEvidence& c : m.evidence.crush_profiles) {
    if (c.side == Side::Front || c.side == Side::Rear) {
      // The stations run along y: C1 at D − L/2 must stay the station with the smallest y.
      c.offset_m = -c.offset_m;
      std::reverse(c.depths_m.begin(), c.depths_m.end());
    }
    c.side = mirror_side(c.side);
  }
  return m;
}

}  // namespace crashfit::test
