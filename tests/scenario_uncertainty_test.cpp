// The [uncertainty] section of the scenario format (scenario/src/uncertainty.cpp, docs/scenario-format.md):
// the bundled IPTM file holds the paper's Table 3 in SI, every distribution form reads as
// documented, and every kind of mistake is an InputError naming file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string>

#include "scenario/scenario.h"
#include "tests/support/mirror.h"
#include "tests/support/scenario_text.h"
#include "tests/support/conversions.h"
#include "tests/support/bundled.h"

namespace crashfit::scenario {
namespace scenario_uncertainty_test {

using namespace fixture;
using test::mirrored;

using crashfit::test::kIn, crashfit::test::kFt, crashfit::test::kDeg, crashfit::test::kKph;

using crashfit::test::kIptm;

// A small scenario with one EDR on each vehicle; `unc` is appended.
std::string base(const std::string& unc) {
  return R"([scenario]
name = "t"
units = "us"
seed = 7

[[vehicles]]
id = "car"
name = "car"
mass = "1300 kg"
cg_to_front_axle = "1.1 m"
length = "4.6 m"
wheelbase = "2.7 m"
yaw_inertia = "2000 kg*m^2"

[[vehicles.edrs]]
id = "A"
position = ["-2 ft", "0 ft"]
axes = "vehicle"
mounting_yaw = "90 deg"
dv = ["1 mph", "-5 mph"]

[[vehicles.edrs]]
id = "N"
position = ["1 ft", "0 ft"]
axes = "vehicle"
dv = ["1 mph", "-5 mph"]

[[vehicles]]
id = "van"
name = "van"
mass = "1800 kg"
cg_to_front_axle = "1.3 m"
length = "5 m"
wheelbase = "3 m"
yaw_inertia = "3500 kg*m^2"

[[vehicles]]
id = "bystander"
name = "parked"
mass = "1000 kg"
cg_to_front_axle = "1 m"
length = "4 m"
wheelbase = "2.5 m"
yaw_inertia = "estimate"

[impact]
vehicle_1 = "car"
vehicle_2 = "van"
centroid_1 = ["-2.5 m", "0.8 m"]
centroid_2 = ["2.4 m", "0.3 m"]
heading_2_in_1 = "-90 deg"
restitution = 0.15
at_rest = "car"

)" + unc;
}

std::string input(const std::string& body) { return "[uncertainty]\n[[uncertainty.inputs]]\n" + body; }

// Table 3 of the paper, as the bundled file gives it.
TEST(UncertaintyInputs, IptmTable3) {
  const Scenario s = load_scenario_file(kIptm);
  ASSERT_TRUE(s.uncertainty);
  const UncertaintySpec& u = *s.uncertainty;
  ASSERT_TRUE(u.trials);
  EXPECT_EQ(*u.trials, 100000u);
  ASSERT_EQ(u.inputs.size(), 10u);
  for (const UncertainInput& in : u.inputs) EXPECT_EQ(in.distribution, DistributionKind::Uniform) << in.target;
  const UncertainInput& heading = u.inputs[0];
  EXPECT_EQ(heading.kind, UncertainTarget::Heading2In1);
  EXPECT_NEAR(heading.hi[0], 5 * kDeg, 1e-15);
  EXPECT_EQ(heading.lo[0], -heading.hi[0]);
  EXPECT_EQ(heading.basis, "Table 3: video analysis");
  for (int i : {1, 2}) {
    EXPECT_EQ(u.inputs[i].kind, UncertainTarget::YawInertia);
    EXPECT_TRUE(u.inputs[i].relative);
    EXPECT_NEAR(u.inputs[i].hi[0], 0.048, 1e-15);
  }
  EXPECT_EQ(u.inputs[1].vehicle, "chevy");
  EXPECT_EQ(u.inputs[2].vehicle, "buick");
  for (int i = 3; i < 7; ++i) {
    const UncertainInput& p = u.inputs[i];
    EXPECT_EQ(p.kind, UncertainTarget::EdrPosition);
    EXPECT_EQ(p.edr, std::string(1, static_cast<char>('A' + i - 3)));
    EXPECT_EQ(p.axes, EdrAxes::Vehicle);
    EXPECT_NEAR(p.hi[0], 4 * kIn, 1e-15);
    EXPECT_NEAR(p.hi[1], 2 * kIn, 1e-15);
  }
  EXPECT_EQ(u.inputs[7].kind, UncertainTarget::Centroid1);
  EXPECT_NEAR(u.inputs[7].hi[0], 4.6 * kIn, 1e-15);
  EXPECT_NEAR(u.inputs[7].hi[1], 1 * kIn, 1e-15);
  const UncertainInput& buick = u.inputs[8];
  EXPECT_EQ(buick.kind, UncertainTarget::Centroid2);
  EXPECT_NEAR(buick.lo[0], -1 * kFt, 1e-15);  // Table 3: "Range = -1 ft to 0 ft"
  EXPECT_EQ(buick.hi[0], 0.0);
  EXPECT_EQ(buick.lo[1], 0.0);
  EXPECT_EQ(buick.hi[1], 0.0);
  EXPECT_EQ(u.inputs[9].kind, UncertainTarget::Restitution);
  EXPECT_NEAR(u.inputs[9].hi[0], 0.10, 1e-15);  // 15 % ± 10 %: 0.05 to 0.25
  ASSERT_TRUE(u.corridor);
  EXPECT_EQ(u.corridor->model, CorridorModel::Paper);
  EXPECT_EQ(u.corridor->components, CorridorComponents::Both);
  EXPECT_NEAR(u.corridor->threshold_mps, 4.4 * kKph, 1e-15);
  EXPECT_NEAR(u.corridor->offset_mps, 2.9 * kKph, 1e-15);
}

TEST(UncertaintyInputs, DistributionForms) {
  const Scenario s = parse_scenario(base(R"([uncertainty]
trials = 5000
[[uncertainty.inputs]]
target = "impact.heading_2_in_1"
distribution = "normal"
sigma = "2 deg"
[[uncertainty.inputs]]
target = "vehicles.van.mass"
distribution = "triangular"
plus_minus_percent = 5
[[uncertainty.inputs]]
target = "vehicles.car.edrs.A.position"
distribution = "triangular"
range = [["-1 in", "3 in"], ["0 in", "0.5 in"]]
axes = "module"
[[uncertainty.inputs]]
target = "impact.restitution"
distribution = "uniform"
range = [-0.1, 0.05]
[[uncertainty.inputs]]
target = "vehicles.car.yaw_inertia"
distribution = "normal"
sigma_percent = 3
truncate = 2.5
[uncertainty.corridor]
model = "custom"
threshold = "4 kph"
offset = "2 kph"
lower_percent = 5
upper_percent = 20
components = "longitudinal"
)"),
                                    "t.toml");
  const UncertaintySpec& u = *s.uncertainty;
  EXPECT_EQ(*u.trials, 5000u);
  ASSERT_EQ(u.inputs.size(), 5u);
  EXPECT_EQ(u.inputs[0].distribution, DistributionKind::Normal);
  EXPECT_NEAR(u.inputs[0].sigma[0], 2 * kDeg, 1e-15);
  EXPECT_EQ(u.inputs[0].truncate_sigma, 4.0);  // the documented default
  EXPECT_NEAR(u.inputs[0].hi[0], 8 * kDeg, 1e-15);
  EXPECT_EQ(u.inputs[1].kind, UncertainTarget::Mass);
  EXPECT_TRUE(u.inputs[1].relative);
  EXPECT_NEAR(u.inputs[1].lo[0], -0.05, 1e-15);
  EXPECT_EQ(u.inputs[2].axes, EdrAxes::Module);
  EXPECT_NEAR(u.inputs[2].lo[0], -kIn, 1e-15);
  EXPECT_NEAR(u.inputs[2].hi[0], 3 * kIn, 1e-15);
  EXPECT_NEAR(u.inputs[2].hi[1], 0.5 * kIn, 1e-15);
  EXPECT_NEAR(u.inputs[3].lo[0], -0.1, 1e-15);
  EXPECT_NEAR(u.inputs[3].hi[0], 0.05, 1e-15);
  EXPECT_NEAR(u.inputs[4].sigma[0], 0.03, 1e-15);
  EXPECT_EQ(u.inputs[4].truncate_sigma, 2.5);
  EXPECT_EQ(u.corridor->model, CorridorModel::Custom);
  EXPECT_NEAR(u.corridor->threshold_mps, 4 * kKph, 1e-15);
  EXPECT_NEAR(u.corridor->upper_fraction, 0.20, 1e-15);
  EXPECT_EQ(u.corridor->components, CorridorComponents::Longitudinal);
}

TEST(UncertaintyInputs, Errors) {
  // Unknown keys, in each table.
  {
    const std::string t = base("[uncertainty]\ntrails = 10\n");
    expect_error_at(t, "trails", "uncertainty.trails", {"unknown key", "did you mean \"trials\""});
  }
  {
    const std::string t =
        base(input("target = \"impact.restitution\"\ndistribution = \"uniform\"\nplus_minus = 0.1\nplusminus = 0.1\n"));
    expect_error_at(t, "plusminus", "uncertainty.inputs[0].plusminus", {"unknown key", "did you mean \"plus_minus\""});
  }
  // Trials: type and limit, with the limit in the message.
  {
    const std::string t = base("[uncertainty]\ntrials = 2000000000\n");
    expect_error_at(t, "trials", "uncertainty.trials", {"1000000000"});
    const std::string f = base("[uncertainty]\ntrials = 1e5\n");
    expect_error_at(f, "trials", "uncertainty.trials", {"integer"});
    const std::string z = base("[uncertainty]\ntrials = 0\n");
    expect_error_at(z, "trials", "uncertainty.trials", {"from 1 to"});
  }
  // Targets: unknown, with a suggestion; unknown vehicle and EDR ids; a vehicle outside the impact.
  {
    const std::string t = base(input("target = \"impact.restitutio\"\ndistribution = \"uniform\"\nplus_minus = 0.1\n"));
    expect_error_at(t, "target", "uncertainty.inputs[0].target",
                 {"unknown target", "did you mean \"impact.restitution\""});
    const std::string v =
        base(input("target = \"vehicles.cra.mass\"\ndistribution = \"uniform\"\nplus_minus = \"1 kg\"\n"));
    expect_error_at(v, "target", "uncertainty.inputs[0].target", {"unknown vehicle \"cra\"", "did you mean \"car\""});
    const std::string e =
        base(input("target = \"vehicles.car.edrs.B.position\"\ndistribution = \"uniform\"\nplus_minus = [\"1 in\", \"1 "
                   "in\"]\naxes = \"vehicle\"\n"));
    expect_error_at(e, "target", "uncertainty.inputs[0].target", {"no EDR \"B\"", "\"A\", \"N\""});
    const std::string b = base(
        input("target = \"vehicles.bystander.yaw_inertia\"\ndistribution = \"uniform\"\nplus_minus_percent = 5\n"));
    expect_error_at(b, "target", "uncertainty.inputs[0].target", {"not in the impact"});
  }
  // Units and dimension per target.
  {
    const std::string t =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\nplus_minus = \"5 ft\"\n"));
    expect_error_at(t, "plus_minus", "uncertainty.inputs[0].plus_minus", {"wrong dimension"});
    const std::string n =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\nplus_minus = 5\n"));
    expect_error_at(n, "plus_minus", "uncertainty.inputs[0].plus_minus", {"missing unit"});
    const std::string r =
        base(input("target = \"impact.restitution\"\ndistribution = \"uniform\"\nplus_minus = \"0.1 m\"\n"));
    expect_error_at(r, "plus_minus", "uncertainty.inputs[0].plus_minus", {"bare number"});
    const std::string v =
        base(input("target = \"impact.centroid_1\"\ndistribution = \"uniform\"\nplus_minus = \"4 in\"\n"));
    expect_error_at(v, "plus_minus", "uncertainty.inputs[0].plus_minus", {"2-vector", "[x, y]"});
    const std::string s =
        base(input("target = \"impact.restitution\"\ndistribution = \"uniform\"\nplus_minus = [0.1, 0.1]\n"));
    expect_error_at(s, "plus_minus", "uncertainty.inputs[0].plus_minus", {"scalar"});
    const std::string e =
        base(input("target = \"vehicles.car.edrs.A.position\"\ndistribution = \"uniform\"\nplus_minus = [\"4 in\", \"2 "
                   "deg\"]\naxes = \"vehicle\"\n"));
    expect_error_at(e, "plus_minus", "uncertainty.inputs[0].plus_minus[1]", {"wrong dimension"});
  }
  // Percentages only for inertias and masses (restitution's ± is absolute).
  {
    const std::string t =
        base(input("target = \"impact.restitution\"\ndistribution = \"uniform\"\nplus_minus_percent = 10\n"));
    expect_error_at(t, "plus_minus_percent", "uncertainty.inputs[0].plus_minus_percent",
                 {"only read for a yaw inertia or a mass", "absolute"});
    const std::string p =
        base(input("target = \"vehicles.car.yaw_inertia\"\ndistribution = \"uniform\"\nplus_minus_percent = 120\n"));
    expect_error_at(p, "plus_minus_percent", "uncertainty.inputs[0].plus_minus_percent", {"[0, 100)"});
  }
  // Negative widths and bad ranges.
  {
    const std::string t =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\nplus_minus = \"-5 deg\"\n"));
    expect_error_at(t, "plus_minus", "uncertainty.inputs[0].plus_minus", {"zero or positive"});
    const std::string s =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"normal\"\nsigma = \"-1 deg\"\n"));
    expect_error_at(s, "sigma", "uncertainty.inputs[0].sigma", {"zero or positive"});
    const std::string b = base(
        input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\nrange = [\"2 deg\", \"-2 deg\"]\n"));
    expect_error_at(b, "range", "uncertainty.inputs[0].range", {"backwards"});
    const std::string z =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\nrange = [\"1 deg\", \"2 deg\"]\n"));
    expect_error_at(z, "range", "uncertainty.inputs[0].range", {"does not contain the best value"});
    const std::string v =
        base(input("target = \"impact.centroid_2\"\ndistribution = \"uniform\"\nrange = [\"-1 ft\", \"0 ft\"]\n"));
    expect_error_at(v, "range", "uncertainty.inputs[0].range", {"one [low, high] per component"});
  }
  // Width keys that do not fit the distribution, or none, or two.
  {
    const std::string t =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"normal\"\nplus_minus = \"5 deg\"\n"));
    expect_error_at(t, "plus_minus", "uncertainty.inputs[0].plus_minus", {"give sigma"});
    const std::string m = base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\n"));
    expect_error_at(m, "[[uncertainty.inputs]]", "uncertainty.inputs[0]", {"missing width"});
    const std::string two =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"uniform\"\nplus_minus = \"5 deg\"\nrange = "
                   "[\"-1 deg\", \"0 deg\"]\n"));
    expect_error_at(two, "range", "uncertainty.inputs[0].range", {"more than one width"});
    const std::string tr = base(
        input("target = \"impact.heading_2_in_1\"\ndistribution = \"normal\"\nsigma = \"1 deg\"\ntruncate = 0.5\n"));
    expect_error_at(tr, "truncate", "uncertainty.inputs[0].truncate", {"[1, 10]"});
    const std::string d =
        base(input("target = \"impact.heading_2_in_1\"\ndistribution = \"lognormal\"\nplus_minus = \"5 deg\"\n"));
    expect_error_at(d, "distribution", "uncertainty.inputs[0].distribution", {"\"uniform\", \"normal\", \"triangular\""});
  }
  // Axes: required for an EDR position, refused elsewhere; "module" needs the mounting yaw.
  {
    const std::string t = base(input(
        "target = \"vehicles.car.edrs.A.position\"\ndistribution = \"uniform\"\nplus_minus = [\"4 in\", \"2 in\"]\n"));
    expect_error_at(t, "[[uncertainty.inputs]]", "uncertainty.inputs[0].axes", {"missing required key \"axes\""});
    const std::string n =
        base(input("target = \"vehicles.car.edrs.N.position\"\ndistribution = \"uniform\"\nplus_minus = [\"4 in\", \"2 "
                   "in\"]\naxes = \"module\"\n"));
    expect_error_at(n, "axes = \"module\"", "uncertainty.inputs[0].axes", {"mounting_yaw"});
    const std::string r = base(input(
        "target = \"impact.restitution\"\ndistribution = \"uniform\"\nplus_minus = 0.1\naxes = \"vehicle\" # here\n"));
    expect_error_at(r, "axes = \"vehicle\" # here", "uncertainty.inputs[0].axes", {"only read for an EDR position"});
  }
  // Duplicate targets name the first one's line.
  {
    const std::string one = "target = \"impact.restitution\"\ndistribution = \"uniform\"\nplus_minus = 0.1\n";
    const std::string t = base(input(one) +
                               "[[uncertainty.inputs]]\ntarget = \"impact.restitution\" # again\ndistribution = "
                               "\"uniform\"\nplus_minus = 0.05\n");
    expect_error_at(t, "target = \"impact.restitution\" # again", "uncertainty.inputs[1].target",
                 {"duplicate target", "line " + std::to_string(line_of(t, "[[uncertainty.inputs]]"))});
  }
  // The corridor.
  {
    const std::string t = base("[uncertainty]\n[uncertainty.corridor]\nmodel = \"paper\"\nthreshold = \"3 kph\"\n");
    expect_error_at(t, "threshold", "uncertainty.corridor.threshold", {"fixed by model = \"paper\""});
    const std::string c = base(
        "[uncertainty]\n[uncertainty.corridor]\nmodel = \"custom\"\nthreshold = \"3 kph\"\noffset = \"2 "
        "kph\"\nlower_percent = 10\n");
    expect_error_at(c, "[uncertainty.corridor]", "uncertainty.corridor.upper_percent", {"missing required key"});
    const std::string u = base(
        "[uncertainty]\n[uncertainty.corridor]\nmodel = \"custom\"\nthreshold = 3\noffset = \"2 kph\"\nlower_percent = "
        "10\nupper_percent = 17\n");
    expect_error_at(u, "threshold", "uncertainty.corridor.threshold", {"missing unit"});
    const std::string n = base("[uncertainty]\n[uncertainty.corridor]\nmodel = \"none\"\ncomponents = \"both\"\n");
    expect_error_at(n, "components", "uncertainty.corridor.components", {"not read with model = \"none\""});
    const std::string k = base("[uncertainty]\n[uncertainty.corridor]\nmodel = \"paper\"\ncomponents = \"lateral\"\n");
    expect_error_at(k, "components", "uncertainty.corridor.components", {"\"both\", \"longitudinal\""});
  }
}

// The mirror image reflects the y offsets and the relative heading's: an involution.
TEST(UncertaintyInputs, Mirrored) {
  const Scenario s = parse_scenario(base(R"([uncertainty]
[[uncertainty.inputs]]
target = "impact.heading_2_in_1"
distribution = "uniform"
range = ["-1 deg", "3 deg"]
[[uncertainty.inputs]]
target = "impact.centroid_1"
distribution = "uniform"
range = [["-1 in", "2 in"], ["-0.5 in", "1.5 in"]]
)"),
                                    "t.toml");
  const Scenario m = mirrored(s);
  EXPECT_DOUBLE_EQ(m.uncertainty->inputs[0].lo[0], -3 * kDeg);
  EXPECT_DOUBLE_EQ(m.uncertainty->inputs[0].hi[0], 1 * kDeg);
  EXPECT_DOUBLE_EQ(m.uncertainty->inputs[1].lo[0], -1 * kIn);  // x unchanged
  EXPECT_DOUBLE_EQ(m.uncertainty->inputs[1].lo[1], -1.5 * kIn);
  EXPECT_DOUBLE_EQ(m.uncertainty->inputs[1].hi[1], 0.5 * kIn);
  const Scenario mm = mirrored(m);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(mm.uncertainty->inputs[i].lo, s.uncertainty->inputs[i].lo);
    EXPECT_EQ(mm.uncertainty->inputs[i].hi, s.uncertainty->inputs[i].hi);
  }
}

TEST(UncertaintyInputs, CorridorFile) {
  const std::string path = std::string(CRASHFIT_BINARY_DIR) + "/uncertainty_inputs_test_corridor.toml";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("model = \"custom\"\nthreshold = \"5 kph\"\noffset = \"3 kph\"\nlower_percent = 8\nupper_percent = 15\n",
               f);
    std::fclose(f);
  }
  const CorridorSpec c = load_corridor_file(path);
  EXPECT_EQ(c.model, CorridorModel::Custom);
  EXPECT_NEAR(c.threshold_mps, 5 * kKph, 1e-15);
  EXPECT_NEAR(c.lower_fraction, 0.08, 1e-15);
  EXPECT_EQ(c.where.file, path);
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs("model = \"custom\"\nthreshold = \"5 kph\"\n", f);
    std::fclose(f);
  }
  try {
    (void)load_corridor_file(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().key, "offset");
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  std::remove(path.c_str());
  EXPECT_THROW((void)load_corridor_file(path), InputError);
}

}  // namespace scenario_uncertainty_test
}  // namespace crashfit::scenario
