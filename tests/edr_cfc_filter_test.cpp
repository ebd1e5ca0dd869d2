// The SAE J211-1 CFC filter: its magnitude response against the J211 corridor, unit DC gain,
// zero phase, and the implementation agreeing with its own transfer function.
#include "edr/cfc_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace crashfit::edr {
namespace edr_cfc_filter_test {

double db(double gain) { return 20.0 * std::log10(gain); }

// The phaseless filter's gain |H|² in dB.
double response_db(double cfc, double f, double T) {
  return db(std::norm(cfc_one_pass_response(cfc_coefficients(cfc, T), f, T)));
}

// The channel-frequency-response corridor of SAE J211-1 (Mar 1995), Table 1 and Figure 1, with
// F_H and F_N per class (CFC 60: 60 Hz and 100 Hz; 180: 180 and 300; 600: 600 and 1000; 1000: 1000
// and 1650):
//   (a) ±0.5 dB in the pass band, 0.1 Hz to F_H;
//   (b) +0.5 / −1 dB at F_H;
//   (c) +0.5 / −4 dB at F_N;
//   (d) above F_N the upper limit falls at −9 dB/octave (the lower limit is open).
// Checked at the pass-band frequencies 0.1, 1, 10 Hz, F_H/2, at F_H, at F_N, and at 2·F_N and
// 4·F_N on the −9 dB/octave upper limit. Sampled at 10 kHz (J211's usual rate for CFC 60-1000).
TEST(CfcFilter, MagnitudeResponseInsideJ211Corridor) {
  const double T = 1e-4;
  struct Class {
    double cfc, f_h, f_n;
  } classes[] = {{60, 60, 100}, {180, 180, 300}, {600, 600, 1000}, {1000, 1000, 1650}};
  for (const Class& c : classes) {
    for (double f : {0.1, 1.0, 10.0, c.f_h / 2}) {
      const double r = response_db(c.cfc, f, T);
      EXPECT_LE(std::abs(r), 0.5) << c.cfc << " " << f;  // at F_H/2: −0.029 (CFC 60) .. −0.016 dB (1000)
    }
    const double at_fh = response_db(c.cfc, c.f_h, T);  // CFC 60: −0.454 dB; 180: −0.448; 600: −0.387; 1000: −0.279
    EXPECT_LE(at_fh, 0.5) << c.cfc;
    EXPECT_GE(at_fh, -1.0) << c.cfc;
    const double at_fn = response_db(c.cfc, c.f_n, T);  // CFC 60: −3.009 dB; 180: −2.994; 600: −2.819; 1000: −2.345
    EXPECT_LE(at_fn, 0.5) << c.cfc;
    EXPECT_GE(at_fn, -4.0) << c.cfc;
    for (double octaves : {1.0, 2.0}) {
      const double f = c.f_n * std::pow(2.0, octaves);
      if (f >= 0.5 / T) continue;  // at or above the Nyquist frequency (CFC 1000 at 4·F_N)
      // CFC 60: −17.67, −40.76 dB; 180: −17.87, −42.12; 600: −20.49, −69.79; 1000: −27.94
      EXPECT_LE(response_db(c.cfc, f, T), 0.5 - 9.0 * octaves) << c.cfc << " " << f;
    }
  }
}

// The bilinear transform with ωa = tan(ωd·T/2) puts the −3 dB point of one pass of the two-pole
// Butterworth exactly at the design frequency 2.0775·CFC; the phaseless filter is at −6.02 dB there.
TEST(CfcFilter, DesignFrequencyIsMinusSixDecibels) {
  const double T = 1e-4, cfc = 60;
  const double fd = 2.0775 * cfc;  // 124.65 Hz: the analogue design frequency, pre-warped
  EXPECT_NEAR(response_db(cfc, fd, T), 20 * std::log10(0.5), 1e-9);  // −6.020600 dB
}

TEST(CfcFilter, UnitDcGainAndNoStartTransient) {
  std::vector<double> x(2000, 3.7);
  cfc_filter(x, 60, 1e-4);
  for (double v : x) EXPECT_NEAR(v, 3.7, 1e-12);  // 1.8e-15
}

// A sinusoid comes out scaled by |H|² and not shifted (zero phase), away from the record's ends.
TEST(CfcFilter, SinusoidScaledByResponseWithoutPhase) {
  const double T = 1e-4, cfc = 60;
  for (double f : {20.0, 60.0, 100.0, 200.0}) {
    std::vector<double> x(20000);
    for (std::size_t k = 0; k < x.size(); ++k) x[k] = std::sin(2 * std::numbers::pi * f * k * T);
    cfc_filter(x, cfc, T);
    const double gain = std::norm(cfc_one_pass_response(cfc_coefficients(cfc, T), f, T));
    double max_err = 0.0;
    for (std::size_t k = 5000; k < 15000; ++k) {
      max_err = std::max(max_err, std::abs(x[k] - gain * std::sin(2 * std::numbers::pi * f * k * T)));
    }
    EXPECT_LT(max_err, 1e-11) << f;  // 5e-14 .. 1.1e-13
  }
}

// A pulse symmetric about its middle stays symmetric, and its area (the Δv it integrates to) is
// kept: zero phase and unit DC gain.
TEST(CfcFilter, SymmetricPulseStaysSymmetricWithItsArea) {
  const double T = 1e-4;
  std::vector<double> x(4001, 0.0);
  for (int k = 1500; k <= 2500; ++k) x[k] = 0.5 * (1 - std::cos(2 * std::numbers::pi * (k - 1500) / 1000.0));  // 100 ms haversine
  double area_in = 0;
  for (double v : x) area_in += v * T;
  cfc_filter(x, 60, T);
  double area_out = 0, asym = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    area_out += x[k] * T;
    asym = std::max(asym, std::abs(x[k] - x[x.size() - 1 - k]));
  }
  EXPECT_NEAR(area_out / area_in, 1.0, 1e-12);  // 1 − 2.4e-14
  EXPECT_LT(asym, 1e-12);                       // 1.7e-14
}

}  // namespace edr_cfc_filter_test
}  // namespace crashfit::edr
