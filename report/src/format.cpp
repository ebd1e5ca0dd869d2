#include "report/format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace crashfit::report {

std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  // A value that rounds to zero prints without a sign.
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string Display::unit(units::Dimension d) const { return std::string(units::display_unit(d, sys)); }

std::string Display::with_unit(units::Dimension d) const {
  const std::string u = unit(d);
  return u.empty() ? "" : " (" + u + ")";
}

double Display::conv(double si, units::Dimension d) const { return units::from_si(si, units::display_unit(d, sys)); }

std::string Display::num(double si, units::Dimension d, int decimals) const { return fixed(conv(si, d), decimals); }

std::string Display::vec(const geom::Vec2& si, units::Dimension d, int decimals) const {
  return pair_text('(', num(si.x(), d, decimals), num(si.y(), d, decimals), ')');
}

std::string pair_text(char open, const std::string& a, const std::string& b, char close) {
  std::string out(1, open);
  out += a;
  out += ", ";
  out += b;
  out += close;
  return out;
}

std::string svg_number(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::string scientific(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", decimals, x);
  return buf;
}

double nice_step(double span, int n, std::initializer_list<double> mantissas) {
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : mantissas) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

int decimals_for(double step) { return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9))); }

std::string tick_label(double x, double step) { return fixed(x, decimals_for(step)); }

nlohmann::json json_vec(const geom::Vec2& v) { return nlohmann::json::array({v.x(), v.y()}); }

}  // namespace crashfit::report
