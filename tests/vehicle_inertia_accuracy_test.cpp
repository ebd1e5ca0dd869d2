// How good is yaw_inertia = "estimate"? The error table of docs/validation.md, recomputed from the
// bundled NHTSA data, and the closed forms the statistics must meet on synthetic tables.
#include "vehicle/inertia_accuracy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "vehicle/inertia.h"

namespace crashfit::vehicle {
namespace vehicle_inertia_accuracy_test {

const EstimateError& body(const InertiaAccuracy& a, const std::string& type) {
  for (const auto& e : a.by_body_type) {
    if (e.group == type) return e;
  }
  throw std::runtime_error("no body type " + type);
}

const FittedEstimate& model(const InertiaAccuracy& a, const std::string& name) {
  for (const auto& m : a.fitted) {
    if (m.name == name) return m;
  }
  throw std::runtime_error("no model " + name);
}

// The figures of docs/validation.md. Each was also computed by an independent script (Python, from
// the source CSV, with its own split and least squares); the tolerances are the printed rounding.
TEST(InertiaAccuracy, NhtsaErrorTable) {
  const InertiaAccuracy a = inertia_accuracy(specs::nhtsa_table(), inertia_accuracy_defaults());
  EXPECT_EQ(a.overall.entries, 246);
  EXPECT_EQ(a.overall.vehicles, 165);
  EXPECT_NEAR(a.overall.bias, -0.00240, 0.00001);  // measured -0.240 %
  EXPECT_NEAR(a.overall.sd, 0.07858, 0.00001);     // measured 7.858 %
  EXPECT_NEAR(a.overall.rms, 0.07846, 0.00001);    // measured 7.846 %
  EXPECT_NEAR(a.overall.worst, 0.20281, 0.00001);  // measured +20.281 %: 1991 GMC Sierra SLE 1500, 3 occupants
  EXPECT_EQ(a.overall.worst_id, "V327B");
  // The estimate has no bias overall but one of opposite sign for pickups and MPVs: it overestimates
  // pickups (long wheelbase, light empty bed) and underestimates MPVs (SUVs: short, heavy, high).
  ASSERT_EQ(a.by_body_type.size(), 9u);
  EXPECT_EQ(body(a, "PU").entries, 50);
  EXPECT_NEAR(body(a, "PU").bias, 0.06984, 0.00001);   // measured +6.984 %
  EXPECT_NEAR(body(a, "PU").sd, 0.06247, 0.00001);     // measured 6.247 %
  EXPECT_EQ(body(a, "MP").entries, 56);
  EXPECT_NEAR(body(a, "MP").bias, -0.06990, 0.00001);  // measured -6.990 %
  EXPECT_NEAR(body(a, "MP").sd, 0.07328, 0.00001);     // measured 7.328 %
  EXPECT_EQ(body(a, "4S").entries, 51);
  EXPECT_NEAR(body(a, "4S").bias, 0.03135, 0.00001);   // measured +3.135 %
  EXPECT_NEAR(body(a, "4S").sd, 0.04678, 0.00001);     // measured 4.678 %
  EXPECT_NEAR(body(a, "VN").bias, -0.03085, 0.00001);  // measured -3.085 %
  // The named constants are these figures, rounded.
  EXPECT_NEAR(kMacInnisRelativeSd, a.overall.sd, 0.00005);
  EXPECT_NEAR(kMacInnisRelativeBias, a.overall.bias, 0.00005);
}

TEST(InertiaAccuracy, NhtsaHeldOutHalf) {
  const InertiaAccuracy a = inertia_accuracy(specs::nhtsa_table(), inertia_accuracy_defaults());
  EXPECT_EQ(a.seed, 1336u);
  EXPECT_EQ(a.fit_entries, 245);  // one entry (V252B) has no CG position
  EXPECT_EQ(a.train_vehicles, 82);
  EXPECT_EQ(a.test_vehicles, 83);
  EXPECT_EQ(a.macinnis_test.entries, 134);
  EXPECT_NEAR(a.macinnis_test.sd, 0.07982, 0.00001);  // measured 7.982 %
  // MacInnis's own coefficient refitted: 0.1463 on the training half, within 1.1 % of the
  // published 0.1478 (SAE 970951).
  const FittedEstimate& refit = model(a, "refit");
  EXPECT_NEAR(refit.coefficients[0], 0.14626, 0.00001);  // measured 0.146264
  EXPECT_NEAR(refit.test.sd, 0.07899, 0.00001);          // measured 7.899 %: no better than 0.1478
  EXPECT_NEAR(model(a, "linear").test.sd, 0.07487, 0.00001);  // measured 7.487 %
  EXPECT_NEAR(model(a, "cg").test.sd, 0.07681, 0.00001);      // measured 7.681 %
  // One coefficient per body class: the held-out spread falls from 7.98 % to 6.36 %.
  const FittedEstimate& by_class = model(a, "body_class");
  ASSERT_EQ(by_class.coefficients.size(), 4u);  // car, pickup, van, MPV
  EXPECT_NEAR(by_class.coefficients[0], 0.14628, 0.00001);  // measured 0.146278
  EXPECT_NEAR(by_class.coefficients[1], 0.13688, 0.00001);  // measured 0.136881
  EXPECT_NEAR(by_class.coefficients[2], 0.15359, 0.00001);  // measured 0.153593
  EXPECT_NEAR(by_class.coefficients[3], 0.15408, 0.00001);  // measured 0.154076
  EXPECT_NEAR(by_class.test.bias, -0.01201, 0.00001);        // measured -1.201 %
  EXPECT_NEAR(by_class.test.sd, 0.06355, 0.00001);           // measured 6.355 %
  EXPECT_LT(by_class.test.sd, a.macinnis_test.sd);
}

specs::SpecEntry synthetic(const std::string& id, const std::string& body, double m, double ol, double wb, double a, double i) {
  specs::SpecEntry e;
  e.id = id;
  e.vehicle = "Test " + id;
  e.vin = "VIN" + id;
  e.model_year = 2000;
  e.body_type = body;
  e.mass_kg = m;
  e.length_m = ol;
  e.wheelbase_m = wb;
  e.cg_to_front_axle_m = a;
  e.yaw_inertia_kgm2 = i;
  return e;
}

// On a table whose inertias are exactly the estimate times k, every error is k⁻¹ − 1 with no
// spread, and every fitted estimate recovers the exact law (c = 0.1478·k, no intercept).
TEST(InertiaAccuracy, ClosedFormOnAnExactTable) {
  specs::SpecTable t;
  t.source = "synthetic";
  const double k = 1.25;
  for (int i = 0; i < 12; ++i) {
    const double m = 900 + 150 * i, ol = 4.0 + 0.1 * i, wb = 2.4 + 0.05 * i, a = wb * (0.35 + 0.02 * i);
    const std::string body = i % 4 == 0 ? "PU" : i % 4 == 1 ? "VN" : i % 4 == 2 ? "MP" : "4S";
    t.entries.push_back(synthetic(std::to_string(i), body, m, ol, wb, a, k * macinnis_yaw_inertia(m, ol, wb)));
  }
  const InertiaAccuracy r = inertia_accuracy(t, inertia_accuracy_defaults());
  EXPECT_NEAR(r.overall.bias, 1.0 / k - 1.0, 1e-14);
  EXPECT_NEAR(r.overall.sd, 0.0, 1e-14);
  EXPECT_EQ(r.overall.vehicles, 12);
  EXPECT_EQ(r.train_vehicles + r.test_vehicles, 12);
  EXPECT_NEAR(model(r, "refit").coefficients[0], 0.1478 * k, 1e-12);
  EXPECT_NEAR(model(r, "refit").test.sd, 0.0, 1e-12);
  EXPECT_NEAR(model(r, "linear").coefficients[0], 0.0, 1e-6);  // kg·m², against I of ~2000-6000
  EXPECT_NEAR(model(r, "linear").coefficients[1], 0.1478 * k, 1e-12);
  EXPECT_NEAR(model(r, "cg").coefficients[1], 0.0, 1e-12);
  for (double c : model(r, "body_class").coefficients) EXPECT_NEAR(c, 0.1478 * k, 1e-12);
}

// Two measurements of one vehicle (one VIN) land in the same half; a class with no training
// entry takes the refitted coefficient.
TEST(InertiaAccuracy, SplitKeepsAVehicleInOneHalf) {
  specs::SpecTable t;
  for (int i = 0; i < 10; ++i) {
    specs::SpecEntry e = synthetic(std::to_string(i), "4S", 1000 + 50 * i, 4.5, 2.6, 1.1, 2000 + 30 * i);
    e.vin = "VIN" + std::to_string(i / 2);  // pairs
    t.entries.push_back(e);
  }
  t.entries.push_back(synthetic("van", "VN", 2000, 4.8, 3.0, 1.3, 4300));
  t.entries.back().vin = "VIN0";  // with the first pair: a class only in one half
  const InertiaAccuracy r = inertia_accuracy(t, inertia_accuracy_defaults());
  EXPECT_EQ(r.train_vehicles + r.test_vehicles, 5);
  EXPECT_EQ(r.train_vehicles, 2);
  const int train = model(r, "refit").train.entries;
  EXPECT_EQ(train + model(r, "refit").test.entries, 11);
  ASSERT_TRUE(train == 4 || train == 5) << train;  // whole vehicles: 2 + 2, or VIN0's 3 + 2
  const FittedEstimate& by_class = model(r, "body_class");
  const double c = model(r, "refit").coefficients[0];
  EXPECT_DOUBLE_EQ(by_class.coefficients[1], c);  // no pickup, no MPV in the table
  EXPECT_DOUBLE_EQ(by_class.coefficients[3], c);
  if (train == 4) {
    EXPECT_DOUBLE_EQ(by_class.coefficients[2], c);  // the van is held out
  } else {
    EXPECT_NEAR(by_class.coefficients[2], 4300 / (2000 * 4.8 * 3.0), 1e-12);  // the only van fits exactly
  }
  EXPECT_TRUE(std::isfinite(by_class.test.sd));
}

TEST(InertiaAccuracy, TooFewEntriesIsInputError) {
  specs::SpecTable t;
  t.file = "tiny.csv";
  t.entries.push_back(synthetic("1", "4S", 1000, 4.5, 2.6, 1.1, 2000));
  EXPECT_THROW(inertia_accuracy(t, inertia_accuracy_defaults()), InputError);
}

}  // namespace vehicle_inertia_accuracy_test
}  // namespace crashfit::vehicle
