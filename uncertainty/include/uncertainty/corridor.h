#pragma once
// The paper's "Δv corridor" (section "Uncertainty Due to EDR Inaccuracy and the Δv Corridor",
// Figures 19-20): the range of true Δv an EDR reading may stand for, per component j,
//   low  = sign(Δv_j)·(1 − 10 %)·|Δv_j|
//   high = sign(Δv_j)·4.4 kph                 for |Δv_j| <= 1.5 kph
//          sign(Δv_j)·(|Δv_j| + 2.9 kph)      for 1.5 kph < |Δv_j| <= 2.9 kph/17 %
//          sign(Δv_j)·(1 + 17 %)·|Δv_j|        beyond,
// with Δv_Threshold = 4.4 kph and Δv_Offset = 2.9 kph. The three pieces of the upper bound are
// max(threshold, |Δv| + offset, (1 + upper)·|Δv|): the paper's breakpoints 1.5 kph = threshold −
// offset and 2.9 kph/17 % = offset/upper are where the pieces meet, so the bound is continuous. A
// user corridor (CorridorModel::Custom) takes its own threshold, offset and percentages in the same
// formula, which stays continuous for any of them.
//
// A zero reading: the paper notes that "Δv = 0 may actually imply Δv = Δv_Threshold in the worst
// case", and sign(0) gives no direction, so the true value is taken anywhere in
// [−upper(0), +upper(0)] = [−threshold, +threshold]: the union of the corridors of a vanishingly
// small positive and negative reading.
#include "scenario/scenario.h"

namespace crashfit::uncertainty {

// The bounds' magnitudes for a reading of magnitude m >= 0.
double corridor_lower_magnitude(double m, const scenario::CorridorSpec& c);
double corridor_upper_magnitude(double m, const scenario::CorridorSpec& c);

// The paper's signed bounds (low with the reading's sign; high likewise, and +threshold for a
// zero reading, whose sign the paper leaves open).
double corridor_low(double reading, const scenario::CorridorSpec& c);
double corridor_high(double reading, const scenario::CorridorSpec& c);

// The interval [lo, hi] (lo <= hi) the true value is sampled from, uniformly: between the signed
// bounds, [−threshold, threshold] for a zero reading, and [reading, reading] for CorridorModel::None.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};
Interval corridor_interval(double reading, const scenario::CorridorSpec& c);

// "none", "paper", "custom".
const char* corridor_model_name(scenario::CorridorModel m);

}  // namespace crashfit::uncertainty
