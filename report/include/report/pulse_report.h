#pragma once
// Output of `crashfit pulse`: the Δv integrated from a crash pulse and its corrections to the CG
// (edr/pulse.h) as a table in display units, SI JSON, and an SVG of the traces (acceleration, Δv,
// yaw rate and heading against time); and, for `--sweep`, the error of the instantaneous
// correction (eq. 55) against the rotation during a finite-duration pulse (sim/finite_impact.h) as
// a table, SI JSON and an SVG chart.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "edr/correction.h"
#include "edr/pulse.h"
#include "scenario/scenario.h"
#include "sim/approximation_error.h"
#include "units/units.h"

namespace crashfit::report {

// What the pulse was analysed with, and the closed form beside it.
struct PulseContext {
  const scenario::VehicleSpec* vehicle = nullptr;
  const scenario::EdrSpec* edr = nullptr;
  double mounting_yaw_rad = 0.0;
  bool mounting_from_scenario = false;  // false: the module axes were taken as the vehicle's
  edr::PulseDef def;
  // The paper's closed-form correction (eqs. 81-82) of the pulse's vehicle-frame Δv at the EDR.
  std::optional<edr::CorrectionResult> closed_form;
  // For a synthetic pulse (`--synthesize`): the simulated Δv of the CG over the pulse, in the
  // vehicle frame at its start, which the continuous-time correction should recover; and how the
  // pulse was made (shape, duration).
  std::optional<edr::Vec2> dv_cg_simulated_mps;
  std::string synthetic_source;
};

std::string pulse_table(const scenario::Scenario& s, const PulseContext& c, const edr::PulseAnalysis& a,
                        units::DisplaySystem display);

nlohmann::json pulse_json(const scenario::Scenario& s, const PulseContext& c, const edr::PulseAnalysis& a,
                          const std::string& version);

// Three stacked panels against time: a_x and a_y (vehicle axes, filtered), Δv_x and Δv_y (vehicle
// frame, and earth frame when there is a yaw rate), and the yaw rate with the heading.
std::string pulse_svg(const PulseContext& c, const edr::PulseAnalysis& a, units::DisplaySystem display);

// The approximation-error sweep of one vehicle's EDRs.
struct ApproximationErrorCurve {
  const scenario::EdrSpec* edr = nullptr;
  sim::ApproximationErrorSweep sweep;
};
struct ApproximationErrorContext {
  const scenario::VehicleSpec* vehicle = nullptr;
  const scenario::EdrSpec* edr = nullptr;  // the one asked for (--edr): drawn bold, its share in %
  std::vector<ApproximationErrorCurve> curves;  // every EDR of the vehicle, same durations
  sim::FiniteImpactDef def;                      // shape and samples per pulse
  // The rotation during the pulse measured on the vehicle (scenario [[evidence.yaw_rate]]
  // pulse_rotation), marked on the chart and in the table by linear interpolation of the sweep.
  std::optional<double> measured_rotation_rad;
};

// Rows at 1 ms, 10 ms and every 25 ms of the sweep, and one at the measured rotation.
std::string approximation_error_table(const scenario::Scenario& s, const ApproximationErrorContext& c,
                                      units::DisplaySystem display);
nlohmann::json approximation_error_json(const scenario::Scenario& s, const ApproximationErrorContext& c,
                                        const std::string& version);
// |eq. 55 − true Δv_CG| against the rotation during the pulse, one curve per EDR, the measured
// rotation marked, the pulse duration on the top axis.
std::string approximation_error_svg(const scenario::Scenario& s, const ApproximationErrorContext& c,
                                    units::DisplaySystem display);

}  // namespace crashfit::report
