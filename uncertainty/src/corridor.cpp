#include "uncertainty/corridor.h"

#include <algorithm>
#include <cmath>

namespace crashfit::uncertainty {

// The lower-bound line of Figure 19: (1 − 10 %)·|Δv|.
double corridor_lower_magnitude(double m, const scenario::CorridorSpec& c) { return (1.0 - c.lower_fraction) * m; }

// The upper-bound line of Figures 19-20: max(Δv_Threshold, |Δv| + Δv_Offset, (1 + 17 %)·|Δv|).
double corridor_upper_magnitude(double m, const scenario::CorridorSpec& c) {
  return std::max({c.threshold_mps, m + c.offset_mps, (1.0 + c.upper_fraction) * m});
}

double corridor_low(double reading, const scenario::CorridorSpec& c) {
  if (c.model == scenario::CorridorModel::None) return reading;
  const double m = corridor_lower_magnitude(std::abs(reading), c);
  return reading < 0.0 ? -m : m;
}

double corridor_high(double reading, const scenario::CorridorSpec& c) {
  if (c.model == scenario::CorridorModel::None) return reading;
  const double m = corridor_upper_magnitude(std::abs(reading), c);
  return reading < 0.0 ? -m : m;
}

Interval corridor_interval(double reading, const scenario::CorridorSpec& c) {
  if (c.model == scenario::CorridorModel::None) return {reading, reading};
  if (reading == 0.0) {
    const double t = corridor_upper_magnitude(0.0, c);
    return {-t, t};
  }
  const double a = corridor_low(reading, c);
  const double b = corridor_high(reading, c);
  return {std::min(a, b), std::max(a, b)};
}

const char* corridor_model_name(scenario::CorridorModel m) {
  switch (m) {
    case scenario::CorridorModel::None: return "none";
    case scenario::CorridorModel::Paper: return "paper";
    case scenario::CorridorModel::Custom: return "custom";
  }
  return "?";
}

}  // namespace crashfit::uncertainty
