// crashfit pulse PULSE.csv --scenario SCENARIO --edr ID [--cfc 60] [--units us|si] [--json] [--out DIR]
// crashfit pulse --synthesize FILE --scenario SCENARIO --edr ID [--duration T] [--sample-period H]
//                [--shape haversine|half-sine] [--cfc 60] [--units us|si] [--json] [--out DIR]
// crashfit pulse --sweep --scenario SCENARIO --edr ID [--sample-period H] [--shape S] [--units us|si]
//                [--json] [--out DIR]
#include <cmath>
#include <memory>

#include "app/cli.h"
#include "command.h"
#include "version.h"
#include "edr/pulse.h"
#include "edr/scenario_correction.h"
#include "report/pulse_report.h"
#include "report/table.h"
#include "sim/approximation_error.h"
#include "sim/synthetic_pulse.h"
#include "sim/impact_stage.h"
#include "units/units.h"

namespace crashfit::app {

namespace {

struct PulseOptions : ScenarioOptions {
  std::string pulse;
  std::string edr;
  double cfc_hz = edr::pulse_defaults().cfc_hz;
  // The finite-duration impact (sim/finite_impact.h): a synthetic pulse, or the error sweep.
  std::string synthesize;  // the CSV file to write
  bool sweep = false;
  std::string duration;       // "<number> <time unit>"; empty: finite_impact_defaults()
  std::string sample_period;  // likewise
  std::string shape;
};

// The sweep's durations: 1 ms, then 5 ms to 200 ms in steps of 5 ms (200 ms is twice the IPTM
// Chevy's ~100 ms pulse, 20 deg of rotation there).
std::vector<double> sweep_durations() {
  std::vector<double> d = {0.001};
  for (int k = 1; k <= 40; ++k) d.push_back(0.005 * k);
  return d;
}

// Limits of the finite impact's options: 1 s is ten times the IPTM test's "~100 ms" crash pulse
// (paper, Rate Gyro Measurement), and the finite impact has no tire forces, so a pulse of seconds
// would not be a collision; a million samples a pulse is far beyond any recorder.
constexpr double kMaxDuration_s = 1.0;
constexpr double kMaxSamplesPerPulse = 1e6;

double time_option(const std::string& text, const std::string& key, double fallback) {
  if (text.empty()) return fallback;
  const units::ParseResult r = units::parse_as(text, units::Dimension::Time);
  if (!r.ok()) throw InputError({"", 0, key}, r.message);
  if (!(r.quantity.value_si > 0.0)) {
    throw InputError({"", 0, key}, "\"" + text + "\" must be a time > 0, such as \"100 ms\"");
  }
  return r.quantity.value_si;
}

sim::FiniteImpactDef finite_def(const PulseOptions& o) {
  sim::FiniteImpactDef d = sim::finite_impact_defaults();
  d.duration_s = time_option(o.duration, "--duration", d.duration_s);
  d.sample_period_s = time_option(o.sample_period, "--sample-period", d.sample_period_s);
  if (d.duration_s > kMaxDuration_s) {
    throw InputError({"", 0, "--duration"}, "\"" + o.duration + "\" is longer than a crash pulse: expected at most 1 s (the IPTM " +
                                                "test's pulse lasted about 100 ms)");
  }
  const std::string period = o.sample_period.empty() ? std::string("0.1 ms") : o.sample_period;
  if (d.sample_period_s > d.duration_s) {
    throw InputError({"", 0, "--sample-period"}, "\"" + period + "\" is longer than the pulse (" +
                                                     report::fixed(d.duration_s * 1e3, 1) + " ms): expected a shorter period");
  }
  if (d.duration_s / d.sample_period_s > kMaxSamplesPerPulse) {
    throw InputError({"", 0, "--sample-period"}, "\"" + period + "\" gives more than 1000000 samples per pulse: expected a "
                                                     "longer period");
  }
  if (o.shape == "half-sine") d.shape = sim::PulseShape::HalfSine;
  return d;
}

// The finite impact's input from the scenario's impact, and which of its bodies carries the EDR.
sim::FiniteImpactInput finite_input(const scenario::Scenario& s, const scenario::VehicleSpec& v, int& body) {
  if (!s.impact || (v.id != s.impact->vehicle_1 && v.id != s.impact->vehicle_2)) {
    throw InputError({s.file, 0, "impact"}, "a synthetic pulse needs an [impact] section with vehicle \"" + v.id +
                                                "\" in it (the impulse to spread over the pulse comes from the impulse model)");
  }
  const sim::ImpactStage st = sim::run_impact_stage(s, sim::impact_stage_defaults());
  if (st.result.status != sim::ImpactStatus::Ok) {
    throw InputError({s.file, s.impact->where.line, "impact"},
                     std::string("the impulse model gives no impulse to spread over a pulse (") + sim::status_name(st.result.status) +
                         "): `crashfit impact` says why");
  }
  body = v.id == s.impact->vehicle_1 ? 0 : 1;
  return sim::finite_impact_input(st.input, st.result);
}

void check(const sim::FiniteImpactStatus status, const std::string& message) {
  if (status != sim::FiniteImpactStatus::Ok) {
    throw ComputationError(std::string("the finite-duration impact: ") + sim::status_name(status) + ": " + message);
  }
}

int run_sweep(const PulseOptions& o, const scenario::Scenario& s, const report::PulseContext& c, std::ostream& out) {
  int body = 0;
  const sim::FiniteImpactInput in = finite_input(s, *c.vehicle, body);
  report::ApproximationErrorContext a;
  a.vehicle = c.vehicle;
  a.edr = c.edr;
  a.def = finite_def(o);
  for (const auto& e : c.vehicle->edrs) {
    const double mu = e.mounting_known ? e.mounting_yaw_rad : 0.0;
    report::ApproximationErrorCurve cv;
    cv.edr = &e;
    cv.sweep = sim::approximation_error_sweep(in, a.def, body, e.r_BA_m, mu, sweep_durations());
    check(cv.sweep.status, cv.sweep.message);
    a.curves.push_back(std::move(cv));
  }
  for (const auto& y : s.evidence.yaw_rates) {
    if (y.vehicle == c.vehicle->id && y.pulse_rotation_rad) a.measured_rotation_rad = *y.pulse_rotation_rad;
  }
  const units::DisplaySystem display = display_system(s, o.units);
  if (o.json) {
    out << report::approximation_error_json(s, a, kVersion).dump(2) << "\n";
  } else {
    out << report::approximation_error_table(s, a, display);
  }
  if (!o.out_dir.empty()) {
    make_output_dir(o.out_dir);
    write_file(std::filesystem::path(o.out_dir) / "approximation-error.svg", report::approximation_error_svg(s, a, display));
    if (!o.json) out << "\nWrote " << o.out_dir << "/approximation-error.svg\n";
  }
  return kExitOk;
}

int run_pulse(const PulseOptions& o, std::ostream& out, std::ostream& err) {
  const scenario::Scenario s = load_scenario(o.scenario, err, o.vehicles);
  report::PulseContext c;
  for (const auto& v : s.vehicles) {
    for (const auto& e : v.edrs) {
      if (e.id == o.edr) {
        c.vehicle = &v;
        c.edr = &e;
      }
    }
  }
  if (!c.edr) throw InputError({s.file, 0, "vehicles.edrs"}, "no EDR with id \"" + o.edr + "\" (--edr expects one of the scenario's EDR ids)");
  if (!(o.cfc_hz >= 0.0)) throw InputError({"", 0, "--cfc"}, "the CFC class must be positive, or 0 for no filter");
  c.mounting_from_scenario = c.edr->mounting_known;
  c.mounting_yaw_rad = c.edr->mounting_known ? c.edr->mounting_yaw_rad : 0.0;
  c.def = edr::pulse_defaults();
  c.def.cfc_hz = o.cfc_hz;
  const int modes = (o.pulse.empty() ? 0 : 1) + (o.synthesize.empty() ? 0 : 1) + (o.sweep ? 1 : 0);
  if (modes != 1) {
    throw InputError({"", 0, "pulse"}, "expected exactly one of: a pulse CSV file, --synthesize FILE, --sweep");
  }
  if (o.sweep && !o.duration.empty()) {
    throw InputError({"", 0, "--duration"}, "--sweep runs its own pulse durations (1 ms to 200 ms): leave --duration out");
  }
  if (o.sweep) return run_sweep(o, s, c, out);

  edr::Pulse p;
  if (!o.synthesize.empty()) {
    // The scenario's impact spread over a pulse; the EDR's acceleration written as a pulse CSV and
    // then read back, so that what is analysed is exactly what the file holds.
    int body = 0;
    const sim::FiniteImpactInput in = finite_input(s, *c.vehicle, body);
    const sim::FiniteImpactDef def = finite_def(o);
    const sim::FiniteImpactResult r = sim::simulate_finite_impact(in, def);
    check(r.status, r.message);
    const std::string csv = edr::pulse_csv(sim::synthetic_pulse(r, body, c.edr->r_BA_m, c.mounting_yaw_rad, true, o.synthesize));
    write_file(o.synthesize, csv);
    p = edr::parse_pulse_csv(csv, o.synthesize);
    c.dv_cg_simulated_mps = sim::dv_cg_B0(r, body);
    c.synthetic_source = std::string(sim::pulse_shape_name(def.shape)) + " pulse of " + report::fixed(def.duration_s * 1e3, 1) +
                         " ms carrying the impulse model's impulse (sim/finite_impact.h), " + std::to_string(r.samples.size()) +
                         " samples, written to " + o.synthesize;
  } else {
    p = edr::read_pulse_csv(o.pulse);
  }
  const edr::PulseAnalysis a = edr::analyse_pulse(p, c.edr->r_BA_m, c.mounting_yaw_rad, c.def);
  // The closed form (eqs. 81-82) of the integrated vehicle-frame Δv, when the scenario has the impact.
  if (s.impact && (c.vehicle->id == s.impact->vehicle_1 || c.vehicle->id == s.impact->vehicle_2)) {
    edr::CorrectionInput in = edr::edr_correction_input(s, *c.vehicle, *c.edr);
    in.dv_1A_mps = a.dv_local_mps;
    c.closed_form = edr::correct(in, edr::correction_defaults());
  }
  const units::DisplaySystem display = display_system(s, o.units);
  if (o.json) {
    out << report::pulse_json(s, c, a, kVersion).dump(2) << "\n";
  } else {
    out << report::pulse_table(s, c, a, display);
  }
  if (!o.out_dir.empty()) {
    make_output_dir(o.out_dir);
    write_file(std::filesystem::path(o.out_dir) / "pulse.svg", report::pulse_svg(c, a, display));
    if (!o.json) out << "\nWrote " << o.out_dir << "/pulse.svg\n";
  }
  return kExitOk;
}

}  // namespace

Command add_pulse_command(CLI::App& parent) {
  auto o = std::make_shared<PulseOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "pulse", "Δv from an EDR's crash pulse, and its continuous-time (eqs. 49-50) and instantaneous (eq. 55) corrections to the CG");
  cmd->add_option("pulse", o->pulse, "Pulse CSV: a header such as `t [s], ax [g], ay [g], yaw_rate [deg/s]`, module axes");
  cmd->add_option("--scenario", o->scenario, "Scenario file (TOML) with the EDR's position and mounting")->required();
  cmd->add_option("--edr", o->edr, "Id of the EDR that recorded the pulse")->required();
  cmd->add_option("--cfc", o->cfc_hz, "SAE J211-1 filter class of the accelerations (0: no filter)")->capture_default_str();
  add_units_and_vehicles_options(*cmd, *o);
  cmd->add_option("--out", o->out_dir, "Write pulse.svg (the traces) into this directory");
  add_json_flag(*cmd, o->json);
  cmd->add_option("--synthesize", o->synthesize,
                  "Instead of reading a pulse: write the EDR's pulse from the scenario's impact spread over a finite "
                  "pulse (sim/finite_impact.h) to this CSV file, then analyse it beside the simulated Δv at the CG");
  cmd->add_flag("--sweep", o->sweep,
                "Instead of a pulse: the instantaneous correction's (eq. 55) error against the rotation during the pulse, "
                "for pulses of 1-200 ms and every EDR of the vehicle (with --out: approximation-error.svg)");
  cmd->add_option("--duration", o->duration, "Pulse duration of --synthesize, a time such as \"100 ms\" (default 100 ms)");
  cmd->add_option("--sample-period", o->sample_period,
                  "Sample period of --synthesize, a time such as \"0.5 ms\" (default 0.1 ms); with --sweep it sets the samples "
                  "per pulse (100 ms / period)");
  cmd->add_option("--shape", o->shape, "Force pulse shape of --synthesize and --sweep (default haversine)")
      ->check(CLI::IsMember({"haversine", "half-sine"}));
  return {cmd, [o](std::ostream& out, std::ostream& err) { return run_pulse(*o, out, err); }};
}

}  // namespace crashfit::app
