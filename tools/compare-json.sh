#!/usr/bin/env bash
# Writes the JSON of every crashfit subcommand on the bundled scenario into a folder, without the
# wall times and the version, so that the outputs of two builds can be compared bit for bit:
#   tools/compare-json.sh OUT_DIR [CRASHFIT]      (CRASHFIT defaults to build/crashfit)
#   diff -r before/ after/
# Beside the JSON it keeps the files that --out and --synthesize write (paths CSV, SVG), which
# print the same numbers with fewer digits. Thread counts are fixed, so the result does not depend
# on the machine (it does not depend on the count either; see CONVENTIONS.md, Reproducibility).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(realpath -m "${1:?usage: tools/compare-json.sh OUT_DIR [CRASHFIT]}")
bin=${2:-build/crashfit}
scenario=scenarios/iptm-2018-test3.toml
pulse_csv=scenarios/iptm-2018-test3-pulse-A.csv
rm -rf "$out"
mkdir -p "$out/files"

# Drops the keys that differ between two runs of the same code: wall times and the version (in
# indented and in one-line JSON alike).
strip() {
  sed -E 's/"crashfit_version": ?"[^"]*",?//g; s/"(wall_time_s|wall_s|profile_wall_s)": ?[-+0-9.eE]+,?//g'
}

run() {  # run NAME ARGS...: stdout through strip into NAME.json; stderr kept apart
  local name=$1
  shift
  echo "compare-json: $name" >&2
  "$bin" "$@" 2>"$out/$name.stderr" | strip >"$out/$name.json"
}

run correct correct "$scenario" --json
run impact impact "$scenario" --json
run simulate simulate "$scenario" --json --out "$out/files/simulate"
run simulate-resolve simulate "$scenario" --json --resolve-contacts
run fit fit "$scenario" --json --out "$out/files/fit"
run mc mc "$scenario" --json --trials 20000 --threads 2 --out "$out/files/mc"
run mc-cuts mc "$scenario" --json --trials 2000 --threads 2 --cuts
run mc-weight mc "$scenario" --json --trials 300 --threads 2 --weight likelihood
run cuts cuts "$scenario" --json --samples 500 --threads 2
run map map "$scenario" --json --out "$out/files/map"
for edr in A B C D; do
  run "pulse-$edr" pulse "$pulse_csv" --scenario "$scenario" --edr "$edr" --json --out "$out/files/pulse-$edr"
done
# The synthesised pulse's JSON names the CSV it wrote; a fixed relative name keeps it comparable.
top=$PWD
bin_abs=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
echo "compare-json: pulse-synth" >&2
(cd "$out/files" && "$bin_abs" pulse --scenario "$top/$scenario" --edr A --synthesize synth-A.csv --json) \
  2>"$out/pulse-synth.stderr" | strip >"$out/pulse-synth.json"
run pulse-sweep pulse --scenario "$scenario" --edr A --sweep --json
run posterior posterior "$scenario" --json --draws 2000 --threads 2 --out "$out/files/posterior"
run posterior-edr posterior "$scenario" --variant edr_A --json --draws 1000 --threads 2 --probability "buick.speed > 30 mph"
# The case report is one HTML page; its provenance block carries the version and the wall times.
echo "compare-json: report" >&2
"$bin" report "$scenario" --out "$out/files/report" --posterior-draws 1000 2>"$out/report.stderr" >/dev/null
echo "compare-json: wrote $out" >&2
