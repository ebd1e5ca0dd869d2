// [fit] (scenario/fit.h): the free parameters with their bounds and priors, the targets, the
// algorithm settings and the variants; optimizer::make_fit_problem checks the combinations.
#include <algorithm>
#include <utility>

#include "scenario/names.h"
#include "sections.h"

namespace crashfit::scenario::detail {
namespace {

constexpr std::array<std::string_view, 12> kFitKeys = {
    "description", "global", "local", "max_evaluations", "time_budget", "global_share", "multistart", "profile",
    "profile_evaluations", "parameters", "targets", "variants"};
constexpr std::array<std::string_view, 3> kFitVariantKeys = {"description", "parameters", "targets"};
constexpr std::array<std::string_view, 11> kFitParameterKeys = {
    "parameter", "vehicle", "wheel", "crush", "initial", "bounds", "prior", "prior_mean", "prior_sd", "prior_mode",
    "prior_source"};
constexpr std::array<std::string_view, 22> kFitTargetKeys = {
    "target", "vehicle", "tolerance_position", "tolerance_heading", "tolerance_displacement", "tolerance_rotation",
    "point", "crush", "dv", "domega", "quantity", "lower", "upper", "tolerance", "source", "speed", "edr", "sigma",
    "sigma_position", "sigma_heading", "sigma_displacement", "sigma_rotation"};

int positive_integer(const Table& t, std::string_view key, std::string_view example, long long max) {
  const toml::node* n = t.node->get(key);
  if (n == nullptr || !n->is_integer()) {
    fail(key_location(t, key), "expected a whole number such as " + std::string(example) + (n ? ", got " + describe(*n) : ""));
  }
  const long long v = n->as_integer()->get();
  if (v < 1 || v > max) {
    fail(key_location(t, key), std::string(key) + " must lie in [1, " + std::to_string(max) + "], got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

// A fit value: a quantity of `d`, or a bare number for a dimensionless parameter.
double fit_value(const toml::node& n, const InputLocation& where, Dimension d, std::string_view example) {
  if (d == Dimension::Dimensionless) {
    if (!n.is_number()) fail(where, "expected a bare number such as " + std::string(example) + ", got " + describe(n));
    const double x = n.value<double>().value_or(0.0);
    if (!std::isfinite(x)) fail(where, "not a finite number: got " + describe(n));
    return x;
  }
  return quantity_from(n, where, d).si;
}

// A parameter's prior (scenario/fit.h FitPriorSpec): uniform over the bounds unless `prior`
// says normal (prior_mean, prior_sd) or triangular (prior_mode); either of those cites its source.
FitPriorSpec read_fit_prior(const Table& t, Dimension d, std::string_view example, double lower, double upper) {
  FitPriorSpec pr;
  const auto value = [&](std::string_view key) -> std::optional<double> {
    const toml::node* n = t.node->get(key);
    if (n == nullptr) return std::nullopt;
    return fit_value(*n, key_location(t, key), d, example);
  };
  const std::optional<double> mean = value("prior_mean"), sd = value("prior_sd"), mode = value("prior_mode");
  const DistributionKind prior =
      t.node->get("prior") != nullptr ? req_enum(t, "prior", kDistributionKinds) : DistributionKind::Uniform;
  const std::string kind(name(prior));
  const auto unexpected = [&](std::string_view key, bool present) {
    if (present) fail(key_location(t, key), std::string(key) + " does not belong to a " + kind + " prior");
  };
  if (prior == DistributionKind::Uniform) {
    unexpected("prior_mean", mean.has_value());
    unexpected("prior_sd", sd.has_value());
    unexpected("prior_mode", mode.has_value());
    if (t.node->get("prior_source") != nullptr) pr.source = req_text(t, "prior_source", "the bounds' reason");
    return pr;
  }
  if (t.node->get("prior_source") == nullptr) {
    fail_missing(t, "prior_source", "where the " + kind + " prior comes from (a measurement, a published range)");
  }
  pr.source = req_text(t, "prior_source", "skid tests on the site, 0.72 +- 0.04 (report p. 3)");
  if (prior == DistributionKind::Normal) {
    pr.kind = FitPriorKind::Normal;
    unexpected("prior_mode", mode.has_value());
    if (!mean) fail_missing(t, "prior_mean", "the normal prior's mean, such as " + std::string(example));
    if (!sd) fail_missing(t, "prior_sd", "the normal prior's standard deviation (> 0)");
    if (!(*sd > 0.0)) fail(key_location(t, "prior_sd"), "prior_sd must be > 0");
    pr.mean = *mean;
    pr.sd = *sd;
    return pr;
  }
  pr.kind = FitPriorKind::Triangular;
  unexpected("prior_mean", mean.has_value());
  unexpected("prior_sd", sd.has_value());
  if (!mode) fail_missing(t, "prior_mode", "the triangular prior's mode, within the bounds");
  if (!(*mode >= lower && *mode <= upper)) fail(key_location(t, "prior_mode"), "prior_mode must lie within the bounds");
  pr.mode = *mode;
  return pr;
}

// The dimension of a parameter's values and an example of one, for its messages.
struct ParameterUnit {
  Dimension d;
  const char* example;
};
ParameterUnit parameter_unit(FitParameterKind k) {
  switch (k) {
    case FitParameterKind::Speed: return {Dimension::Speed, "\"20 mph\""};
    case FitParameterKind::Heading: return {Dimension::Angle, "\"-90 deg\""};
    case FitParameterKind::ImpactOffset: return {Dimension::Length, "\"0 in\""};
    case FitParameterKind::ContactAngle: return {Dimension::Angle, "\"-90 deg\""};
    case FitParameterKind::Restitution: return {Dimension::Dimensionless, "0.15"};
    case FitParameterKind::Friction: return {Dimension::Dimensionless, "0.6"};
    case FitParameterKind::RoadFriction: return {Dimension::Dimensionless, "0.75"};
    case FitParameterKind::Brake: return {Dimension::Dimensionless, "0.5"};
    case FitParameterKind::Steer: return {Dimension::Angle, "\"0 deg\""};
    case FitParameterKind::YawInertia: return {Dimension::YawInertia, "\"2500 kg*m^2\""};
  }
  return {Dimension::Dimensionless, "0"};
}

// The SI dimension of a bound quantity.
Dimension bound_dimension(FitBoundQuantity q) {
  switch (q) {
    case FitBoundQuantity::ImpactSpeed:
    case FitBoundQuantity::Dv: return Dimension::Speed;
    case FitBoundQuantity::Domega: return Dimension::AngularRate;
    case FitBoundQuantity::TimeToRest: return Dimension::Time;
    case FitBoundQuantity::PathLength: return Dimension::Length;
  }
  return Dimension::Speed;
}

FitParameterSpec read_fit_parameter(const Table& t, const Scenario& s) {
  check_keys(t, kFitParameterKeys);
  FitParameterSpec p;
  p.where = table_location(t);
  p.kind = req_enum(t, "parameter", kFitParameterKinds);
  const ParameterUnit unit = parameter_unit(p.kind);
  const ParameterUnit* kind = &unit;
  if (t.node->get("vehicle") != nullptr) p.vehicle = req_vehicle_ref(t, "vehicle", s);
  if (t.node->get("wheel") != nullptr) {
    std::vector<std::string> wheels(kWheelNames.begin(), kWheelNames.end());
    wheels.emplace_back("front");
    const std::string w = req_choice(t, "wheel", wheels);
    p.wheel = w == "front" ? kFitFrontWheels
                           : static_cast<int>(std::find(kWheelNames.begin(), kWheelNames.end(), w) - kWheelNames.begin());
  }
  if (auto c = opt_string(t, "crush", "contact damage only")) p.crush = *c;
  const toml::node* init = t.node->get("initial");
  if (init == nullptr) fail_missing(t, "initial", "the starting value, such as " + std::string(kind->example));
  p.initial = fit_value(*init, key_location(t, "initial"), kind->d, kind->example);
  const toml::node* b = t.node->get("bounds");
  if (b == nullptr) {
    fail_missing(t, "bounds", "[lower, upper], such as [" + std::string(kind->example) + ", " + std::string(kind->example) + "]");
  }
  const toml::array* a = b->as_array();
  if (a == nullptr || a->size() != 2) {
    fail(key_location(t, "bounds"), "expected [lower, upper] with two entries, got " + describe(*b));
  }
  p.lower = fit_value((*a)[0], element_location(t, (*a)[0], "bounds", 0), kind->d, kind->example);
  p.upper = fit_value((*a)[1], element_location(t, (*a)[1], "bounds", 1), kind->d, kind->example);
  p.prior = read_fit_prior(t, kind->d, kind->example, p.lower, p.upper);
  return p;
}

FitTargetSpec read_fit_target(const Table& t, const Scenario& s) {
  check_keys(t, kFitTargetKeys);
  FitTargetSpec g;
  g.where = table_location(t);
  g.kind = req_enum(t, "target", kFitTargetKinds);
  g.vehicle = req_vehicle_ref(t, "vehicle", s);
  auto tol = [&](std::string_view key, Dimension d) -> std::optional<double> {
    if (auto q = opt_quantity(t, key, d)) {
      if (!(q->si > 0.0)) fail(q->where, std::string(key) + " must be > 0, got " + quote(q->text));
      return q->si;
    }
    return std::nullopt;
  };
  g.tolerance_position_m = tol("tolerance_position", Dimension::Length);
  g.tolerance_heading_rad = tol("tolerance_heading", Dimension::Angle);
  g.tolerance_displacement_m = tol("tolerance_displacement", Dimension::Length);
  g.tolerance_rotation_rad = tol("tolerance_rotation", Dimension::Angle);
  g.sigma_position_m = tol("sigma_position", Dimension::Length);
  g.sigma_heading_rad = tol("sigma_heading", Dimension::Angle);
  g.sigma_displacement_m = tol("sigma_displacement", Dimension::Length);
  g.sigma_rotation_rad = tol("sigma_rotation", Dimension::Angle);
  if (auto q = opt_quantity(t, "speed", Dimension::Speed)) {
    if (!(q->si >= 0.0)) fail(q->where, "speed must be >= 0, got " + quote(q->text));
    g.speed_mps = q->si;
  }
  if (t.node->get("edr") != nullptr) g.edr = req_text(t, "edr", "A");
  if (t.node->get("point") != nullptr) {
    if (g.kind == FitTargetKind::ImpactPoint) {
      // Offered centroid first, the usual impact point (the reverse of an impulse centroid's order).
      g.point = req_enum(t, "point", std::array{CrushPoint::Centroid, CrushPoint::MaxCrush});
    } else {
      g.point_W_m = req_vec2(t, "point", Dimension::Length);
    }
  }
  if (auto c = opt_string(t, "crush", "contact damage only")) g.crush = *c;
  g.dv_B_mps = opt_vec2(t, "dv", Dimension::Speed);
  if (auto q = opt_quantity(t, "domega", Dimension::AngularRate)) g.domega_radps = q->si;
  Dimension bound_d = Dimension::Speed;
  if (t.node->get("quantity") != nullptr) {
    g.quantity = req_enum(t, "quantity", kFitBoundQuantities);
    bound_d = bound_dimension(g.quantity);
  }
  // The unit of `tolerance` follows the target: a length for points, a speed for Δv, an angular
  // rate for Δω, the bound quantity's for a bound.
  const Dimension tol_d = g.kind == FitTargetKind::Dv || g.kind == FitTargetKind::Speed || g.kind == FitTargetKind::EdrDv
                              ? Dimension::Speed
                          : g.kind == FitTargetKind::Domega ? Dimension::AngularRate
                          : g.kind == FitTargetKind::Bound  ? bound_d
                                                            : Dimension::Length;
  if (auto q = opt_quantity(t, "lower", bound_d)) g.lower = q->si;
  if (auto q = opt_quantity(t, "upper", bound_d)) g.upper = q->si;
  g.tolerance = tol("tolerance", tol_d);
  g.sigma = tol("sigma", tol_d);
  if (t.node->get("source") != nullptr) g.source = req_text(t, "source", "rate gyro at the CG (laboratory)");
  return g;
}

// [fit.variants.NAME]: each a table with a description and more parameters and/or targets.
std::vector<FitVariantSpec> read_fit_variants(const Table& fit, const Scenario& s) {
  std::vector<FitVariantSpec> out;
  const auto variants = opt_table(fit, "variants", "[fit.variants]");
  if (!variants) return out;
  for (auto&& [k, v] : *variants->node) {
    const std::string name(k.str());
    const toml::table* vt = v.as_table();
    const InputLocation at{*fit.file, line_of(v), key_path(*variants, name)};
    if (vt == nullptr) fail(at, "wrong type: expected a table [fit.variants." + name + "], got " + describe(v));
    const bool id_ok = std::all_of(name.begin(), name.end(), [](char c) {
      return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
    if (!id_ok) fail(at, "invalid variant name " + quote(name) + ": expected the characters A-Z, a-z, 0-9, _ and -, such as \"laboratory\"");
    const Table t{vt, key_path(*variants, name), "[fit.variants." + name + "]", fit.file};
    check_keys(t, kFitVariantKeys);
    FitVariantSpec d;
    d.name = name;
    d.where = table_location(t);
    d.description = req_text(t, "description", "with laboratory instrumentation: the rate gyro's peak yaw rate");
    for (const Table& pt : array_of_tables(t, "parameters", "[[fit.variants." + name + ".parameters]]")) {
      d.parameters.push_back(read_fit_parameter(pt, s));
    }
    for (const Table& tt : array_of_tables(t, "targets", "[[fit.variants." + name + ".targets]]")) {
      d.targets.push_back(read_fit_target(tt, s));
    }
    if (d.parameters.empty() && d.targets.empty()) {
      fail(d.where, "the variant adds nothing: expected [[fit.variants." + name + ".parameters]] or [[fit.variants." + name +
                        ".targets]] entries");
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

FitSpec read_fit(const Table& t, const Scenario& s) {
  check_keys(t, kFitKeys);
  FitSpec f;
  f.where = table_location(t);
  if (t.node->get("description") != nullptr) f.description = req_text(t, "description", "the Chevy's documented rest and the impact point");
  if (t.node->get("global") != nullptr) {
    f.global = req_enum(t, "global", kFitGlobalAlgorithms);
  }
  if (t.node->get("local") != nullptr) {
    f.local = req_enum(t, "local", kFitLocalAlgorithms);
  }
  if (t.node->get("max_evaluations") != nullptr) f.max_evaluations = positive_integer(t, "max_evaluations", "2000", 1000000);
  if (auto q = opt_positive_quantity(t, "time_budget", Dimension::Time, "time_budget")) f.time_budget_s = q->si;
  if (t.node->get("global_share") != nullptr) {
    const double x = req_number(t, "global_share", "0.5");
    if (!(x > 0.0 && x <= 1.0)) fail(key_location(t, "global_share"), "global_share must lie in (0, 1], got " + number_text(x));
    f.global_share = x;
  }
  if (t.node->get("multistart") != nullptr) f.multistart = positive_integer(t, "multistart", "16", 10000);
  if (t.node->get("profile") != nullptr) {
    f.profile = req_enum(t, "profile", kFitProfileModes);
  }
  if (t.node->get("profile_evaluations") != nullptr) f.profile_evaluations = positive_integer(t, "profile_evaluations", "60", 100000);
  for (const Table& pt : array_of_tables(t, "parameters", "[[fit.parameters]]")) f.parameters.push_back(read_fit_parameter(pt, s));
  for (const Table& tt : array_of_tables(t, "targets", "[[fit.targets]]")) f.targets.push_back(read_fit_target(tt, s));
  f.variants = read_fit_variants(t, s);
  return f;
}

}  // namespace crashfit::scenario::detail
