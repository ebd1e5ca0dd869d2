#pragma once
// Numbers as the reports write them, each written once: fixed-point text, SI values shown in the
// display units (Display), SVG coordinates, axis steps and tick labels, and a 2-vector as JSON.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

#include "geom/frames.h"
#include "units/units.h"

namespace crashfit::report {

// Fixed-point formatting with `decimals` digits; "-0.00" is printed as "0.00".
std::string fixed(double value, int decimals);

// SI values in the display units of `sys` (units::display_unit), with the unit's name for headers.
struct Display {
  units::DisplaySystem sys;
  std::string unit(units::Dimension d) const;
  // " (unit)", or "" for a dimensionless quantity: a column header's suffix.
  std::string with_unit(units::Dimension d) const;
  double conv(double si, units::Dimension d) const;
  std::string num(double si, units::Dimension d, int decimals) const;  // fixed(conv(si, d), decimals)
  std::string vec(const geom::Vec2& si, units::Dimension d, int decimals) const;  // "(x, y)"
};

// "(a, b)" with open = '(' and close = ')', "[a, b]" with '[' and ']'. Appended piece by piece:
// GCC 12 warns falsely at "[" + std::string (GCC bugs 105329, 105651).
std::string pair_text(char open, const std::string& a, const std::string& b, char close);

// A coordinate or length in an SVG picture: printf's "%.*f", so "-0.00" stays as printed.
std::string svg_number(double x, int decimals);

// printf's "%.*e": 1.2e-05 for scientific(1.23e-5, 1).
std::string scientific(double x, int decimals);

// A round axis step: the first of `mantissas` times a power of ten that gives at most about `n`
// intervals over `span` (> 0), else ten times that power.
double nice_step(double span, int n, std::initializer_list<double> mantissas = {1.0, 2.0, 5.0});

// Enough decimals to tell ticks `step` apart, and a tick's label with them.
int decimals_for(double step);
std::string tick_label(double x, double step);

// A 2-vector as a JSON array [x, y] (SI; the key names the unit, CONVENTIONS.md).
nlohmann::json json_vec(const geom::Vec2& v);

}  // namespace crashfit::report
