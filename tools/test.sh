#!/usr/bin/env bash
# Sets up the machine, builds, and runs every test: the normal build, then the whole suite again
# under AddressSanitizer + UndefinedBehaviorSanitizer, then the case report in headless chromium,
# then each fuzz target for 20 s, then each benchmark briefly.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each stage's start, with the seconds since the start, so a slow CI run shows where the time went.
stage() { echo "test: [${SECONDS} s] $*" >&2; }

stage "setup and build (tools/setup.sh)"
CRASHFIT_EXTRA_PACKAGES=chromium bash tools/setup.sh
stage "the test suite"
ctest --test-dir build --output-on-failure -j"$(nproc)"

# The case report in a real browser (tests/browser/report_test.mjs): Debian's chromium, headless,
# driven by playwright-core from npm (it downloads no browser). Skipped, loudly, only when chromium
# cannot be installed. Regenerate the README's screenshot with
#   node tests/browser/report_test.mjs out/report.html --screenshot docs/img/report.png
stage "the case report in a browser"
if ! [ -x /usr/bin/chromium ]; then
  as_root=()
  [ "$(id -u)" -eq 0 ] || as_root=(sudo)
  echo "test: installing chromium for the browser test" >&2
  { "${as_root[@]}" apt-get update -q &&
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends chromium; } || true
fi
if [ -x /usr/bin/chromium ]; then
  node_major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
  if [ "$node_major" -lt 20 ]; then
    echo "test: the browser test needs Node.js >= 20 with npm (playwright-core); found ${node_major}" >&2
    exit 1
  fi
  (cd tests/browser && npm ci --no-audit --no-fund --loglevel=error)
  # A short posterior (the page's Posterior section and its pictures, ~3 s instead of ~30 s).
  build/crashfit report scenarios/iptm-2018-test3.toml --out build/browser-report --posterior-draws 4000
  node tests/browser/report_test.mjs build/browser-report/report.html
else
  echo "################################################################################" >&2
  echo "test: SKIPPED the browser test of the case report: chromium could not be installed" >&2
  echo "################################################################################" >&2
fi

# The sanitizer build at -O1 with line tables only (-g1): with ASan, -O2 -g compiles about 2.7
# times slower (57 s against 21 s for app/src/report_command.cpp) and the suite still runs in under a
# minute at -O1; -g1 keeps file:line in the sanitizers' stack traces.
stage "the sanitizer build (ASan + UBSan) and the test suite under it"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DCRASHFIT_SANITIZE=ON -DCRASHFIT_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
# The six longest tests run in the normal build only: under the sanitizers they take 190 of the
# suite's 390 processor-seconds (measured on the 2-core machine: TireContinuity's dense sweep 70 s,
# the two IPTM fit acceptances 39 s and 32 s, the US-units scan of every subcommand 23 s, the spec
# scenario through every subcommand 17 s, the CLI fit with its report 12 s), and they run code that
# shorter tests run under the sanitizers too (the tire's branches in TireInvariants.* and TireBrush.*, the fit in
# Fit.Deterministic and Fit.Synthetic*, each subcommand in Cli.*).
sanitizer_skip='^(TireContinuity\.NoJumpAcrossAnyBranchSurface|Fit\.IptmLaboratoryAcceptance|Fit\.IptmRealCaseAcceptance'
sanitizer_skip+='|UnitsScan\.EverySubcommandOnUsScenariosPrintsNoSiUnit|Vehicles\.SpecScenarioRunsEverySubcommand'
sanitizer_skip+='|Cli\.FitWritesTheJsonAndTheReport'
# The four statistical posteriors on the full simulator (1600-3200 draws, 2-4 s each here, 15-28 s
# under the sanitizers): the sampler and the event target run under the sanitizers in
# EventPosterior's other tests and in PosteriorCommand.*.
sanitizer_skip+='|EventPosterior\.NormalPriorAndRecordedSpeedGiveTheConjugatePosterior|EventPosterior\.ATargetsSigmaReplacesItsTolerance'
sanitizer_skip+='|EventPosterior\.AnEstimatedYawInertiaHasTheMeasuredSpreadAsItsPrior|EventPosterior\.TheProbabilityOfAStatementIsTheShareOfDraws'
# The event's calibration at CI's small N (about 115 s in the normal build) and the IPTM intervals of
# issue 15's check 3 (seven posteriors, about 70 s): EventSbc's synthetic-evidence test, the
# posteriors above and PosteriorCommand's other tests run the same code under the sanitizers.
sanitizer_skip+='|EventSbc\.TheTboneCalibratesAtCisSmallN|PosteriorCommand\.IptmIntervalsHoldTheVBoxSpeed)$'
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$(nproc)" -E "$sanitizer_skip"

# Fuzzing: each libFuzzer target (fuzz/) for a bounded time from its seed corpus, built with clang
# in build-fuzz/ (coverage, ASan, UBSan). New inputs go to a scratch directory, not the committed
# corpus; a crash, a sanitizer report, a leak or a hang (-timeout) fails the run and saves the input
# in build-fuzz/findings/ (replay it with the target's binary; add it to a regression test).
stage "the fuzz targets"
fuzz_targets=(scenario_load_fuzz units_parse_fuzz edr_pulse_fuzz specs_table_fuzz)
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DCRASHFIT_FUZZ=ON -DCRASHFIT_BUILD_TESTS=OFF -DCRASHFIT_BUILD_BENCH=OFF \
  -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${fuzz_targets[@]}"
mkdir -p build-fuzz/findings
# One target per core at a time (libFuzzer runs one thread); each prints its tail when it ends.
# 20 s per target, two at a time: in CI the fuzzing is a regression check from the committed
# corpus; search longer by hand, e.g. build-fuzz/fuzz/<target> -max_total_time=600 fuzz/corpus/<name>.
fuzz_seconds=20
fuzz_one() {
  local t=$1 name=${1%_fuzz} scratch dict=() rc=0
  scratch=$(mktemp -d)
  [ -f "fuzz/$name.dict" ] && dict=(-dict="fuzz/$name.dict")
  "build-fuzz/fuzz/$t" -max_total_time=$fuzz_seconds -rss_limit_mb=2048 -timeout=10 "${dict[@]}" -print_final_stats=1 \
    -artifact_prefix="build-fuzz/findings/$name-" "$scratch" "fuzz/corpus/$name" >"build-fuzz/$name.log" 2>&1 || rc=$?
  rm -rf "$scratch"
  echo "fuzz: $t for $fuzz_seconds s (exit $rc)" >&2
  tail -n 40 "build-fuzz/$name.log"
  return "$rc"
}
fuzz_failed=0
for ((i = 0; i < ${#fuzz_targets[@]}; i += $(nproc))); do
  pids=()
  for t in "${fuzz_targets[@]:i:$(nproc)}"; do
    fuzz_one "$t" &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || fuzz_failed=1; done
done
if ((fuzz_failed)); then
  echo "test: a fuzz target failed; its input is in build-fuzz/findings/" >&2
  exit 1
fi

# Benchmarks only briefly here: they prove the programs run and print their ratios; measure with
# longer --benchmark_min_time by hand.
stage "the benchmarks, briefly"
for b in build/bench/*_bench; do
  [ -x "$b" ] || continue
  "$b" --benchmark_min_time=0.05
done
stage "all tests passed"
