// `crashfit pulse` end to end, in-process (app/src/pulse_command.cpp): an EDR's crash pulse analysed,
// a synthetic pulse written and analysed, and the sweep of the instantaneous correction's error.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli.h"
#include "edr/pulse.h"
#include "tests/support/cli.h"
#include "tests/support/conversions.h"

namespace crashfit::app {
namespace app_pulse_command_test {

using namespace test_support;
using crashfit::test::kFt;

// The impulse model's Δv of the Chevy's CG, in its frame at impact (`crashfit impact --json`).
Eigen::Vector2d impact_dv_chevy() {
  const CliRun r = run({"impact", kIptm, "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  return {j["vehicles"][0]["dv_B_mps"][0].get<double>(), j["vehicles"][0]["dv_B_mps"][1].get<double>()};
}

Eigen::Vector2d vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>()}; }

// The acceptance line of issue 7: `crashfit pulse` on the bundled synthetic pulse of EDR A (the
// scenario's impact spread over a 100 ms haversine, sampled at 2 kHz) recovers the simulated Δv_CG.
TEST(Cli, PulseOnTheBundledSyntheticPulseRecoversTheSimulatedDvCg) {
  const std::string csv = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3-pulse-A.csv";
  const Eigen::Vector2d truth = impact_dv_chevy();  // (0.7235, −2.8841) m/s = (1.618, −6.452) mph
  const CliRun raw = run({"pulse", csv, "--scenario", kIptm, "--edr", "A", "--cfc", "0", "--json"});
  ASSERT_EQ(raw.code, 0) << raw.err;
  const auto j = nlohmann::json::parse(raw.out);
  EXPECT_LT((vec(j["dv_cg_continuous_mps"]) - truth).norm() / truth.norm(), 1e-5);  // 4.5e-6 (1.3e-5 m/s)
  // The rotation during the pulse: Δω·T/2 for a yaw rate rising as the impulse is delivered
  // (haversine, constant lever arm); the lever arm turning with the Chevy moves it by 0.46 %
  // (measured 10.285° against 10.333°).
  const double rotation = j["rotation_rad"].get<double>();
  EXPECT_NEAR(rotation / (j["domega_radps"].get<double>() * j["duration_s"].get<double>() / 2), 1.0, 0.01);  // 0.9954
  // eq. (55) on the same file misses by 38 % (the rotation during the pulse).
  EXPECT_GT((vec(j["dv_cg_instantaneous_mps"]) - truth).norm() / truth.norm(), 0.3);  // 0.381
  // With the default CFC 60 filter the recovery holds to 0.06 %.
  const CliRun cfc = run({"pulse", csv, "--scenario", kIptm, "--edr", "A", "--json"});
  ASSERT_EQ(cfc.code, 0) << cfc.err;
  EXPECT_LT((vec(nlohmann::json::parse(cfc.out)["dv_cg_continuous_mps"]) - truth).norm() / truth.norm(), 1e-3);  // 5.6e-4
}

// --synthesize writes the same pulse as the bundled file (so the file is what the code makes), and
// prints the simulated Δv_CG beside the corrections.
TEST(Cli, PulseSynthesizeWritesTheBundledPulse) {
  const auto path = (std::filesystem::temp_directory_path() / "crashfit_cli_synthetic_A.csv").string();
  const CliRun r = run({"pulse", "--scenario", kIptm, "--edr", "A", "--synthesize", path, "--sample-period", "0.5 ms"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* printed : {"simulated (synthetic truth)", "1.62", "-6.45", "haversine pulse of 100.0 ms", "201 samples"})
    EXPECT_NE(r.out.find(printed), std::string::npos) << "missing " << printed << "\n" << r.out;
  std::istringstream fresh(read(path)), bundled(read(std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/iptm-2018-test3-pulse-A.csv"));
  std::string a, b;
  std::getline(fresh, a);
  std::getline(bundled, b);
  EXPECT_EQ(a, b);  // the header
  int rows = 0;
  double worst = 0.0;
  while (std::getline(fresh, a) && std::getline(bundled, b)) {
    ++rows;
    std::istringstream ia(a), ib(b);
    for (std::string x, y; std::getline(ia, x, ',') && std::getline(ib, y, ',');) {
      worst = std::max(worst, std::abs(std::stod(x) - std::stod(y)) / (1.0 + std::abs(std::stod(y))));
    }
  }
  EXPECT_EQ(rows, 201);
  // A regression snapshot (the bundled file is what this code wrote), checked independently below.
  EXPECT_LT(worst, 1e-9);  // 0 on the machine that wrote it
  // The independent checks of the file: it starts at rest (no force, no yaw rate), lasts the
  // 100 ms pulse, and at its end the force is gone, so the sensor feels only the centripetal
  // acceleration −ω²·r_A of the rigid body (eq. 23 with α = 0 and a_CG = 0), in its module axes
  // (mounted at −90°: a_M = Rot(90°)·a_B).
  const edr::Pulse pulse = edr::read_pulse_csv(path);
  ASSERT_EQ(pulse.t_s.size(), 201u);
  EXPECT_EQ(pulse.t_s.front(), 0.0);
  EXPECT_NEAR(pulse.t_s.back(), 0.1, 1e-15);
  EXPECT_EQ(pulse.ax_M_mps2.front(), 0.0);
  EXPECT_EQ(pulse.ay_M_mps2.front(), 0.0);
  EXPECT_EQ(pulse.yaw_rate_radps.front(), 0.0);
  const double w = pulse.yaw_rate_radps.back();  // 3.6067 rad/s
  const Eigen::Vector2d r_A(-7.80 * kFt, -1.50 * kFt), a_B = -w * w * r_A;
  const Eigen::Vector2d a_M(-a_B.y(), a_B.x());  // Rot(−μ)·a_B = Rot(90°)·a_B
  EXPECT_NEAR(pulse.ax_M_mps2.back(), a_M.x(), 1e-9 * a_M.norm());
  EXPECT_NEAR(pulse.ay_M_mps2.back(), a_M.y(), 1e-9 * a_M.norm());
  std::filesystem::remove(path);
}

// --sweep: the instantaneous correction's error grows with the rotation during the pulse, for every
// EDR; at the Chevy's measured 12.3 deg it is 3.0 mph for EDR A; the chart is written.
TEST(Cli, PulseSweepChartsTheApproximationError) {
  const auto dir = std::filesystem::temp_directory_path() / "crashfit_cli_sweep";
  std::filesystem::remove_all(dir);
  const CliRun t = run({"pulse", "--scenario", kIptm, "--edr", "A", "--sweep", "--out", dir.string()});
  ASSERT_EQ(t.code, 0) << t.err;
  for (const char* printed : {"12.30 *", "EDR D (mph)"})
    EXPECT_NE(t.out.find(printed), std::string::npos) << "missing " << printed << "\n" << t.out;
  const std::string svg = read((dir / "approximation-error.svg").string());
  EXPECT_NE(svg.find("measured: 12.3 deg"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  const CliRun r = run({"pulse", "--scenario", kIptm, "--edr", "A", "--sweep", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["edrs"].size(), 4u);
  for (const auto& e : j["edrs"]) {
    const auto& pts = e["points"];
    ASSERT_EQ(pts.size(), 41u);
    for (std::size_t k = 1; k < pts.size(); ++k) {
      EXPECT_GT(pts[k]["error_instantaneous_mps"].get<double>(), pts[k - 1]["error_instantaneous_mps"].get<double>());
      EXPECT_LT(pts[k]["error_continuous_mps"].get<double>(), 1e-5);  // at most 1.1e-6 m/s
    }
  }
  // At the Chevy's measured 12.3°: the duration is Δω·T/2 = 12.3° solved for T (measured 119.37 ms
  // against 119.05 ms with the 100 ms pulse's Δω: the lever arm's turn again), and the error of
  // eq. (55) is the rigid-body closed form below (measured 1.3569 m/s = 3.035 mph).
  const auto& a = j["edrs"][0];
  const double theta = j["measured_rotation_rad"].get<double>();
  const double T = a["at_measured_rotation"]["duration_s"].get<double>();
  const auto& p100 = a["points"][20];
  ASSERT_EQ(p100["duration_s"].get<double>(), 0.1);
  EXPECT_NEAR(T / (2 * theta / p100["domega_radps"].get<double>()), 1.0, 0.01);  // 1.0027
  // The error in closed form, with the lever arm held (Scurlock, Rich & Poe, eqs. 23 and 55): the
  // CG acceleration a(t) = Δv_CG·s(t) (haversine s), the yaw rate ω(t) = Δω·f(t) (f the share of the
  // impulse delivered), ψ = ∫ω; eq. (55) integrates the sensor's acceleration in the turning frame,
  // ∫Rot(−ψ)·a dt + Δω × r_A − ∫ω² dt·r_A, and subtracts Δω × r_A, so its error is
  // ∫(Rot(−ψ) − I)·a dt − ∫ω² dt·r_A. Δω at T by interpolation of the sweep.
  double dw = 0.0;
  const auto& pts = a["points"];
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const double t0 = pts[k - 1]["duration_s"].get<double>(), t1 = pts[k]["duration_s"].get<double>();
    if (T < t0 || T > t1) continue;
    dw = pts[k - 1]["domega_radps"].get<double>() + (T - t0) / (t1 - t0) * (pts[k]["domega_radps"].get<double>() - pts[k - 1]["domega_radps"].get<double>());
  }
  ASSERT_GT(dw, 0.0);
  const Eigen::Vector2d dv = vec(p100["dv_cg_true_mps"]), r_A = vec(a["position_m"]);
  Eigen::Vector2d e = Eigen::Vector2d::Zero();
  double w2 = 0.0;
  const int n = 20000;
  const double pi = 3.14159265358979323846;
  for (int k = 0; k < n; ++k) {
    const double t = (k + 0.5) * T / n, u = t / T;
    const double s = (1 - std::cos(2 * pi * u)) / T, f = u - std::sin(2 * pi * u) / (2 * pi);
    const double psi = dw * T * (u * u / 2 + (std::cos(2 * pi * u) - 1) / (4 * pi * pi));
    const Eigen::Vector2d acc = dv * s;
    const Eigen::Vector2d turned(std::cos(psi) * acc.x() + std::sin(psi) * acc.y(), -std::sin(psi) * acc.x() + std::cos(psi) * acc.y());
    e += (turned - acc) * (T / n);
    w2 += dw * f * dw * f * (T / n);
  }
  e -= w2 * r_A;
  const double error = a["at_measured_rotation"]["error_instantaneous_mps"].get<double>();
  // The lever arm turns by the rotation, which the closed form leaves out: 0.7 % (1.3664 m/s).
  EXPECT_NEAR(error / e.norm(), 1.0, 0.02);
  std::printf("eq. 55 error at the measured rotation: %.4f m/s (closed form %.4f m/s), T %.2f ms\n", error, e.norm(), T * 1000);
  std::filesystem::remove_all(dir);
}

}  // namespace app_pulse_command_test
}  // namespace crashfit::app
