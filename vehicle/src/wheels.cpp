#include "vehicle/wheels.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>


namespace crashfit::vehicle {

WheelLayout wheel_layout(double mass_kg, double wheelbase_m, double cg_to_front_axle_m, double track_front_m,
                         double track_rear_m, double cg_height_m) {
  assert(mass_kg > 0.0 && wheelbase_m > 0.0);
  assert(cg_to_front_axle_m > 0.0 && cg_to_front_axle_m < wheelbase_m);
  assert(track_front_m > 0.0 && track_rear_m > 0.0);
  assert(std::isnan(cg_height_m) || cg_height_m > 0.0);
  WheelLayout w{.mass_kg = mass_kg,
                .wheelbase_m = wheelbase_m,
                .cg_to_front_axle_m = cg_to_front_axle_m,
                .track_front_m = track_front_m,
                .track_rear_m = track_rear_m,
                .cg_height_m = cg_height_m};
  const double a = cg_to_front_axle_m, b = wheelbase_m - cg_to_front_axle_m;
  w.r_BT_m[FL] = Vec2(a, -0.5 * track_front_m);
  w.r_BT_m[FR] = Vec2(a, 0.5 * track_front_m);
  w.r_BT_m[RL] = Vec2(-b, -0.5 * track_rear_m);
  w.r_BT_m[RR] = Vec2(-b, 0.5 * track_rear_m);
  // Moments about the rear contact line give the front axle load W·b/WB, about the front line the
  // rear load W·a/WB (Gillespie ch. 2, static axle loads).
  const double weight = mass_kg * geom::kStandardGravity_mps2;
  const double front = weight * b / wheelbase_m, rear = weight * a / wheelbase_m;
  w.static_load_N = {0.5 * front, 0.5 * front, 0.5 * rear, 0.5 * rear};
  return w;
}

std::array<double, kWheelCount> wheel_loads(const WheelLayout& w, const Vec2& a_B_mps2) noexcept {
  assert(std::isfinite(w.cg_height_m));
  if (!std::isfinite(w.cg_height_m) || !std::isfinite(a_B_mps2.x()) || !std::isfinite(a_B_mps2.y())) {
    return w.static_load_N;
  }
  const double m = w.mass_kg, h = w.cg_height_m;
  const double weight = m * geom::kStandardGravity_mps2;
  const double front_share = (w.static_load_N[FL] + w.static_load_N[FR]) / weight;  // W_f/W = b/WB
  const double rear_share = 1.0 - front_share;                                       // W_r/W = a/WB
  // Longitudinal (Gillespie ch. 2): the front axle gains −m·a_x·h/WB, half per wheel.
  const double d_front = -m * a_B_mps2.x() * h / w.wheelbase_m;
  // Lateral (Gillespie ch. 9, rigid vehicle), per axle: its share of m·a_y·h over its track moves
  // from the right wheel to the left wheel (a_y > 0 loads the left side).
  const double d_left_front = front_share * m * a_B_mps2.y() * h / w.track_front_m;
  const double d_left_rear = rear_share * m * a_B_mps2.y() * h / w.track_rear_m;
  std::array<double, kWheelCount> fz = {
      w.static_load_N[FL] + 0.5 * d_front + d_left_front,
      w.static_load_N[FR] + 0.5 * d_front - d_left_front,
      w.static_load_N[RL] - 0.5 * d_front + d_left_rear,
      w.static_load_N[RR] - 0.5 * d_front - d_left_rear,
  };
  double sum = 0.0;
  for (double& f : fz) {
    f = std::max(f, 0.0);
    sum += f;
  }
  // sum >= m·g > 0: the unclamped loads sum to m·g, and clamping only removes negative parts.
  const double scale = weight / sum;
  for (double& f : fz) f *= scale;
  return fz;
}

const char* wheel_name(int wheel) {
  switch (wheel) {
    case FL:
      return "front left";
    case FR:
      return "front right";
    case RL:
      return "rear left";
    case RR:
      return "rear right";
    default:
      return "?";
  }
}

}  // namespace crashfit::vehicle
