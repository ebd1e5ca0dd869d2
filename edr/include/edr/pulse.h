#pragma once
// An EDR or accelerometer crash pulse: the acceleration time series at the sensor, read from CSV,
// filtered (SAE J211-1, edr/cfc_filter.h), integrated to Δv in the vehicle frame and, with the
// yaw rate, in the earth frame, and corrected to the CG both exactly (the continuous-time
// correction of eqs. 49-50) and in the instantaneous limit (eq. 55) (Scurlock, Rich & Poe).
//
// Frames (CONVENTIONS.md): the sensor measures in its module axes M, whose x axis is yawed by the
// mounting yaw μ from the vehicle's x (scenario::EdrSpec::mounting_yaw_rad): a_B = Rot(μ)·a_M.
// The "earth frame" of a pulse is the vehicle frame at the start of the record (heading ψ = 0
// there), so a Δv in it is what the paper calls "global" (Table 4) and what the closed-form
// correction (eqs. 81-82) estimates. ω × r = ω·(−r_y, r_x).
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/frames.h"
#include "units/input_error.h"

namespace crashfit::edr {

using Vec2 = geom::Vec2;

// The record as read, in SI. Samples at strictly increasing times.
struct Pulse {
  std::string file;
  std::vector<double> t_s;
  std::vector<double> ax_M_mps2;  // module axes
  std::vector<double> ay_M_mps2;
  std::vector<double> yaw_rate_radps;  // empty when the file has no yaw_rate column
  bool has_yaw_rate() const { return !yaw_rate_radps.empty(); }
};

// Reads a pulse CSV. Line 1 is the header: comma-separated column names, each with its unit in
// brackets, e.g. `t [s], ax [g], ay [g], yaw_rate [deg/s]`. Columns: t (a time unit: s, ms), ax
// and ay (an acceleration: g, m/s^2, ft/s^2), and optionally yaw_rate (an angular rate: deg/s,
// rad/s), in any order; nothing else. Every further line holds one number per column; empty lines
// and lines starting with '#' are skipped. Throws InputError naming the file and line (and the
// column) for: a missing or repeated column, an unknown column, a missing or wrong unit, a line
// with the wrong number of fields, a field that is not a finite number (NaN, inf, text), time that
// does not strictly increase, or fewer than 2 samples.
Pulse read_pulse_csv(const std::filesystem::path& path);
Pulse parse_pulse_csv(std::string_view text, const std::string& file);

// Writes a pulse as CSV in the format above, SI units (`t [s], ax [m/s^2], ay [m/s^2]` and
// `yaw_rate [rad/s]` when present), 17 significant digits so that a read gives the same doubles.
std::string pulse_csv(const Pulse& p);

struct PulseDef {
  double cfc_hz = 60.0;  // the J211 class of the acceleration filter, Hz; 0: no filter
};
// cfc_hz = 60 Hz: the paper's class for its accelerometer data (and SAE J211-1's for integration
// to Δv). The yaw rate is not filtered: it is integrated once (to the heading) and enters eqs.
// 49-50 only at the ends of the record. PulseDef{} == pulse_defaults().
PulseDef pulse_defaults();

// The traces, one entry per sample.
struct PulseTraces {
  std::vector<double> t_s;
  std::vector<Vec2> a_B_mps2;     // filtered, vehicle axes
  std::vector<Vec2> dv_B_mps;     // ∫ a_B dt: the vehicle-frame ("local") Δv at the sensor
  std::vector<double> heading_rad;     // ψ = ∫ ω dt (empty without yaw rate)
  std::vector<Vec2> dv_W_mps;     // ∫ Rot(ψ)·a_B dt: the earth-frame ("global") Δv at the sensor
};

struct PulseAnalysis {
  PulseTraces traces;
  double duration_s = 0.0;
  Vec2 dv_local_mps = Vec2::Zero();  // the vehicle-frame Δv at the sensor (what an EDR reports)
  // With a yaw rate:
  std::optional<Vec2> dv_global_mps;        // the earth-frame Δv at the sensor
  std::optional<double> rotation_rad;            // ψ at the end of the record
  std::optional<double> domega_radps;            // ω_f − ω_i
  // eqs. (49)-(50): Δv_CG = ∫ a_A·dt (earth frame) − (ω_f × r_f − ω_i × r_i), r = Rot(ψ)·r_A.
  std::optional<Vec2> dv_cg_continuous_mps;
  // eq. (55): Δv_CG = Δv_A − Δω × r_A, with Δv_A the vehicle-frame Δv (no rotation during the pulse).
  std::optional<Vec2> dv_cg_instantaneous_mps;
};

// The CFC filter needs the sample period below 1/(2·2.0775·CFC) and uniform sampling (within
// this relative tolerance of the mean step, 1e-6: a logger's clock jitter is far below it and a
// gap or a mistyped time far above).
inline constexpr double kUniformSamplingTolerance = 1e-6;

// Filters, integrates (trapezoidal rule) and corrects. r_BA_m: the sensor position in B from the
// CG; mounting_yaw_rad: μ. Throws InputError (naming the pulse file) when def.cfc_hz > 0 and the
// sampling is not uniform or too coarse for the class.
PulseAnalysis analyse_pulse(const Pulse& p, const Vec2& r_BA_m, double mounting_yaw_rad, const PulseDef& def);

}  // namespace crashfit::edr
