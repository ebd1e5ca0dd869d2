#include "uncertainty/posterior_part.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "units/input_error.h"

namespace crashfit::uncertainty {
namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kPartKind = "crashfit posterior part";
constexpr int kPartFormat = 4;  // 2: kde_fraction; 3: kde_bandwidth, warmup_kernels, runs[].kernels; 4: sampling_walkers

// Bitwise equality of double arrays: a merge or a continuation must reproduce the very bits.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

bool same_identity(const PosteriorPart& a, const PosteriorPart& b, std::string& what) {
  auto differ = [&](const char* w) {
    what = w;
    return false;
  };
  if (a.crashfit_version != b.crashfit_version) return differ("crashfit versions");
  if (a.scenario_sha256 != b.scenario_sha256) return differ("scenario files (SHA-256)");
  if (a.seed != b.seed) return differ("seeds");
  if (a.names != b.names) return differ("parameters");
  if (!same_bits(a.lo, b.lo) || !same_bits(a.hi, b.hi)) return differ("prior boxes");
  if (a.walkers != b.walkers) return differ("numbers of walkers");
  if (a.sampling_walkers != b.sampling_walkers) return differ("numbers of sampling walkers");
  if (a.ensembles != b.ensembles) return differ("numbers of ensembles");
  if (a.warmup_steps != b.warmup_steps) return differ("warm-up lengths");
  if (a.thin != b.thin) return differ("thinnings");
  if (std::memcmp(&a.stretch_a, &b.stretch_a, sizeof(double)) != 0) return differ("stretch moves' a");
  if (std::memcmp(&a.mode_jump_fraction, &b.mode_jump_fraction, sizeof(double)) != 0) return differ("shares of mode jumps");
  if (std::memcmp(&a.kde_fraction, &b.kde_fraction, sizeof(double)) != 0) return differ("shares of KDE moves");
  if (std::memcmp(&a.kde_bandwidth, &b.kde_bandwidth, sizeof(double)) != 0) return differ("KDE bandwidths");
  if (a.warmup_kernels != b.warmup_kernels) return differ("numbers of warm-up kernels");
  if (a.init != b.init || !same_bits(a.init_centre, b.init_centre) || !same_bits(a.init_radius, b.init_radius)) {
    return differ("starts");
  }
  return true;
}

bool same_draws(const EnsembleDraws& a, const EnsembleDraws& b) {
  return a.index == b.index && a.steps_done == b.steps_done && a.stored_steps == b.stored_steps &&
         same_bits(a.theta, b.theta) && same_bits(a.log_density, b.log_density) && a.warmup == b.warmup &&
         a.sampling == b.sampling && a.init_outside == b.init_outside && a.init_failed == b.init_failed &&
         same_bits(a.state_theta, b.state_theta) && same_bits(a.state_log_density, b.state_log_density) &&
         same_bits(a.kernels, b.kernels);
}

// JSON reading with errors that name the file and the key.
struct Reader {
  std::string file;
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw InputError({file, 0, key}, msg);
  }
  const json& at(const json& j, const std::string& key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key)) fail(path + key, "missing");
    return j[key];
  }
  std::uint64_t u64(const json& j, const std::string& key, const std::string& path) const {
    const json& x = at(j, key, path);
    if (!x.is_number_unsigned()) fail(path + key, "expected a non-negative integer");
    return x.get<std::uint64_t>();
  }
  double number(const json& j, const std::string& key, const std::string& path) const {
    const json& x = at(j, key, path);
    if (!x.is_number()) fail(path + key, "expected a number");
    return x.get<double>();
  }
  std::string str(const json& j, const std::string& key, const std::string& path) const {
    const json& x = at(j, key, path);
    if (!x.is_string()) fail(path + key, "expected a string");
    return x.get<std::string>();
  }
  std::vector<double> numbers(const json& j, const std::string& key, const std::string& path) const {
    const json& x = at(j, key, path);
    if (!x.is_array()) fail(path + key, "expected an array of numbers");
    std::vector<double> v;
    v.reserve(x.size());
    for (const json& e : x) {
      if (!e.is_number()) fail(path + key, "expected an array of numbers");
      v.push_back(e.get<double>());
    }
    return v;
  }
  MoveCounts counts(const json& j, const std::string& key, const std::string& path) const {
    const json& x = at(j, key, path);
    const std::string p = path + key + ".";
    MoveCounts c;
    c.proposals = u64(x, "proposals", p);
    c.accepted = u64(x, "accepted", p);
    c.outside = u64(x, "outside", p);
    c.failed = u64(x, "failed", p);
    if (c.accepted + c.outside + c.failed > c.proposals) fail(path + key, "more outcomes than proposals");
    return c;
  }
};

json counts_json(const MoveCounts& c) {
  return {{"proposals", c.proposals}, {"accepted", c.accepted}, {"outside", c.outside}, {"failed", c.failed}};
}

json bound_json(double x) { return std::isinf(x) ? json(nullptr) : json(x); }

}  // namespace

MoveCounts& operator+=(MoveCounts& a, const MoveCounts& b) {
  a.proposals += b.proposals;
  a.accepted += b.accepted;
  a.outside += b.outside;
  a.failed += b.failed;
  return a;
}

double acceptance_fraction(const MoveCounts& c) {
  return c.proposals == 0 ? std::numeric_limits<double>::quiet_NaN()
                          : static_cast<double>(c.accepted) / static_cast<double>(c.proposals);
}

const char* init_name(InitKind k) {
  switch (k) {
    case InitKind::Ball: return "ball";
    case InitKind::Prior: return "prior";
    case InitKind::Given: return "given";
  }
  return "?";
}

const char* status_name(SamplerStatus s) {
  switch (s) {
    case SamplerStatus::Ok: return "ok";
    case SamplerStatus::InitFailed: return "init_failed";
    case SamplerStatus::EssNotReached: return "ess_not_reached";
  }
  return "?";
}

std::size_t dimension(const PosteriorPart& p) { return p.names.size(); }

bool complete(const PosteriorPart& p) {
  if (p.runs.size() != p.ensembles) return false;
  for (std::size_t i = 0; i < p.runs.size(); ++i) {
    if (p.runs[i].index != i) return false;
  }
  return true;
}

ChainLayout chain_layout(const PosteriorPart& p) {
  return ChainLayout{p.runs.size(), p.runs.empty() ? 0 : p.runs.front().stored_steps, p.sampling_walkers};
}

std::vector<double> parameter_draws(const PosteriorPart& p, std::size_t i) {
  const std::size_t d = dimension(p);
  assert(i < d);
  std::vector<double> x;
  x.reserve(chain_layout(p).size());
  for (const EnsembleDraws& e : p.runs) {
    for (std::size_t r = 0; r < e.stored_steps * p.sampling_walkers; ++r) x.push_back(e.theta[r * d + i]);
  }
  return x;
}

std::vector<double> derived_draws(const PosteriorPart& p, const std::function<double(const double* theta)>& f) {
  const std::size_t d = dimension(p);
  std::vector<double> x;
  x.reserve(chain_layout(p).size());
  for (const EnsembleDraws& e : p.runs) {
    for (std::size_t r = 0; r < e.stored_steps * p.sampling_walkers; ++r) x.push_back(f(e.theta.data() + r * d));
  }
  return x;
}

bool independent_draws(const PosteriorPart& p, std::size_t count, std::size_t stride_steps, double* out) {
  const std::size_t d = dimension(p);
  const std::size_t steps = p.runs.empty() ? 0 : p.runs.front().stored_steps;
  std::size_t n = 0;
  for (std::size_t back = 0; back < steps && n < count; back += std::max<std::size_t>(stride_steps, 1)) {
    const std::size_t t = steps - 1 - back;
    for (const EnsembleDraws& e : p.runs) {
      for (std::size_t w = 0; w < p.sampling_walkers && n < count; ++w, ++n) {
        std::copy_n(e.theta.data() + (t * p.sampling_walkers + w) * d, d, out + n * d);
      }
    }
  }
  return n == count;
}

MoveCounts total_counts(const PosteriorPart& p, bool sampling) {
  MoveCounts c;
  for (const EnsembleDraws& e : p.runs) c += sampling ? e.sampling : e.warmup;
  return c;
}

Summary summarise_parameter(const PosteriorPart& p, std::size_t i) {
  return summarise(parameter_draws(p, i), chain_layout(p));
}

double min_ess(const PosteriorPart& p) {
  double m = kInf;
  for (std::size_t i = 0; i < dimension(p); ++i) {
    const Summary s = summarise_parameter(p, i);
    if (std::isnan(s.ess_bulk) || std::isnan(s.ess_tail)) return std::numeric_limits<double>::quiet_NaN();
    m = std::min({m, s.ess_bulk, s.ess_tail});
  }
  return m;
}

Probability posterior_probability(const PosteriorPart& p, const std::function<bool(const double* theta)>& holds) {
  return estimate_probability(derived_draws(p, [&](const double* t) { return holds(t) ? 1.0 : 0.0; }), chain_layout(p));
}

PosteriorPart merge_parts(const std::vector<PosteriorPart>& parts, const std::vector<std::string>& part_names) {
  auto name = [&](std::size_t i) { return i < part_names.size() ? part_names[i] : "part " + std::to_string(i + 1); };
  if (parts.empty()) throw InputError({"", 0, ""}, "nothing to merge: give the shards' partial posterior results");
  const PosteriorPart& a = parts.front();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    std::string what;
    if (i > 0 && !same_identity(a, parts[i], what)) {
      throw InputError({name(i), 0, ""}, "cannot merge with " + name(0) + ": the " + what +
                                             " differ, so they are not shards of one posterior study");
    }
    if (parts[i].status == SamplerStatus::InitFailed) {
      throw InputError({name(i), 0, ""}, "this shard never placed its walkers (init_failed): run it again");
    }
    for (const EnsembleDraws& e : parts[i].runs) {
      if (e.stored_steps != a.runs.front().stored_steps || e.steps_done != a.runs.front().steps_done) {
        throw InputError({name(i), 0, ""}, "ensemble " + std::to_string(e.index) + " has " +
                                               std::to_string(e.stored_steps) + " stored steps, " + name(0) +
                                               "'s have " + std::to_string(a.runs.front().stored_steps) +
                                               ": shards must run the same number of steps (continue the shorter)");
      }
    }
  }
  PosteriorPart m = a;
  m.runs.clear();
  m.threads = 0;
  m.wall_time_s = 0.0;
  std::vector<std::size_t> owner(a.ensembles, parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    m.wall_time_s += parts[i].wall_time_s;
    if (parts[i].status == SamplerStatus::EssNotReached) m.status = SamplerStatus::EssNotReached;
    for (const EnsembleDraws& e : parts[i].runs) {
      if (e.index >= a.ensembles) {
        throw InputError({name(i), 0, ""}, "ensemble " + std::to_string(e.index) + " lies outside the study's 0.." +
                                               std::to_string(a.ensembles - 1));
      }
      if (owner[e.index] != parts.size()) {
        throw InputError({name(i), 0, ""}, "ensemble " + std::to_string(e.index) + " is also in " +
                                               name(owner[e.index]) + ": a shard is given twice");
      }
      owner[e.index] = i;
    }
  }
  for (std::uint64_t k = 0; k < a.ensembles; ++k) {
    if (owner[k] == parts.size()) {
      throw InputError({"", 0, ""}, "ensemble " + std::to_string(k) + " of 0.." + std::to_string(a.ensembles - 1) +
                                        " is in no part: a shard is missing");
    }
    for (const EnsembleDraws& e : parts[owner[k]].runs) {
      if (e.index == k) m.runs.push_back(e);
    }
  }
  m.merged_parts = parts.size();
  return m;
}

bool same_result(const PosteriorPart& a, const PosteriorPart& b) {
  std::string what;
  if (!same_identity(a, b, what) || a.status != b.status || a.runs.size() != b.runs.size()) return false;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    if (!same_draws(a.runs[i], b.runs[i])) return false;
  }
  return true;
}

std::string part_to_json(const PosteriorPart& p) {
  json params = json::array();
  for (std::size_t i = 0; i < p.names.size(); ++i) {
    params.push_back({{"name", p.names[i]}, {"lo", bound_json(p.lo[i])}, {"hi", bound_json(p.hi[i])}});
  }
  json runs = json::array();
  for (const EnsembleDraws& e : p.runs) {
    runs.push_back({{"ensemble", e.index},
                    {"steps_done", e.steps_done},
                    {"stored_steps", e.stored_steps},
                    {"warmup", counts_json(e.warmup)},
                    {"sampling", counts_json(e.sampling)},
                    {"init_outside", e.init_outside},
                    {"init_failed", e.init_failed},
                    {"state_theta", e.state_theta},
                    {"state_log_density", e.state_log_density},
                    {"kernels", e.kernels},
                    {"theta", e.theta},
                    {"log_density", e.log_density}});
  }
  const json j = {{"kind", kPartKind},
                  {"format", kPartFormat},
                  {"crashfit_version", p.crashfit_version},
                  {"scenario_sha256", p.scenario_sha256},
                  {"seed", p.seed},
                  {"parameters", params},
                  {"walkers", p.walkers},
                  {"sampling_walkers", p.sampling_walkers},
                  {"ensembles", p.ensembles},
                  {"warmup_steps", p.warmup_steps},
                  {"thin", p.thin},
                  {"stretch_a", p.stretch_a},
                  {"mode_jump_fraction", p.mode_jump_fraction},
                  {"kde_fraction", p.kde_fraction},
                  {"kde_bandwidth", p.kde_bandwidth},
                  {"warmup_kernels", p.warmup_kernels},
                  {"init", {{"kind", init_name(p.init)}, {"centre", p.init_centre}, {"radius", p.init_radius}}},
                  {"status", status_name(p.status)},
                  {"threads", p.threads},
                  {"wall_time_s", p.wall_time_s},
                  {"merged_parts", p.merged_parts},
                  {"runs", runs}};
  return j.dump();
}

PosteriorPart part_from_json(std::string_view text, const std::string& file) {
  const Reader rd{file};
  const json j = json::parse(text.begin(), text.end(), nullptr, false);
  if (j.is_discarded()) rd.fail("", "not JSON: expected a partial posterior result");
  if (!j.is_object() || !j.contains("kind") || j["kind"] != kPartKind) rd.fail("kind", "not a partial posterior result");
  if (rd.u64(j, "format", "") != static_cast<std::uint64_t>(kPartFormat)) rd.fail("format", "unknown format version");
  PosteriorPart p;
  p.crashfit_version = rd.str(j, "crashfit_version", "");
  p.scenario_sha256 = rd.str(j, "scenario_sha256", "");
  p.seed = rd.u64(j, "seed", "");
  const json& params = rd.at(j, "parameters", "");
  if (!params.is_array() || params.empty()) rd.fail("parameters", "expected a non-empty array");
  for (std::size_t i = 0; i < params.size(); ++i) {
    const std::string path = "parameters[" + std::to_string(i) + "].";
    p.names.push_back(rd.str(params[i], "name", path));
    const json& lo = rd.at(params[i], "lo", path);
    const json& hi = rd.at(params[i], "hi", path);
    p.lo.push_back(lo.is_null() ? -kInf : rd.number(params[i], "lo", path));
    p.hi.push_back(hi.is_null() ? kInf : rd.number(params[i], "hi", path));
    if (!(p.lo.back() < p.hi.back())) rd.fail(path + "hi", "expected lo < hi");
  }
  const std::size_t d = p.names.size();
  p.walkers = rd.u64(j, "walkers", "");
  p.ensembles = rd.u64(j, "ensembles", "");
  if (p.walkers < 4 || p.walkers % 2 != 0) rd.fail("walkers", "expected an even number >= 4");
  p.sampling_walkers = rd.u64(j, "sampling_walkers", "");
  if (p.sampling_walkers < 1 || p.sampling_walkers > p.walkers) rd.fail("sampling_walkers", "expected 1 .. walkers");
  p.warmup_steps = rd.u64(j, "warmup_steps", "");
  p.thin = rd.u64(j, "thin", "");
  if (p.thin < 1) rd.fail("thin", "expected at least 1");
  p.stretch_a = rd.number(j, "stretch_a", "");
  p.mode_jump_fraction = rd.number(j, "mode_jump_fraction", "");
  if (!(p.mode_jump_fraction >= 0.0 && p.mode_jump_fraction <= 1.0)) rd.fail("mode_jump_fraction", "expected a share in [0, 1]");
  p.kde_fraction = rd.number(j, "kde_fraction", "");
  if (!(p.kde_fraction >= 0.0 && p.mode_jump_fraction + p.kde_fraction <= 1.0)) {
    rd.fail("kde_fraction", "expected a share in [0, 1 − mode_jump_fraction]");
  }
  p.kde_bandwidth = rd.number(j, "kde_bandwidth", "");
  if (!(p.kde_bandwidth > 0.0) || !std::isfinite(p.kde_bandwidth)) rd.fail("kde_bandwidth", "expected a positive scale");
  p.warmup_kernels = rd.u64(j, "warmup_kernels", "");
  const json& init = rd.at(j, "init", "");
  const std::string kind = rd.str(init, "kind", "init.");
  if (kind == "ball") p.init = InitKind::Ball;
  else if (kind == "prior") p.init = InitKind::Prior;
  else if (kind == "given") p.init = InitKind::Given;
  else rd.fail("init.kind", "expected \"ball\", \"prior\" or \"given\", got \"" + kind + "\"");
  p.init_centre = rd.numbers(init, "centre", "init.");
  p.init_radius = rd.numbers(init, "radius", "init.");
  const std::string status = rd.str(j, "status", "");
  if (status == "ok") p.status = SamplerStatus::Ok;
  else if (status == "init_failed") p.status = SamplerStatus::InitFailed;
  else if (status == "ess_not_reached") p.status = SamplerStatus::EssNotReached;
  else rd.fail("status", "unknown status \"" + status + "\"");
  p.threads = static_cast<unsigned>(rd.u64(j, "threads", ""));
  p.wall_time_s = rd.number(j, "wall_time_s", "");
  p.merged_parts = rd.u64(j, "merged_parts", "");
  const json& runs = rd.at(j, "runs", "");
  if (!runs.is_array()) rd.fail("runs", "expected an array");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string path = "runs[" + std::to_string(i) + "].";
    const json& r = runs[i];
    EnsembleDraws e;
    e.index = rd.u64(r, "ensemble", path);
    if (e.index >= p.ensembles) rd.fail(path + "ensemble", "outside the study's ensembles");
    if (i > 0 && e.index <= p.runs.back().index) rd.fail(path + "ensemble", "expected increasing ensemble numbers");
    e.steps_done = rd.u64(r, "steps_done", path);
    e.stored_steps = rd.u64(r, "stored_steps", path);
    e.warmup = rd.counts(r, "warmup", path);
    e.sampling = rd.counts(r, "sampling", path);
    e.init_outside = rd.u64(r, "init_outside", path);
    e.init_failed = rd.u64(r, "init_failed", path);
    e.state_theta = rd.numbers(r, "state_theta", path);
    e.state_log_density = rd.numbers(r, "state_log_density", path);
    e.kernels = rd.numbers(r, "kernels", path);
    if (e.kernels.size() % d != 0 || e.kernels.size() / d > std::max<std::uint64_t>(p.warmup_kernels, p.walkers) ||
        (p.warmup_kernels == 0 && !e.kernels.empty())) {
      rd.fail(path + "kernels", "expected whole points of the parameters, at most warmup_kernels of them");
    }
    e.theta = rd.numbers(r, "theta", path);
    e.log_density = rd.numbers(r, "log_density", path);
    if (e.state_theta.size() != p.walkers * d || e.state_log_density.size() != p.walkers) {
      rd.fail(path + "state_theta", "expected walkers × parameters values");
    }
    if (e.theta.size() != e.stored_steps * p.sampling_walkers * d || e.log_density.size() != e.stored_steps * p.sampling_walkers) {
      rd.fail(path + "theta", "expected stored_steps × sampling_walkers × parameters values");
    }
    p.runs.push_back(std::move(e));
  }
  return p;
}

}  // namespace crashfit::uncertainty
