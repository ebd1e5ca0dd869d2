// No SI value in a US-units run (issue 17): every subcommand, on two US scenarios (the bundled
// IPTM test and a new user's intersection case), with its messages, scanned for SI units. Values
// in a "us" scenario's tables and messages are in mph, ft, in, lbf, slug, deg and s; JSON is SI by
// design (CONVENTIONS.md) and is not scanned, nor the HTML page (its own tests check it).
#include "app/cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/support/bundled.h"

namespace crashfit::app {
namespace app_units_scan_test {

using crashfit::test::kIptm;

struct CliRun {
  int code;
  std::string text;  // stdout and stderr
};

CliRun run(std::vector<std::string> args) {
  args.insert(args.begin(), "crashfit");
  std::ostringstream out, err;
  const int code = run_cli(args, out, err);
  return {code, out.str() + err.str()};
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), {}};
}

// One directory per test: CTest runs the tests of this file in parallel processes.
std::filesystem::path dir() {
  static const auto d = [] {
    const auto p = std::filesystem::temp_directory_path() /
                   ("crashfit_units_scan_" + std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
  }();
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = (dir() / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// SI units a US run must not print: m/s (and m/s^2), km/h, kph (but for the paper's corridor,
// defined in kph and shown with its value in mph beside it), kg (and kg*m^2), a number in metres
// ("0.34 m", "(m)"), N*s, N and J. Paths are left out of the scan (they may hold anything).
void expect_no_si(const std::string& what, const CliRun& r) {
  static const std::regex si(R"(m/s|km/h|kph(?! \([0-9.]+ mph\))|\bkg\b|kg\*|[0-9] m\b|\(m\)| m\)|\bN\*s\b|[0-9] J\b|[0-9] N\b)");
  std::istringstream lines(r.text);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    ++n;
    std::string scanned = std::regex_replace(line, std::regex(R"((/[^ :,)]+)+)"), "PATH");
    std::smatch m;
    if (std::regex_search(scanned, m, si)) {
      ADD_FAILURE() << what << ", line " << n << ": SI unit \"" << m.str() << "\" in a US run:\n" << line;
    }
  }
}

TEST(UnitsScan, EverySubcommandOnUsScenariosPrintsNoSiUnit) {
  // A northbound sedan into the left side of a westbound SUV, written as a new user would.
  const std::string inter = std::string(CRASHFIT_SOURCE_DIR) + "/tests/support/us_intersection.toml";
  // The bundled fit with a small budget (the scan is about units, not the fit).
  const std::string iptm = write("iptm.toml", replaced(replaced(read(kIptm), "max_evaluations = 2000", "max_evaluations = 60"),
                                                       "local = \"LN_BOBYQA\"", "local = \"LN_BOBYQA\"\nprofile = \"none\""));
  for (const std::string& s : {iptm, inter}) {
    const std::string tag = std::filesystem::path(s).stem().string();
    const std::string out = (dir() / (tag + "_out")).string();
    struct Case {
      std::vector<std::string> args;
      int code;
    };
    // The intersection's rests come from a made-up scene diagram that two speeds with locked wheels
    // do not reproduce (the SUV's heading residual is 9.2 tolerances, measured): its fit and report
    // end "the fit does not reproduce the evidence" (exit 1, docs/errors.md fit-inconsistent), and
    // that message is scanned too.
    const int fit_code = tag == "iptm" ? 0 : 1;
    const std::vector<Case> cases = {
        {{"correct", s}, 0},
        {{"impact", s}, 0},
        {{"simulate", s, "--out", out}, 0},
        {{"mc", s, "--trials", "500"}, 0},
        {{"mc", s, "--trials", "200", "--cuts"}, 0},
        {{"cuts", s, "--samples", "60"}, -1},  // the intersection's cuts may accept none (exit 1)
        {{"fit", s, "--out", out}, fit_code},
        {{"pulse", "--scenario", s, "--edr", tag == "iptm" ? "A" : "acm", "--synthesize", out + "/pulse.csv"}, 0},
        {{"pulse", out + "/pulse.csv", "--scenario", s, "--edr", tag == "iptm" ? "A" : "acm"}, 0},
        {{"pulse", "--scenario", s, "--edr", tag == "iptm" ? "A" : "acm", "--sweep"}, 0},
        {{"posterior", s, "--draws", "400", "--walkers", "10", "--warmup", "10", "--probability",
          std::string(tag == "iptm" ? "buick" : "sedan") + ".speed > 30 mph"}, 0},
        {{"report", s, "--out", out, "--posterior-draws", "1600"}, fit_code},
    };
    for (const Case& c : cases) {
      std::string what = tag + ":";
      for (const auto& a : c.args) what += " " + a;
      const CliRun r = run(c.args);
      if (c.code >= 0) {
        EXPECT_EQ(r.code, c.code) << what << "\n" << r.text;
      }
      expect_no_si(what, r);
    }
  }
  // The bundled impact with a fixed object (US units) through the commands that take it, and the
  // refusal of the EDR correction.
  const std::string so = std::string(CRASHFIT_SOURCE_DIR) + "/scenarios/small-overlap-barrier.toml";
  const std::string so_out = (dir() / "small_overlap_out").string();
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"impact", so}, {"simulate", so, "--out", so_out}, {"fit", so, "--out", so_out}, {"posterior", so, "--draws", "400", "--walkers", "10", "--warmup", "10"},
           {"report", so, "--out", so_out, "--posterior-draws", "1600"}}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 0) << args[0] << "\n" << r.text;
    expect_no_si("small-overlap: " + args[0], r);
  }
  expect_no_si("small-overlap: correct", run({"correct", so}));
  // map needs an accelerometer at the CG (the bundled test); merge the partial results of shards.
  expect_no_si("iptm: map", run({"map", iptm}));
  const CliRun a = run({"mc", iptm, "--trials", "400", "--shard", "0/2"}), b = run({"mc", iptm, "--trials", "400", "--shard", "1/2"});
  ASSERT_EQ(a.code, 0) << a.text;
  const CliRun merged = run({"merge", write("part0.json", a.text), write("part1.json", b.text)});
  EXPECT_EQ(merged.code, 0) << merged.text;
  expect_no_si("merge", merged);
}

// The messages of input problems: not closing (exit 2 from impact, simulate and fit alike), a gap
// between the outlines, the physical checks' errors and warnings.
TEST(UnitsScan, MessagesOfBadInputPrintNoSiUnit) {
  const std::string base = read(kIptm);
  const std::string away = replaced(replaced(replaced(base, "heading = \"-90 deg\"  # Table 3", "heading = \"90 deg\"  # Table 3"),
                                             "heading_2_in_1 = \"-90 deg\"", "heading_2_in_1 = \"90 deg\""),
                                    "max_evaluations = 2000", "max_evaluations = 20");
  const std::string not_closing = write("not_closing.toml", away);
  for (const char* command : {"impact", "simulate", "fit", "report"}) {
    std::vector<std::string> args = {command, not_closing};
    if (std::string(command) == "report") args.insert(args.end(), {"--out", (dir() / "nc_report").string()});
    const CliRun r = run(args);
    EXPECT_EQ(r.code, 2) << command << "\n" << r.text;  // one tier for one input problem
    EXPECT_NE(r.text.find("not closing"), std::string::npos) << command << "\n" << r.text;
    expect_no_si(std::string("not closing: ") + command, r);
  }
  const struct {
    const char* from;
    const char* to;
  } edits[] = {
      {"heading = \"-90 deg\"  # Table 3", "position = [\"-7.44 ft\", \"9.93 ft\"]\nheading = \"-90 deg\"  # Table 3"},
      {"heading = \"-90 deg\"  # Table 3", "position = [\"10 ft\", \"20 ft\"]\nheading = \"-90 deg\"  # Table 3"},
      {"centroid_1 = [\"-8.2 ft\", \"1.46 ft\"]", "centroid_1 = [\"-8.2 in\", \"1.46 in\"]"},
      {"centroid_1 = [\"-8.2 ft\", \"1.46 ft\"]", "centroid_1 = [\"-8.2 ft\", \"-1.46 ft\"]"},
      {"position = [\"-7.80 ft\", \"-1.50 ft\"]", "position = [\"-7.80 ft\", \"-40 ft\"]"},
      {"cg_height = \"21 in\"", "cg_height = \"21 cm\""},
      {"cg_displacement = \"15.3 ft\"", "cg_displacement = \"600 ft\""},
      {"weight = \"3755 lbf\"", "weight = \"37.55 lbf\"\nmass = \"12 kg\""},
      {"yaw_inertia = \"1836.7 slug*ft^2\"", "yaw_inertia = \"18367 slug*ft^2\""},
  };
  int i = 0;
  for (const auto& e : edits) {
    const std::string path = write("bad" + std::to_string(i++) + ".toml", replaced(base, e.from, e.to));
    const CliRun r = run({"impact", path});
    EXPECT_NE(r.text.find("crashfit: "), std::string::npos) << e.to;  // a warning or an error
    // The one SI value a message may hold is the one the file wrote (quoted): "12 kg".
    CliRun unquoted = r;
    unquoted.text = std::regex_replace(r.text, std::regex(R"("[^"]*")"), "\"VALUE\"");
    expect_no_si(e.to, unquoted);
  }
}

}  // namespace app_units_scan_test
}  // namespace crashfit::app
