#include "report/mc_json.h"

#include "mc_quantity.h"
#include "provenance.h"
#include "uncertainty/corridor.h"
#include "uncertainty/mc_shard.h"

namespace crashfit::report {

namespace {

using nlohmann::json;
using namespace mc;  // the quantities as the outputs show them (report/src/mc_quantity.h)

// The JSON key of each quantity (SI; the PDOF in degrees, CONVENTIONS.md's output angles).
const char* json_key(int q) { return q == uncertainty::kPdof ? "pdof_deg" : uncertainty::quantity_key(q); }
double json_value(int q, double si) { return q == uncertainty::kPdof ? si * 180.0 / std::numbers::pi : si; }

json stats_json(const RunResult& run, int q) {
  json o = {{"best", nullptr}, {"min", nullptr}, {"max", nullptr},
            {"p2_5", nullptr}, {"p50", nullptr}, {"p97_5", nullptr}};
  if (has_best(run, q)) o["best"] = json_value(q, run.best.values[static_cast<std::size_t>(q)]);
  if (has_values(run, q)) {
    const QuantityStats& st = run.stats[static_cast<std::size_t>(q)];
    o["min"] = json_value(q, st.min);
    o["max"] = json_value(q, st.max);
    o["p2_5"] = json_value(q, *uncertainty::percentile(st, 25));
    o["p50"] = json_value(q, *uncertainty::percentile(st, 500));
    o["p97_5"] = json_value(q, *uncertainty::percentile(st, 975));
  }
  return o;
}

}  // namespace

json mc_json(const McResult& r, const std::string& version) {
  json j = provenance_json(version, r.scenario_name, r.scenario_file, r.scenario_sha256);
  j["seed"] = r.seed;
  j["trials"] = r.end - r.begin;
  j["trials_requested"] = r.total_trials;
  j["stopped_by_time_budget"] = r.stopped_by_time_budget;
  j["threads"] = r.merged_shards > 0 ? json(nullptr) : json(r.threads);
  j["merged_shards"] = r.merged_shards;
  j["wall_time_s"] = r.wall_time_s;
  j["correction_thresholds"] = {{"singular_det_R", r.correction.singular_det_R},
                                {"warn_det_R", r.correction.warn_det_R}};
  json corridors = json::array();
  for (const auto& c : r.corridors) corridors.push_back(uncertainty::corridor_json(c));
  j["corridors"] = corridors;
  j["selection_cut"] = uncertainty::cut_json(r.cut);
  json inputs = json::array();
  for (const auto& u : r.inputs) inputs.push_back(uncertainty::input_json(u));
  j["inputs"] = inputs;
  j["percentile_method"] =
      "nearest rank, located to a bin of relative width 2^-12 and reported as its centre clamped to [min, max]";
  json edrs = json::array();
  for (const RunResult& x : r.runs) {
    json failed = {{"total", x.failed_total()}};
    for (int i = 0; i < uncertainty::kFailureReasons; ++i)
      failed[uncertainty::failure_name(i)] = x.failed[static_cast<std::size_t>(i)];
    json e = {{"id", x.edr_id},
              {"vehicle", x.vehicle_id},
              {"corridor", uncertainty::corridor_model_name(r.corridors[x.corridor].model)},
              {"corridor_index", x.corridor},
              {"trials", x.trials},
              {"ok", x.trials - x.failed_total() - x.cut},
              {"failed", failed},
              {"rejected_by_cut", x.cut},
              {"near_singular", x.near_singular}};
    for (int q = 0; q < uncertainty::kQuantities; ++q) e[json_key(q)] = stats_json(x, q);
    edrs.push_back(e);
  }
  j["edrs"] = edrs;
  return j;
}

}  // namespace crashfit::report
