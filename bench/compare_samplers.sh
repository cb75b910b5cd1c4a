#!/bin/sh
# SPDX-License-Identifier: MIT
# freqmc's per-pixel Sobol' query beside OpenQMC's, in one binary and one run, built
# for this CPU (-march=native), for generic x86-64 (no -march), and on x86-64 for
# x86-64-v2 (SSE4.2) and x86-64-v3 (AVX2, FMA).
#   bench/compare_samplers.sh [build directory]   (default build-peers)
# Clones OpenQMC into bench/.peers/openqmc (once; OPENQMC_GIT names another source),
# configures freqmc with FREQMC_OPENQMC_DIR, builds bench_sampler_peers_<build>
# and runs them; prints the ratios, freqmc's time over OpenQMC's.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build-peers}
peers="$here/.peers"
if [ ! -d "$peers/openqmc" ]; then
  mkdir -p "$peers"
  git clone --depth 1 "${OPENQMC_GIT:-https://github.com/AcademySoftwareFoundation/openqmc}" "$peers/openqmc"
fi
cmake -S "$here/.." -B "$build" -DCMAKE_BUILD_TYPE=Release -DFREQMC_OPENQMC_DIR="$peers/openqmc" >/dev/null
flavours="native generic"
case "$(uname -m)" in x86_64|amd64) flavours="$flavours x86-64-v2 x86-64-v3" ;; esac
targets=""
for flavour in $flavours; do targets="$targets bench_sampler_peers_$flavour"; done
# shellcheck disable=SC2086
cmake --build "$build" --target $targets -j2
grep -m1 'model name' /proc/cpuinfo 2>/dev/null || true
for flavour in $flavours; do
  "$build/bench/bench_sampler_peers_$flavour" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_out="$build/sampler_peers_$flavour.json" --benchmark_out_format=json >/dev/null
  python3 - "$build/sampler_peers_$flavour.json" "$flavour" <<'PY'
import json, sys
rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("aggregate_name") == "median":
        rows[b["run_name"]] = b.get("ns_per_value", b.get("ns_per_pair"))
best = min(rows["openqmc_pairs"], rows["openqmc_draw4"])
print(f"{sys.argv[2]:9s} ns per value: freqmc value() {rows['freqmc_values']:.2f}, pair() {rows['freqmc_pairs']:.2f}, "
      f"fill() {rows['freqmc_fill']:.2f}; OpenQMC drawSample<2> {rows['openqmc_pairs']:.2f}, <4> {rows['openqmc_draw4']:.2f}; "
      f"ratio value() {rows['freqmc_values'] / best:.2f}, pair() {rows['freqmc_pairs'] / best:.2f}, "
      f"fill() {rows['freqmc_fill'] / best:.2f}")
print(f"{sys.argv[2]:9s} ns per isolated pair: freqmc {rows['freqmc_pair_isolated']:.1f}, "
      f"OpenQMC {rows['openqmc_pair_isolated']:.1f}, ratio {rows['freqmc_pair_isolated'] / rows['openqmc_pair_isolated']:.2f}")
PY
done
