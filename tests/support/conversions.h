#pragma once
// Test support: the exact conversion factors (NIST SP 811, Appendix B) in which the tests write
// their inputs and expected values, once for every test file. SI per unit.
#include <numbers>

namespace crashfit::test {

inline constexpr double kFt = 0.3048;             // m per ft
inline constexpr double kIn = 0.0254;             // m per in
inline constexpr double kMph = 0.44704;           // m/s per mph
inline constexpr double kKph = 1.0 / 3.6;         // m/s per km/h
inline constexpr double kLbf = 4.4482216152605;   // N per lbf
inline constexpr double kG = 9.80665;             // m/s², standard gravity (also lbm·g = lbf)
inline constexpr double kSlug = kLbf / kFt;       // kg per slug (lbf·s²/ft)
inline constexpr double kSlugFt2 = 14.593902937206364 * kFt * kFt;  // kg·m² per slug·ft²
inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDeg = kPi / 180.0;       // rad per degree

}  // namespace crashfit::test
