#!/usr/bin/env bash
# Whether the posterior's reported Monte Carlo standard errors are right on the IPTM posterior (a)
# (docs/validation.md, "Are the ESS and the MCSE right"): the default run with
# seeds 101..100+N, and one run 16 times as long (seed 7) as the reference. Prints, per parameter,
# the spread of the mean and the 2.5/97.5 % quantiles over the seeds divided by the RMS of their
# reported MCSEs, and the RMS and mean of z = (run − reference)/√(MCSE² + MCSE_ref²); both should be
# near 1 (with N = 24, inside [0.72, 1.28] 95 % of the time). About 12 min on 2 cores for N = 24.
# Usage: tools/check-posterior-mcse.sh [BIN] [OUT] (N from MCSE_SEEDS, default 24)
set -euo pipefail
bin=${1:-build/crashfit}
out=${2:-build/check-posterior-mcse}
scenario=scenarios/iptm-2018-test3.toml
n=${MCSE_SEEDS:-24}
mkdir -p "$out"
grep -q '^seed = ' "$scenario" || { echo "check-posterior-mcse: no 'seed = ' line in $scenario" >&2; exit 2; }
run() {  # seed, extra arguments
  local s=$1; shift
  sed "s/^seed = .*/seed = $s/" "$scenario" > "$out/seed-$s.toml"
  "$bin" posterior "$out/seed-$s.toml" --json "$@" > "$out/seed-$s.json" 2> "$out/seed-$s.err" || echo "seed $s: exit $?" >&2
}
for s in $(seq 101 $((100 + n))); do run "$s"; done
run 7 --draws 1024000
python3 - "$out" "$n" <<'PY'
import json, math, sys, os
out, n = sys.argv[1], int(sys.argv[2])
def load(seed):
    path = os.path.join(out, f"seed-{seed}.json")
    if os.path.getsize(path) == 0:
        print(f"check-posterior-mcse: seed {seed} wrote no result (see {path[:-5]}.err); left out", file=sys.stderr)
        return None
    return json.load(open(path))
ref = load(7)
if ref is None:
    sys.exit(1)
runs = [j for j in map(load, range(101, 101 + n)) if j is not None]
if len(runs) < 2:
    sys.exit("check-posterior-mcse: fewer than 2 runs gave a result")
n = len(runs)
print("| parameter | mean: spread / MCSE | mean: RMS z | 2.5 %: spread / MCSE | 2.5 %: RMS z, mean z | 97.5 %: spread / MCSE | 97.5 %: RMS z, mean z |")
print("|---|---|---|---|---|---|---|")
for name in [p["name"] for p in ref["parameters"]]:
    cells = []
    r = next(p for p in ref["parameters"] if p["name"] == name)
    for stat, mc in [("mean", "mcse_mean"), ("q025", "mcse_q025"), ("q975", "mcse_q975")]:
        v = [next(p for p in j["parameters"] if p["name"] == name) for j in runs]
        x = [p[stat] for p in v]
        e = [p[mc] for p in v]
        m = sum(x) / n
        spread = math.sqrt(sum((a - m) ** 2 for a in x) / (n - 1))
        rms = math.sqrt(sum(a * a for a in e) / n)
        z = [(a - r[stat]) / math.sqrt(b * b + r[mc] ** 2) for a, b in zip(x, e)]
        zr = math.sqrt(sum(t * t for t in z) / n)
        cells.append(f"{spread / rms:.2f}")
        cells.append(f"{zr:.2f}" if stat == "mean" else f"{zr:.2f}, {sum(z) / n:+.2f}")
    print(f"| {name} | " + " | ".join(cells) + " |")
rh = [max(p["rhat"] for p in j["parameters"]) for j in runs]
es = [min(p["ess_bulk"] for p in j["parameters"]) for j in runs]
print(f"{n} runs; largest R-hat {min(rh):.2f}-{max(rh):.2f}, smallest bulk ESS {min(es):.0f}-{max(es):.0f}; reference R-hat "
      f"{min(p['rhat'] for p in ref['parameters']):.3f}-{max(p['rhat'] for p in ref['parameters']):.3f}")
PY
