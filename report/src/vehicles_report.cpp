#include "report/vehicles_report.h"

#include <array>
#include <cstdio>

#include "geom/frames.h"
#include "report/table.h"

namespace crashfit::report {

namespace {

using units::Dimension;

std::string measured(const std::optional<double>& si, Dimension d, units::DisplaySystem sys, int decimals) {
  if (!si) return "-";
  return fixed(units::from_si(*si, units::display_unit(d, sys)), decimals);
}

nlohmann::json optional_json(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }

// "+20.28 %"
std::string percent(double fraction) {
  std::array<char, 32> buf{};
  std::snprintf(buf.data(), buf.size(), "%+.2f %%", 100.0 * fraction);
  return buf.data();
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

nlohmann::json error_json(const vehicle::EstimateError& e) {
  return {{"group", e.group}, {"entries", e.entries}, {"vehicles", e.vehicles}, {"bias", e.bias},
          {"sd", e.sd},       {"rms", e.rms},         {"worst", e.worst},       {"worst_id", e.worst_id}};
}

}  // namespace

std::string vehicles_table(const specs::SpecTable& table, const std::vector<const specs::SpecEntry*>& entries,
                           units::DisplaySystem sys) {
  const std::string L(units::display_unit(Dimension::Length, sys)), W(units::display_unit(Dimension::Force, sys)),
      I(units::display_unit(Dimension::YawInertia, sys));
  std::string out = "crashfit vehicles: " + table.source + "; " + table.file + "\n";
  out += std::to_string(entries.size()) + " of " + std::to_string(table.entries.size()) +
         " entries. Rows of one vehicle at other loads are distinct entries; `spec = \"<id>\"` in [[vehicles]] takes one's "
         "values (docs/scenario-format.md, \"Vehicle specifications\"). \"-\": not measured.\n\n";
  if (entries.empty()) return out;
  Table t{{"id", "year", "vehicle", "body", "load", "weight (" + W + ")", "length (" + L + ")", "wheelbase (" + L + ")",
           "CG behind front axle (" + L + ")", "CG height (" + L + ")", "track front/rear (" + L + ")", "yaw inertia (" + I + ")",
           "comment"},
          {},
          {false, true, false, false, false, true, true, true, true, true, true, true, false}};
  for (const specs::SpecEntry* e : entries) {
    const std::optional<double> weight = e->mass_kg ? std::optional(*e->mass_kg * geom::kStandardGravity_mps2) : std::nullopt;
    t.rows.push_back({e->id, std::to_string(e->model_year), e->vehicle, e->body_type, specs::load_text(*e),
                      measured(weight, Dimension::Force, sys, 0), measured(e->length_m, Dimension::Length, sys, 2),
                      measured(e->wheelbase_m, Dimension::Length, sys, 2), measured(e->cg_to_front_axle_m, Dimension::Length, sys, 2),
                      measured(e->cg_height_m, Dimension::Length, sys, 2),
                      measured(e->track_front_m, Dimension::Length, sys, 2) + "/" + measured(e->track_rear_m, Dimension::Length, sys, 2),
                      measured(e->yaw_inertia_kgm2, Dimension::YawInertia, sys, 1), e->comment});
  }
  return out + render(t);
}

nlohmann::json vehicles_json(const specs::SpecTable& table, const std::vector<const specs::SpecEntry*>& entries,
                             const std::string& version) {
  using nlohmann::json;
  json list = json::array();
  for (const specs::SpecEntry* e : entries) {
    list.push_back({{"id", e->id},
                    {"vehicle_no", e->vehicle_no},
                    {"model_year", e->model_year},
                    {"vehicle", e->vehicle},
                    {"body_type", e->body_type},
                    {"ipmd_version", e->ipmd_version},
                    {"occupants", e->occupants ? json(*e->occupants) : json(nullptr)},
                    {"ballast", e->ballast},
                    {"ballast_kg", e->ballast_N ? json(*e->ballast_N / geom::kStandardGravity_mps2) : json(nullptr)},
                    {"load", specs::load_text(*e)},
                    {"drive_axle", e->drive_axle},
                    {"mass_kg", optional_json(e->mass_kg)},
                    {"wheelbase_m", optional_json(e->wheelbase_m)},
                    {"track_front_m", optional_json(e->track_front_m)},
                    {"track_rear_m", optional_json(e->track_rear_m)},
                    {"roof_height_m", optional_json(e->roof_height_m)},
                    {"length_m", optional_json(e->length_m)},
                    {"cg_to_front_axle_m", optional_json(e->cg_to_front_axle_m)},
                    {"cg_height_m", optional_json(e->cg_height_m)},
                    {"pitch_inertia_kgm2", optional_json(e->pitch_inertia_kgm2)},
                    {"roll_inertia_kgm2", optional_json(e->roll_inertia_kgm2)},
                    {"yaw_inertia_kgm2", optional_json(e->yaw_inertia_kgm2)},
                    {"vin", e->vin},
                    {"test_date", e->test_date},
                    {"comment", e->comment},
                    {"line", e->where.line}});
  }
  return {{"crashfit_version", version}, {"source", table.source}, {"table", table.file},
          {"table_entries", table.entries.size()}, {"entries", list}};
}

std::string inertia_accuracy_table(const vehicle::InertiaAccuracy& a) {
  std::string out = "How good is yaw_inertia = \"estimate\"? I = 0.1478*m*OL*WB (MacInnis et al., SAE 970951) against the\n"
                    "measured yaw inertias of " + a.source + ":\nrelative error e = (I_estimate - I)/I over every entry "
                    "with mass, length, wheelbase and yaw inertia.\n\n";
  Table t{{"body type", "entries", "vehicles", "bias", "SD", "RMS", "worst", "worst entry"}, {},
          {false, true, true, true, true, true, true, false}};
  auto row = [&](const std::string& name, const vehicle::EstimateError& e) {
    t.rows.push_back({name, std::to_string(e.entries), std::to_string(e.vehicles), percent(e.bias), percent(e.sd).substr(1),
                      percent(e.rms).substr(1), percent(e.worst), e.worst_id});
  };
  row("all", a.overall);
  for (const auto& e : a.by_body_type) row(e.group, e);
  out += render(t);
  out += "\nFitted estimates: least squares of e on a random half of the vehicles (split by VIN, seed " +
         std::to_string(a.seed) + "; " + std::to_string(a.fit_entries) + " entries that also give the CG position, " +
         std::to_string(a.train_vehicles) + " vehicles to fit, " + std::to_string(a.test_vehicles) +
         " held out), with their error on the held-out half.\n\n";
  Table f{{"estimate", "formula", "coefficients", "fit bias", "fit SD", "held-out bias", "held-out SD", "held-out worst"}, {},
          {false, false, false, true, true, true, true, true}};
  f.rows.push_back({"MacInnis", "I = 0.1478*m*OL*WB", "", "", "", percent(a.macinnis_test.bias),
                    percent(a.macinnis_test.sd).substr(1), percent(a.macinnis_test.worst)});
  for (const auto& m : a.fitted) {
    std::string coefficients;
    for (std::size_t i = 0; i < m.coefficients.size(); ++i) {
      std::array<char, 64> buf{};
      std::snprintf(buf.data(), buf.size(), "%s = %.4g", m.coefficient_names[i].c_str(), m.coefficients[i]);
      coefficients += (coefficients.empty() ? "" : ", ") + std::string(buf.data());
    }
    f.rows.push_back({m.name, m.formula, coefficients, percent(m.train.bias), percent(m.train.sd).substr(1), percent(m.test.bias),
                      percent(m.test.sd).substr(1), percent(m.test.worst)});
  }
  out += render(f);
  out += "\nm mass, OL overall length, WB wheelbase, a CG behind the front axle, b = WB - a; body classes: pickup (PU), van (VN),\n"
         "MPV (MP), car (every other body type). docs/validation.md, \"How good is 'estimate'?\".\n";
  return out;
}

nlohmann::json inertia_accuracy_json(const vehicle::InertiaAccuracy& a, const std::string& version) {
  using nlohmann::json;
  json by_type = json::array();
  for (const auto& e : a.by_body_type) by_type.push_back(error_json(e));
  json fitted = json::array();
  for (const auto& m : a.fitted) {
    json coefficients = json::object();
    for (std::size_t i = 0; i < m.coefficients.size(); ++i) coefficients[m.coefficient_names[i]] = m.coefficients[i];
    fitted.push_back({{"name", m.name}, {"formula", m.formula}, {"coefficients", coefficients},
                      {"train", error_json(m.train)}, {"test", error_json(m.test)}});
  }
  return {{"crashfit_version", version},     {"source", a.source},
          {"estimate", "I = 0.1478*m*OL*WB (MacInnis et al., SAE 970951)"},
          {"overall", error_json(a.overall)}, {"by_body_type", by_type},
          {"split", {{"seed", a.seed}, {"entries", a.fit_entries}, {"train_vehicles", a.train_vehicles},
                     {"test_vehicles", a.test_vehicles}}},
          {"macinnis_test", error_json(a.macinnis_test)}, {"fitted", fitted}};
}

std::string spec_provenance_text(const scenario::VehicleSpec& v) {
  if (!v.spec) return "";
  const scenario::SpecProvenance& p = *v.spec;
  std::string out = "spec " + p.id + " (" + p.entry + ") of " + p.source + ", " + p.table + ": " +
                    (p.from_entry.empty() ? std::string("nothing") : joined(p.from_entry)) + " from the entry";
  if (!p.from_file.empty()) out += "; " + joined(p.from_file) + " from the file in place of the entry's";
  return out;
}

nlohmann::json spec_provenance_json(const scenario::VehicleSpec& v) {
  if (!v.spec) return nullptr;
  const scenario::SpecProvenance& p = *v.spec;
  return {{"id", p.id},          {"entry", p.entry}, {"source", p.source}, {"table", p.table},
          {"from_entry", p.from_entry}, {"from_file", p.from_file}};
}

}  // namespace crashfit::report
