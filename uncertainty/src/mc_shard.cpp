#include "uncertainty/mc_shard.h"

#include <cmath>
#include <limits>

#include "scenario/names.h"
#include "uncertainty/corridor.h"
#include "units/input_error.h"

namespace crashfit::uncertainty {

namespace {

using nlohmann::json;
using units::Dimension;
using units::DisplaySystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ±inf as null (JSON has no infinities).
json finite_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// The offsets in SI with the key naming the unit of the target (fractions for percentages).
std::string offset_suffix(const scenario::UncertainInput& u) {
  if (u.relative) return "_fraction";
  switch (input_dimension(u.kind)) {
    case Dimension::Angle: return "_rad";
    case Dimension::Dimensionless: return "";
    case Dimension::YawInertia: return "_kgm2";
    case Dimension::Mass: return "_kg";
    default: break;
  }
  return "_m";
}

// ---------------------------------------------------------------------------------------------
// Reading a partial result: every missing or mistyped key is an InputError naming the file and key.

struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError({file, 0, key}, what + " (expected a partial result written by `crashfit mc --shard`)");
  }
  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "missing key");
    return j.at(key);
  }
  double number(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number()) fail(path + key, "expected a number");
    return v.get<double>();
  }
  // A number, or null for ±inf (`inf` gives the sign).
  double number_or_inf(const json& j, const std::string& key, const std::string& path, double inf) const {
    const json& v = at(j, key, path);
    if (v.is_null()) return inf;
    if (!v.is_number()) fail(path + key, "expected a number or null");
    return v.get<double>();
  }
  std::uint64_t u64(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) {
      fail(path + key, "expected a non-negative integer");
    }
    return v.get<std::uint64_t>();
  }
  std::string str(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_string()) fail(path + key, "expected a string");
    return v.get<std::string>();
  }
  bool boolean(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_boolean()) fail(path + key, "expected true or false");
    return v.get<bool>();
  }
  const json& array(const json& j, const std::string& key, const std::string& path) const {
    const json& v = at(j, key, path);
    if (!v.is_array()) fail(path + key, "expected an array");
    return v;
  }
};

constexpr const char* kPartialKind = "crashfit mc partial result";
constexpr int kPartialFormat = 1;

// The choice the word at `key` names, one of `all` (scenario/names.h); any other word fails with
// message(word).
template <class E, std::size_t N, class Message>
E choice(const Reader& rd, const json& j, const char* key, const std::string& path, const std::array<E, N>& all,
         Message message) {
  const std::string word = rd.str(j, key, path);
  const auto e = scenario::parse_name(word, all);
  if (!e) rd.fail(path + key, message(word));
  return *e;
}

scenario::CorridorSpec corridor_from(const Reader& rd, const json& j, const std::string& path) {
  scenario::CorridorSpec c;
  c.model = choice(rd, j, "model", path, scenario::kCorridorModels,
                   [](const std::string& w) { return "unknown corridor model \"" + w + "\""; });
  c.threshold_mps = rd.number(j, "threshold_mps", path);
  c.offset_mps = rd.number(j, "offset_mps", path);
  c.lower_fraction = rd.number(j, "lower_fraction", path);
  c.upper_fraction = rd.number(j, "upper_fraction", path);
  c.components = choice(rd, j, "components", path, scenario::kCorridorComponents,
                        [](const std::string&) { return std::string("expected \"both\" or \"longitudinal\""); });
  return c;
}

scenario::UncertainInput input_from(const Reader& rd, const json& j, const std::string& path) {
  scenario::UncertainInput u;
  u.target = rd.str(j, "target", path);
  const std::string kind = rd.str(j, "kind", path);
  bool found = false;
  for (auto k : {scenario::UncertainTarget::Heading2In1, scenario::UncertainTarget::Restitution,
                 scenario::UncertainTarget::Centroid1, scenario::UncertainTarget::Centroid2,
                 scenario::UncertainTarget::YawInertia, scenario::UncertainTarget::Mass,
                 scenario::UncertainTarget::EdrPosition}) {
    if (kind == input_kind_name(k)) {
      u.kind = k;
      found = true;
    }
  }
  if (!found) rd.fail(path + "kind", "unknown input kind \"" + kind + "\"");
  u.vehicle = rd.str(j, "vehicle", path);
  u.edr = rd.str(j, "edr", path);
  u.components = static_cast<int>(rd.u64(j, "components", path));
  if (u.components != 1 && u.components != 2) rd.fail(path + "components", "expected 1 or 2");
  u.distribution = choice(rd, j, "distribution", path, scenario::kDistributionKinds,
                          [](const std::string& w) { return "unknown distribution \"" + w + "\""; });
  u.relative = rd.boolean(j, "relative", path);
  const std::string sfx = offset_suffix(u);
  auto arr = [&](const std::string& key, std::array<double, 2>& out) {
    const json& a = rd.array(j, key + sfx, path);
    if (a.size() != static_cast<std::size_t>(u.components))
      rd.fail(path + key + sfx, "expected one value per component");
    for (std::size_t c = 0; c < a.size(); ++c) {
      if (!a[c].is_number()) rd.fail(path + key + sfx, "expected numbers");
      out[c] = a[c].get<double>();
    }
  };
  arr("lo", u.lo);
  arr("hi", u.hi);
  arr("sigma", u.sigma);
  u.truncate_sigma = rd.number(j, "truncate_sigma", path);
  const std::string axes = rd.str(j, "axes", path);
  u.axes = scenario::parse_name(axes, scenario::kEdrAxes).value_or(scenario::EdrAxes::Vehicle);
  u.basis = rd.str(j, "basis", path);
  return u;
}

}  // namespace

std::string distribution_name(scenario::DistributionKind k) { return std::string(scenario::name(k)); }

Dimension input_dimension(scenario::UncertainTarget k) {
  switch (k) {
    case scenario::UncertainTarget::Heading2In1: return Dimension::Angle;
    case scenario::UncertainTarget::Restitution: return Dimension::Dimensionless;
    case scenario::UncertainTarget::YawInertia: return Dimension::YawInertia;
    case scenario::UncertainTarget::Mass: return Dimension::Mass;
    case scenario::UncertainTarget::Centroid1:
    case scenario::UncertainTarget::Centroid2:
    case scenario::UncertainTarget::EdrPosition: return Dimension::Length;
  }
  return Dimension::Length;
}

const char* input_kind_name(scenario::UncertainTarget k) {
  switch (k) {
    case scenario::UncertainTarget::Heading2In1: return "heading_2_in_1";
    case scenario::UncertainTarget::Restitution: return "restitution";
    case scenario::UncertainTarget::Centroid1: return "centroid_1";
    case scenario::UncertainTarget::Centroid2: return "centroid_2";
    case scenario::UncertainTarget::YawInertia: return "yaw_inertia";
    case scenario::UncertainTarget::Mass: return "mass";
    case scenario::UncertainTarget::EdrPosition: return "edr_position";
  }
  return "?";
}

json corridor_json(const scenario::CorridorSpec& c) {
  return {{"model", corridor_model_name(c.model)},
          {"threshold_mps", c.threshold_mps},
          {"offset_mps", c.offset_mps},
          {"lower_fraction", c.lower_fraction},
          {"upper_fraction", c.upper_fraction},
          {"components", std::string(scenario::name(c.components))}};
}

json cut_json(const SelectionCut& c) {
  if (!c.enabled) return nullptr;
  auto b = [](const Bounds& x) {
    return json{{"lo", finite_or_null(x.lo)}, {"hi", finite_or_null(x.hi)}};
  };
  return {{"dv1_magnitude_mps", b(c.dv1_mag_mps)},
          {"domega1_abs_radps", b(c.domega1_abs_radps)},
          {"domega2_abs_radps", b(c.domega2_abs_radps)}};
}

json input_json(const scenario::UncertainInput& u) {
  const std::string sfx = offset_suffix(u);
  auto arr = [&](const std::array<double, 2>& a) {
    return u.components == 1 ? json::array({a[0]}) : json::array({a[0], a[1]});
  };
  return {{"target", u.target},
          {"kind", input_kind_name(u.kind)},
          {"vehicle", u.vehicle},
          {"edr", u.edr},
          {"components", u.components},
          {"distribution", distribution_name(u.distribution)},
          {"lo" + sfx, arr(u.lo)},
          {"hi" + sfx, arr(u.hi)},
          {"sigma" + sfx, arr(u.sigma)},
          {"truncate_sigma", u.truncate_sigma},
          {"relative", u.relative},
          {"axes", std::string(scenario::name(u.axes))},
          {"basis", u.basis}};
}

json mc_partial_json(const McResult& r, const std::string& version) {
  json j;
  j["kind"] = kPartialKind;
  j["format"] = kPartialFormat;
  j["crashfit_version"] = version;
  j["scenario"] = {{"name", r.scenario_name}, {"file", r.scenario_file}, {"sha256", r.scenario_sha256}};
  j["display"] = r.display == DisplaySystem::US ? "us" : "si";
  j["seed"] = r.seed;
  j["total_trials"] = r.total_trials;
  j["begin"] = r.begin;
  j["end"] = r.end;
  j["shard"] = {{"index", r.shard.index}, {"count", r.shard.count}};
  j["stopped_by_time_budget"] = r.stopped_by_time_budget;
  j["threads"] = r.threads;
  j["wall_time_s"] = r.wall_time_s;
  json inputs = json::array();
  for (const auto& u : r.inputs) inputs.push_back(input_json(u));
  j["inputs"] = inputs;
  json corridors = json::array();
  for (const auto& c : r.corridors) corridors.push_back(corridor_json(c));
  j["corridors"] = corridors;
  j["selection_cut"] = cut_json(r.cut);
  j["correction_thresholds"] = {{"singular_det_R", r.correction.singular_det_R},
                                {"warn_det_R", r.correction.warn_det_R}};
  json runs = json::array();
  for (const RunResult& x : r.runs) {
    json stats = json::array();
    for (const QuantityStats& st : x.stats) {
      json bins = json::array();
      for (const auto& b : st.hist.bins) bins.push_back(json::array({b.key, b.count}));
      stats.push_back(
          {{"count", st.count}, {"min", finite_or_null(st.min)}, {"max", finite_or_null(st.max)}, {"bins", bins}});
    }
    json values = json::array();
    for (double v : x.best.values) values.push_back(v);
    runs.push_back(
        {{"edr", x.edr_id},
         {"vehicle", x.vehicle_id},
         {"corridor", x.corridor},
         {"trials", x.trials},
         {"failed", json(x.failed)},
         {"near_singular", x.near_singular},
         {"cut", x.cut},
         {"closing_speed_known", x.closing_speed_known},
         {"best",
          {{"status", static_cast<int>(x.best.status)}, {"near_singular", x.best.near_singular}, {"values", values}}},
         {"stats", stats}});
  }
  j["runs"] = runs;
  return j;
}

McResult mc_from_partial_json(const json& j, const std::string& file, const std::string& version) {
  const Reader rd{file};
  if (!j.is_object() || !j.contains("kind") || j["kind"] != kPartialKind) {
    rd.fail("kind", "not a partial Monte Carlo result");
  }
  if (rd.u64(j, "format", "") != static_cast<std::uint64_t>(kPartialFormat))
    rd.fail("format", "unknown format version");
  const std::string v = rd.str(j, "crashfit_version", "");
  if (v != version) {
    rd.fail("crashfit_version", "written by crashfit " + v + ", but this is crashfit " + version +
                                    ": merge shards with the crashfit that ran them, so that the merged result is "
                                    "exactly the single run");
  }
  McResult r;
  const json& sc = rd.at(j, "scenario", "");
  r.scenario_name = rd.str(sc, "name", "scenario.");
  r.scenario_file = rd.str(sc, "file", "scenario.");
  r.scenario_sha256 = rd.str(sc, "sha256", "scenario.");
  const std::string disp = rd.str(j, "display", "");
  r.display = disp == "si" ? DisplaySystem::SI : DisplaySystem::US;
  r.seed = rd.u64(j, "seed", "");
  r.total_trials = rd.u64(j, "total_trials", "");
  r.begin = rd.u64(j, "begin", "");
  r.end = rd.u64(j, "end", "");
  if (!(r.begin <= r.end && r.end <= r.total_trials)) rd.fail("end", "inconsistent trial range");
  const json& sh = rd.at(j, "shard", "");
  r.shard.index = rd.u64(sh, "index", "shard.");
  r.shard.count = rd.u64(sh, "count", "shard.");
  r.stopped_by_time_budget = rd.boolean(j, "stopped_by_time_budget", "");
  r.threads = static_cast<unsigned>(rd.u64(j, "threads", ""));
  r.wall_time_s = rd.number(j, "wall_time_s", "");
  const json& inputs = rd.array(j, "inputs", "");
  for (std::size_t i = 0; i < inputs.size(); ++i)
    r.inputs.push_back(input_from(rd, inputs[i], "inputs[" + std::to_string(i) + "]."));
  const json& corridors = rd.array(j, "corridors", "");
  for (std::size_t i = 0; i < corridors.size(); ++i) {
    r.corridors.push_back(corridor_from(rd, corridors[i], "corridors[" + std::to_string(i) + "]."));
  }
  const json& cut = rd.at(j, "selection_cut", "");
  if (!cut.is_null()) {
    r.cut.enabled = true;
    auto b = [&](const std::string& key, Bounds& out) {
      const json& x = rd.at(cut, key, "selection_cut.");
      out.lo = rd.number_or_inf(x, "lo", "selection_cut." + key + ".", -kInf);
      out.hi = rd.number_or_inf(x, "hi", "selection_cut." + key + ".", kInf);
    };
    b("dv1_magnitude_mps", r.cut.dv1_mag_mps);
    b("domega1_abs_radps", r.cut.domega1_abs_radps);
    b("domega2_abs_radps", r.cut.domega2_abs_radps);
  }
  const json& th = rd.at(j, "correction_thresholds", "");
  r.correction.singular_det_R = rd.number(th, "singular_det_R", "correction_thresholds.");
  r.correction.warn_det_R = rd.number(th, "warn_det_R", "correction_thresholds.");
  const json& runs = rd.array(j, "runs", "");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string p = "runs[" + std::to_string(i) + "].";
    const json& x = runs[i];
    RunResult run;
    run.edr_id = rd.str(x, "edr", p);
    run.vehicle_id = rd.str(x, "vehicle", p);
    run.corridor = rd.u64(x, "corridor", p);
    if (run.corridor >= r.corridors.size()) rd.fail(p + "corridor", "no such corridor");
    run.trials = rd.u64(x, "trials", p);
    const json& failed = rd.array(x, "failed", p);
    if (failed.size() != static_cast<std::size_t>(kFailureReasons))
      rd.fail(p + "failed", "expected 4 counts");
    for (std::size_t k = 0; k < failed.size(); ++k) {
      if (!failed[k].is_number_unsigned()) rd.fail(p + "failed", "expected non-negative integers");
      run.failed[k] = failed[k].get<std::uint64_t>();
    }
    run.near_singular = rd.u64(x, "near_singular", p);
    run.cut = rd.u64(x, "cut", p);
    run.closing_speed_known = rd.boolean(x, "closing_speed_known", p);
    const json& best = rd.at(x, "best", p);
    const std::uint64_t status = rd.u64(best, "status", p + "best.");
    if (status > static_cast<std::uint64_t>(TrialStatus::Cut))
      rd.fail(p + "best.status", "unknown status");
    run.best.status = static_cast<TrialStatus>(status);
    run.best.near_singular = rd.boolean(best, "near_singular", p + "best.");
    const json& values = rd.array(best, "values", p + "best.");
    if (values.size() != static_cast<std::size_t>(kQuantities))
      rd.fail(p + "best.values", "expected 6 values");
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (!values[k].is_number()) rd.fail(p + "best.values", "expected numbers");
      run.best.values[k] = values[k].get<double>();
    }
    const json& stats = rd.array(x, "stats", p);
    if (stats.size() != static_cast<std::size_t>(kQuantities))
      rd.fail(p + "stats", "expected 6 quantities");
    for (std::size_t q = 0; q < stats.size(); ++q) {
      const std::string sp = p + "stats[" + std::to_string(q) + "].";
      QuantityStats& st = run.stats[q];
      st.count = rd.u64(stats[q], "count", sp);
      st.min = rd.number_or_inf(stats[q], "min", sp, kInf);
      st.max = rd.number_or_inf(stats[q], "max", sp, -kInf);
      const json& bins = rd.array(stats[q], "bins", sp);
      std::uint64_t total = 0;
      for (const json& b : bins) {
        if (!b.is_array() || b.size() != 2 || !b[0].is_number_unsigned() || !b[1].is_number_unsigned()) {
          rd.fail(sp + "bins", "expected [key, count] pairs");
        }
        const auto key = b[0].get<std::uint64_t>();
        const auto n = b[1].get<std::uint64_t>();
        if (key > 0xFFFFFFFFull || n == 0 || (!st.hist.bins.empty() && key <= st.hist.bins.back().key)) {
          rd.fail(sp + "bins", "bins must have keys in increasing order and positive counts");
        }
        st.hist.bins.push_back({static_cast<std::uint32_t>(key), n});
        total += n;
      }
      if (total != st.count) rd.fail(sp + "bins", "the bins' counts do not add up to count");
    }
    r.runs.push_back(std::move(run));
  }
  return r;
}

}  // namespace crashfit::uncertainty
