#pragma once
// Yaw inertia of a vehicle: as documented, or estimated when the file asks for an estimate.
#include <string_view>

#include "scenario/scenario.h"

namespace crashfit::vehicle {

enum class InertiaSource {
  Given,             // the scenario gives the value
  MacInnisEstimate,  // I = 0.1478·m·OL·WB (MacInnis, Cliff & Ising, SAE 970951)
};

struct YawInertia {
  double value_kgm2 = 0.0;
  InertiaSource source = InertiaSource::Given;
};

// The measured accuracy of the estimate: the relative error (I_estimate − I)/I over the 246 entries
// of the NHTSA Light Vehicle Inertial Parameter Database (Heydinger et al., SAE 1999-01-1336;
// data/nhtsa-inertia.csv) that give mass, length, wheelbase and yaw inertia has mean −0.24 % and
// standard deviation 7.86 % (docs/validation.md, "How good is 'estimate'?";
// tests/vehicle_inertia_accuracy_test.cpp recomputes both from the data). The standard deviation is
// the default uncertainty of an estimated yaw inertia (the Monte Carlo's, and the posterior's prior).
inline constexpr double kMacInnisRelativeBias = -0.0024;
inline constexpr double kMacInnisRelativeSd = 0.0786;

// MacInnis, Cliff & Ising (SAE 970951), the regression the paper's Appendix 2 uses:
// I = 0.1478·m·OL·WB. The coefficient is dimensionless, so the formula holds in any consistent
// unit system (the paper evaluates it in slug and ft).
double macinnis_yaw_inertia(double mass_kg, double length_m, double wheelbase_m);

// The vehicle's yaw inertia and where it came from.
YawInertia yaw_inertia(const scenario::VehicleSpec& v);

// "given" or "estimated (MacInnis et al., SAE 970951: I = 0.1478·m·OL·WB)".
std::string_view describe(InertiaSource source);

}  // namespace crashfit::vehicle
