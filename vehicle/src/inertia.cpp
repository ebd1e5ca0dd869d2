#include "vehicle/inertia.h"

namespace crashfit::vehicle {

double macinnis_yaw_inertia(double mass_kg, double length_m, double wheelbase_m) {
  return 0.1478 * mass_kg * length_m * wheelbase_m;
}

YawInertia yaw_inertia(const scenario::VehicleSpec& v) {
  if (v.yaw_inertia_kgm2) return {*v.yaw_inertia_kgm2, InertiaSource::Given};
  return {macinnis_yaw_inertia(v.mass_kg, v.length_m, v.wheelbase_m), InertiaSource::MacInnisEstimate};
}

std::string_view describe(InertiaSource source) {
  switch (source) {
    case InertiaSource::Given:
      return "given";
    case InertiaSource::MacInnisEstimate:
      return "estimated (MacInnis et al., SAE 970951: I = 0.1478*m*OL*WB)";
  }
  return "";
}

}  // namespace crashfit::vehicle
