#!/usr/bin/env bash
# Issue 15's checks 2 and 3. First the simulation-based calibration of the event's posterior
# (tests/inference_event_sbc_test.cpp, the T-bone with unknown speed, friction and impact point),
# with SBC_N replications (default 200, about 6 s each on 2 cores; docs/validation.md). Then the IPTM check: the posterior of the Buick's speed under configurations (a) the real-case
# evidence, (b) (a) plus each EDR's corrected Δv, one at a time and all four, (c) (a) plus the rate
# gyro, each with the default sampler settings (crashfit posterior, 64000 draws). Writes one JSON
# per configuration into OUT (default build/validation-posterior) and prints the table that
# docs/validation.md records. Usage: tools/validate-posterior.sh [BIN] [OUT]
set -euo pipefail
bin=${1:-build/crashfit}
out=${2:-build/validation-posterior}
scenario=scenarios/iptm-2018-test3.toml
mkdir -p "$out"
sbc_test=$(dirname "$bin")/tests/crashfit_inference_tests
if [[ ${SBC_N:-200} != 0 ]]; then
  [[ -x $sbc_test ]] || { echo "validate-posterior: $sbc_test not built (cmake --build build)" >&2; exit 1; }
  CRASHFIT_SBC_REPLICATIONS=${SBC_N:-200} "$sbc_test" --gtest_also_run_disabled_tests --gtest_filter='EventSbc.*' \
    > "$out/sbc.txt" 2>&1 || true
  grep -E '^(SBC of|buick|road|impact)' "$out/sbc.txt" || true
fi
for v in "" edr_A edr_B edr_C edr_D edr_all laboratory; do
  name=${v:-real_case}
  args=("$bin" posterior "$scenario" --json --probability "buick.speed > 30 mph")
  [[ -n $v ]] && args+=(--variant "$v")
  "${args[@]}" > "$out/$name.json" 2> "$out/$name.err" || echo "$name: exit $?" >&2
done
python3 - "$out" <<'PY'
import json, sys, os
out = sys.argv[1]
mph = 0.44704
print("| configuration | median (mph) | 95 % interval (mph) | width (mph) | contains 27 mph | R-hat | ESS bulk | P(> 30 mph) | evaluations | wall (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name in ["real_case", "edr_A", "edr_B", "edr_C", "edr_D", "edr_all", "laboratory"]:
    j = json.load(open(os.path.join(out, name + ".json")))
    q = next(p for p in j["parameters"] if p["name"] == "buick.speed")
    lo, hi, med = q["q025"] / mph, q["q975"] / mph, q["median"] / mph
    p30 = j["probabilities"][0]["p"]
    print(f"| {name} | {med:.1f} | [{lo:.1f}, {hi:.1f}] | {hi-lo:.1f} | {'yes' if lo <= 27 <= hi else 'NO'} | {q['rhat']:.2f} | {q['ess_bulk']:.0f} | {p30:.2f} | {j['evaluations']} | {j['wall_s']:.0f} |")
PY
