// [uncertainty] (scenario/uncertainty.h): the Monte Carlo inputs and the Δv corridor
// (docs/scenario-format.md), and a corridor file of `crashfit mc --corridor FILE`.
#include <cstdint>
#include <utility>

#include "scenario/names.h"
#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 4> kUncertaintyKeys = {"trials", "inputs", "corridor", "cuts"};
constexpr std::array<std::string_view, 10> kUncertainInputKeys = {
    "target", "distribution", "plus_minus", "plus_minus_percent", "range",
    "sigma",  "sigma_percent", "truncate",  "axes",               "basis"};
constexpr std::array<std::string_view, 6> kCorridorKeys = {"model",         "threshold",     "offset",
                                                           "lower_percent", "upper_percent", "components"};
constexpr double kMinTruncateSigma = 1.0;
constexpr double kMaxTruncateSigma = 10.0;


// What a target is: its kind, the vehicle and EDR it names, and the dimension of its offsets.
struct TargetInfo {
  UncertainTarget kind = UncertainTarget::Heading2In1;
  std::string vehicle;
  std::string edr;
  int components = 1;
  Dimension dimension = Dimension::Angle;
  const EdrSpec* edr_def = nullptr;
};

std::vector<std::string> split_dots(const std::string& s) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = s.find('.', start);
    parts.push_back(s.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

TargetInfo read_target(const Table& t, const Scenario& s, std::string& text) {
  text = req_string(t, "target", "impact.heading_2_in_1");
  const InputLocation where = key_location(t, "target");
  // Every target this scenario offers, for the message and the "did you mean".
  std::vector<std::string> valid;
  if (s.impact) {
    for (const char* k : {"impact.heading_2_in_1", "impact.restitution", "impact.centroid_1", "impact.centroid_2"}) {
      valid.push_back(k);
    }
    for (const VehicleSpec& v : s.vehicles) {
      if (v.id != s.impact->vehicle_1 && v.id != s.impact->vehicle_2) continue;
      valid.push_back("vehicles." + v.id + ".yaw_inertia");
      valid.push_back("vehicles." + v.id + ".mass");
      for (const EdrSpec& e : v.edrs) valid.push_back("vehicles." + v.id + ".edrs." + e.id + ".position");
    }
  }
  if (!s.impact) {
    fail(where, "target " + quote(text) +
                    ": the Monte Carlo perturbs the EDR correction, which needs an [impact] section; the "
                    "scenario has none");
  }
  if (s.impact->object) {
    fail(where, "target " + quote(text) + ": the Monte Carlo perturbs the paper's EDR correction, a model of two "
                    "vehicles, and this impact is with the fixed object " + s.impact->object->name);
  }
  const std::vector<std::string> parts = split_dots(text);
  TargetInfo info;
  auto unknown = [&]() {
    std::string message = "unknown target " + quote(text);
    const std::string suggestion = closest(text, valid);
    if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
    return message + (suggestion.empty() ? ". Targets of this scenario: " : " Targets of this scenario: ") + join_quoted(valid);
  };
  if (parts.size() == 2 && parts[0] == "impact") {
    if (parts[1] == "heading_2_in_1") {
      info.kind = UncertainTarget::Heading2In1;
      info.dimension = Dimension::Angle;
    } else if (parts[1] == "restitution") {
      info.kind = UncertainTarget::Restitution;
      info.dimension = Dimension::Dimensionless;
    } else if (parts[1] == "centroid_1" || parts[1] == "centroid_2") {
      info.kind = parts[1] == "centroid_1" ? UncertainTarget::Centroid1 : UncertainTarget::Centroid2;
      info.dimension = Dimension::Length;
      info.components = 2;
    } else {
      fail(where, unknown());
    }
    return info;
  }
  if (parts.size() < 3 || parts[0] != "vehicles") fail(where, unknown());
  const VehicleSpec* v = find_vehicle(s, parts[1]);
  if (v == nullptr) {
    std::vector<std::string> ids;
    for (const VehicleSpec& x : s.vehicles) ids.push_back(x.id);
    std::string message = "target " + quote(text) + " names an unknown vehicle " + quote(parts[1]) +
                          ": expected the id of a [[vehicles]] entry, one of " + join_quoted(ids);
    const std::string suggestion = closest(parts[1], ids);
    if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
    fail(where, message);
  }
  if (v->id != s.impact->vehicle_1 && v->id != s.impact->vehicle_2) {
    fail(where, "target " + quote(text) + ": vehicle " + quote(v->id) + " is not in the impact (impact.vehicle_1 = " +
                    quote(s.impact->vehicle_1) + ", impact.vehicle_2 = " + quote(s.impact->vehicle_2) +
                    "), so the correction does not use it");
  }
  info.vehicle = v->id;
  if (parts.size() == 3 && (parts[2] == "yaw_inertia" || parts[2] == "mass")) {
    info.kind = parts[2] == "mass" ? UncertainTarget::Mass : UncertainTarget::YawInertia;
    info.dimension = parts[2] == "mass" ? Dimension::Mass : Dimension::YawInertia;
    return info;
  }
  if (parts.size() == 5 && parts[2] == "edrs" && parts[4] == "position") {
    for (const EdrSpec& e : v->edrs) {
      if (e.id == parts[3]) info.edr_def = &e;
    }
    if (info.edr_def == nullptr) {
      std::vector<std::string> ids;
      for (const EdrSpec& e : v->edrs) ids.push_back(e.id);
      std::string message = "target " + quote(text) + ": vehicle " + quote(v->id) + " has no EDR " + quote(parts[3]);
      message += ids.empty() ? std::string(" (it has no [[vehicles.edrs]])") : "; its EDRs are " + join_quoted(ids);
      const std::string suggestion = closest(parts[3], ids);
      if (!suggestion.empty()) message += "; did you mean " + quote(suggestion) + "?";
      fail(where, message);
    }
    info.kind = UncertainTarget::EdrPosition;
    info.edr = parts[3];
    info.dimension = Dimension::Length;
    info.components = 2;
    return info;
  }
  fail(where, unknown());
}

std::string offset_example(const TargetInfo& info) {
  switch (info.dimension) {
    case Dimension::Angle: return "\"5 deg\"";
    case Dimension::Dimensionless: return "0.1";
    case Dimension::YawInertia: return "\"88 slug*ft^2\"";
    case Dimension::Mass: return "\"50 kg\"";
    default: break;
  }
  return "[\"4 in\", \"2 in\"]";
}


// One offset of the target's dimension: a quantity, or a bare number for restitution.
double offset_from(const toml::node& n, const InputLocation& where, Dimension d) {
  if (d == Dimension::Dimensionless) return bare_number_from(n, where, "0.1");
  return quantity_from(n, where, d).si;
}

// The values of a per-component key: a single value for a scalar target, an array [x, y] of
// values for a 2-vector. `each` reads one value.
template <class Each>
std::array<double, 2> per_component(const Table& t, std::string_view key, const TargetInfo& info,
                                    const std::string& target, const std::string& shape, Each each) {
  const toml::node* n = t.node->get(key);
  std::array<double, 2> out{0.0, 0.0};
  if (info.components == 1) {
    if (n->is_array()) {
      fail(key_location(t, key), "wrong type: target " + quote(target) + " is a scalar, so " + std::string(key) +
                                     " is one value such as " + shape + ", got an array");
    }
    out[0] = each(*n, key_location(t, key));
    return out;
  }
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 2) {
    fail(key_location(t, key), "wrong type: target " + quote(target) + " is a 2-vector, so " + std::string(key) +
                                   " gives one entry per component [x, y] such as " + shape + ", got " +
                                   (a == nullptr ? describe(*n) : "an array of " + std::to_string(a->size())));
  }
  for (std::size_t i = 0; i < 2; ++i) out[i] = each((*a)[i], element_location(t, (*a)[i], key, i));
  return out;
}

UncertainInput read_uncertain_input(const Table& t, const Scenario& s) {
  check_keys(t, kUncertainInputKeys);
  UncertainInput u;
  u.where = table_location(t);
  const TargetInfo info = read_target(t, s, u.target);
  u.kind = info.kind;
  u.vehicle = info.vehicle;
  u.edr = info.edr;
  u.components = info.components;
  u.distribution = req_enum(t, "distribution", kDistributionKinds);
  const std::string_view dist = name(u.distribution);
  const bool percent_ok = info.kind == UncertainTarget::YawInertia || info.kind == UncertainTarget::Mass;
  auto present = [&](std::string_view key) { return t.node->get(key) != nullptr; };
  auto refuse = [&](std::string_view key, const std::string& why) {
    if (present(key)) fail(key_location(t, key), std::string(key) + " " + why);
  };
  auto non_negative = [&](double x, const InputLocation& where, const toml::node& n, std::string_view what) {
    if (!(x >= 0.0)) fail(where, std::string(what) + " must be zero or positive (a width), got " + describe(n));
    return x;
  };
  auto percent = [&](std::string_view key) {
    if (!percent_ok) {
      fail(key_location(t, key),
           std::string(key) + " is only read for a yaw inertia or a mass (a relative uncertainty); target " +
               quote(u.target) + " takes " + (key == "sigma_percent" ? "sigma" : "plus_minus") + " = " +
               offset_example(info) +
               (info.kind == UncertainTarget::Restitution ? " (an absolute ± on ε: 15 % ± 10 % is 0.15 with plus_minus = 0.10)"
                                                          : ""));
    }
    const double p = bare_number_from(*t.node->get(key), key_location(t, key), "4.8");
    if (!(p >= 0.0 && p < 100.0)) {
      fail(key_location(t, key), std::string(key) + " must lie in [0, 100), got " + number_text(p));
    }
    return p / 100.0;
  };

  if (u.distribution == DistributionKind::Normal) {
    refuse("plus_minus", "is not read with distribution = \"normal\": give sigma (or sigma_percent)");
    refuse("plus_minus_percent", "is not read with distribution = \"normal\": give sigma_percent");
    refuse("range", "is not read with distribution = \"normal\": give sigma (or sigma_percent)");
    if (present("sigma") == present("sigma_percent")) {
      fail(present("sigma") ? key_location(t, "sigma_percent") : table_location(t),
           std::string(present("sigma") ? "both sigma and sigma_percent given" : "missing width") +
               ": a normal distribution needs exactly one of sigma (such as " + offset_example(info) +
               ") and sigma_percent (yaw inertia or mass only)");
    }
    if (present("sigma")) {
      u.sigma = per_component(t, "sigma", info, u.target, offset_example(info), [&](const toml::node& n, const InputLocation& w) {
        return non_negative(offset_from(n, w, info.dimension), w, n, "sigma");
      });
    } else {
      u.sigma[0] = percent("sigma_percent");
      u.relative = true;
    }
    u.truncate_sigma = kDefaultTruncateSigma;
    if (present("truncate")) {
      u.truncate_sigma = bare_number_from(*t.node->get("truncate"), key_location(t, "truncate"), "4");
      if (!(u.truncate_sigma >= kMinTruncateSigma && u.truncate_sigma <= kMaxTruncateSigma)) {
        fail(key_location(t, "truncate"), "truncate (in standard deviations) must lie in [1, 10], got " +
                                              number_text(u.truncate_sigma));
      }
    }
    for (int c = 0; c < u.components; ++c) {
      u.lo[static_cast<std::size_t>(c)] = -u.truncate_sigma * u.sigma[static_cast<std::size_t>(c)];
      u.hi[static_cast<std::size_t>(c)] = u.truncate_sigma * u.sigma[static_cast<std::size_t>(c)];
    }
  } else {
    const std::string d = "distribution = " + quote(dist);
    refuse("sigma", "is only read with distribution = \"normal\"; " + d + " takes plus_minus, plus_minus_percent or range");
    refuse("sigma_percent", "is only read with distribution = \"normal\"; " + d + " takes plus_minus_percent");
    refuse("truncate", "is only read with distribution = \"normal\"");
    const int given = int(present("plus_minus")) + int(present("plus_minus_percent")) + int(present("range"));
    if (given != 1) {
      fail(given == 0 ? table_location(t) : key_location(t, present("range") ? "range" : "plus_minus_percent"),
           std::string(given == 0 ? "missing width" : "more than one width given") + ": " + d +
               " needs exactly one of plus_minus (such as " + offset_example(info) +
               "), plus_minus_percent (yaw inertia or mass only) and range (offsets [low, high] from the best value)");
    }
    if (present("plus_minus")) {
      const auto pm = per_component(t, "plus_minus", info, u.target, offset_example(info),
                                    [&](const toml::node& n, const InputLocation& w) {
                                      return non_negative(offset_from(n, w, info.dimension), w, n, "plus_minus");
                                    });
      for (std::size_t c = 0; c < 2; ++c) {
        u.lo[c] = -pm[c];
        u.hi[c] = pm[c];
      }
    } else if (present("plus_minus_percent")) {
      const double p = percent("plus_minus_percent");
      u.lo[0] = -p;
      u.hi[0] = p;
      u.relative = true;
    } else {
      const std::string range_shape = info.components == 1
                                          ? (info.dimension == Dimension::Dimensionless ? "[-0.1, 0.05]" : "[\"-1 ft\", \"0 ft\"]")
                                          : "[[\"-1 ft\", \"0 ft\"], [\"0 ft\", \"0 ft\"]]";
      auto read_pair = [&](const toml::node& n, const InputLocation& w, std::size_t c) {
        const toml::array* a = n.as_array();
        if (a == nullptr || a->size() != 2) {
          fail(w, "wrong type: expected a range of offsets [low, high] from the best value (such as " + range_shape +
                      "), got " + (a == nullptr ? describe(n) : "an array of " + std::to_string(a->size())));
        }
        InputLocation w0 = w, w1 = w;
        w0.key += "[0]";
        w1.key += "[1]";
        w0.line = line_of((*a)[0]);
        w1.line = line_of((*a)[1]);
        u.lo[c] = offset_from((*a)[0], w0, info.dimension);
        u.hi[c] = offset_from((*a)[1], w1, info.dimension);
        if (!(u.lo[c] <= u.hi[c])) {
          fail(w, "range [" + raw_text((*a)[0]) + ", " + raw_text((*a)[1]) + "] runs backwards: expected [low, high] with low <= high");
        }
        if (!(u.lo[c] <= 0.0 && u.hi[c] >= 0.0)) {
          fail(w, "range [" + raw_text((*a)[0]) + ", " + raw_text((*a)[1]) +
                      "] does not contain the best value: the offsets are from the scenario's value, so low <= 0 <= high");
        }
      };
      const toml::node& rn = *t.node->get("range");
      if (info.components == 1) {
        read_pair(rn, key_location(t, "range"), 0);
      } else {
        const toml::array* a = rn.as_array();
        if (a == nullptr || a->size() != 2 || !(*a)[0].is_array()) {
          fail(key_location(t, "range"), "wrong type: target " + quote(u.target) +
                                             " is a 2-vector, so range gives one [low, high] per component, such as " +
                                             range_shape + ", got " + describe(rn));
        }
        for (std::size_t c = 0; c < 2; ++c) read_pair((*a)[c], element_location(t, (*a)[c], "range", c), c);
      }
    }
  }

  if (info.kind == UncertainTarget::EdrPosition) {
    u.axes = req_enum(t, "axes", kEdrAxes);
    if (u.axes == EdrAxes::Module && !info.edr_def->mounting_known) {
      fail(key_location(t, "axes"), "axes = \"module\" needs the module's orientation, but EDR " + quote(info.edr) +
                                        " of vehicle " + quote(info.vehicle) +
                                        " has no mounting_yaw: give it in its [[vehicles.edrs]] table (line " +
                                        std::to_string(info.edr_def->where.line) + ") or use axes = \"vehicle\"");
    }
  } else {
    refuse("axes", "is only read for an EDR position target (vehicles.<id>.edrs.<edr id>.position)");
  }
  u.basis = opt_string(t, "basis", "Table 3: video analysis").value_or("");
  return u;
}

// model = "custom": the four bounds of the corridor, each given.
CorridorSpec read_custom_corridor(const Table& t) {
  CorridorSpec c;
  c.model = CorridorModel::Custom;
  const Quantity th = req_quantity(t, "threshold", Dimension::Speed);
  require_non_negative(th, "threshold");
  const Quantity off = req_quantity(t, "offset", Dimension::Speed);
  require_non_negative(off, "offset");
  c.threshold_mps = th.si;
  c.offset_mps = off.si;
  const double lower = req_number(t, "lower_percent", "10");
  if (!(lower >= 0.0 && lower < 100.0)) {
    fail(key_location(t, "lower_percent"), "lower_percent must lie in [0, 100), got " + number_text(lower));
  }
  const double upper = req_number(t, "upper_percent", "17");
  if (!(upper >= 0.0 && upper <= 1000.0)) {
    fail(key_location(t, "upper_percent"), "upper_percent must lie in [0, 1000], got " + number_text(upper));
  }
  c.lower_fraction = lower / 100.0;
  c.upper_fraction = upper / 100.0;
  return c;
}

}  // namespace

CorridorSpec read_corridor(const Table& t) {
  check_keys(t, kCorridorKeys);
  CorridorSpec c;
  const CorridorModel model = req_enum(t, "model", kCorridorModels);
  auto present = [&](std::string_view key) { return t.node->get(key) != nullptr; };
  const std::array<std::string_view, 4> params = {"threshold", "offset", "lower_percent", "upper_percent"};
  switch (model) {
    case CorridorModel::None:
      for (std::string_view k : {"threshold", "offset", "lower_percent", "upper_percent", "components"}) {
        if (present(k)) fail(key_location(t, k), std::string(k) + " is not read with model = \"none\" (no EDR error model)");
      }
      c.model = CorridorModel::None;
      break;
    case CorridorModel::Paper:
      for (std::string_view k : params) {
        if (present(k)) {
          fail(key_location(t, k), std::string(k) +
                                       " is fixed by model = \"paper\" (threshold 4.4 kph, offset 2.9 kph, lower_percent 10, "
                                       "upper_percent 17); use model = \"custom\" to give your own");
        }
      }
      c = paper_corridor();
      break;
    case CorridorModel::Custom:
      c = read_custom_corridor(t);
      break;
  }
  if (model != CorridorModel::None && present("components")) {
    c.components = req_enum(t, "components", kCorridorComponents);
  }
  c.where = table_location(t);
  return c;
}

// [uncertainty.cuts] (scenario/cuts.h)
UncertaintySpec read_uncertainty(const Table& t, const Scenario& s) {
  check_keys(t, kUncertaintyKeys);
  UncertaintySpec u;
  u.where = table_location(t);
  if (const toml::node* n = t.node->get("trials")) {
    const std::string limit = std::to_string(kMaxTrials);
    if (!n->is_integer()) {
      fail(key_location(t, "trials"), "wrong type: expected an integer number of trials from 1 to " + limit +
                                          " (no quotes, no decimal point, no exponent) such as 100000, got " + describe(*n));
    }
    const std::int64_t v = n->as_integer()->get();
    if (v < 1 || static_cast<std::uint64_t>(v) > kMaxTrials) {
      fail(key_location(t, "trials"), "trials must lie from 1 to " + limit + " (the limit of one study, sharded or "
                                          "not), got " + std::to_string(v));
    }
    u.trials = static_cast<std::uint64_t>(v);
  }
  for (const Table& it : array_of_tables(t, "inputs", "[[uncertainty.inputs]]")) {
    UncertainInput in = read_uncertain_input(it, s);
    for (const UncertainInput& other : u.inputs) {
      if (other.kind == in.kind && other.vehicle == in.vehicle && other.edr == in.edr) {
        fail(key_location(it, "target"), "duplicate target " + quote(in.target) + ": already given at line " +
                                             std::to_string(other.where.line) +
                                             "; each input takes one distribution");
      }
    }
    u.inputs.push_back(std::move(in));
  }
  if (auto ct = opt_table(t, "corridor", "[uncertainty.corridor]")) u.corridor = read_corridor(*ct);
  if (auto ct = opt_table(t, "cuts", "[uncertainty.cuts]")) u.cuts = read_cuts(*ct);
  return u;
}

}  // namespace crashfit::scenario::detail

namespace crashfit::scenario {

using detail::Table;
using detail::parse_toml;
using detail::read_corridor;
using detail::read_input_file;

// The paper's corridor ("Uncertainty Due to EDR Inaccuracy and the Δv Corridor"): Δv_Threshold =
// 4.4 kph, Δv_Offset = 2.9 kph, the lower bound (1 − 10 %)·|Δv|, the upper bound (1 + 17 %)·|Δv| at
// high Δv.
CorridorSpec paper_corridor() {
  CorridorSpec c;
  c.model = CorridorModel::Paper;
  c.threshold_mps = units::to_si(4.4, "kph");
  c.offset_mps = units::to_si(2.9, "kph");
  c.lower_fraction = 0.10;
  c.upper_fraction = 0.17;
  return c;
}

CorridorSpec load_corridor_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table doc = parse_toml(read_input_file(path, "corridor file"), file);
  const Table root{&doc, "", "the corridor file (the keys of [uncertainty.corridor])", &file};
  return read_corridor(root);
}

}  // namespace crashfit::scenario
