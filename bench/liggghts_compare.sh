#!/usr/bin/env bash
# Runs LIGGGHTS on shared/anchors/liggghts-gravel-bed.in and then tarsus' bed benchmark
# (the same bed) on one core, one after the other, and prints the processor time (user +
# system, the one-core cost on a shared machine) and the wall time per simulated second of
# both, and the ratio of processor times. Needs the Debian package liggghts (scripts/install-deps.sh --bench) and a built
# bench_gravel (cmake --build BUILD --target bench_gravel).
# Usage: bench/liggghts_compare.sh [BUILD_DIR] [ANCHOR.in]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
anchor=${2:-$here/../shared/anchors/liggghts-gravel-bed.in}
[[ -f $anchor ]] || anchor=/work/shared/anchors/liggghts-gravel-bed.in
exe=$(command -v liggghts || command -v lmp_serial || true)
[[ -n $exe ]] || { echo "liggghts not found (scripts/install-deps.sh --bench)" >&2; exit 2; }
[[ -x $build/bench/bench_gravel ]] || { echo "no $build/bench/bench_gravel" >&2; exit 2; }
build=$(cd "$build" && pwd)  # absolute: the runs below happen in a scratch dir
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$anchor" "$work/in.bed"
cd "$work"
t0=$(date +%s.%N)
OMP_NUM_THREADS=1 /usr/bin/time -f '%U %S' -o lig_time.txt "$exe" -in in.bed -log log.lammps > out.txt
t1=$(date +%s.%N)
lig_wall=$(echo "$t1 - $t0" | bc -l)
lig_cpu=$(awk '{print $1 + $2}' lig_time.txt)
atoms=$(grep -Eo '[0-9]+ atoms' out.txt | tail -1 | grep -Eo '[0-9]+' || echo "?")
OMP_NUM_THREADS=1 "$build/bench/bench_gravel" --benchmark_filter='BM_GravelBedAnchor/1' \
  --benchmark_format=json > ours.json
our_wall=$(python3 -c 'import json;b=json.load(open("ours.json"))["benchmarks"][0];print(b["real_time"])')
our_n=$(python3 -c 'import json;b=json.load(open("ours.json"))["benchmarks"][0];print(int(b["particles"]))')
our_cpu=$(python3 -c 'import json;b=json.load(open("ours.json"))["benchmarks"][0];print(b["cpu_s"])')
# LIGGGHTS simulates 50 001 steps of 2e-5 s = 1.00002 s; ours 1 s.
printf 'LIGGGHTS : %s particles, %.1f s processor, %.1f s wall per simulated s\n' "$atoms" "$lig_cpu" "$lig_wall"
printf 'tarsus   : %s particles, %.1f s processor, %.1f s wall per simulated s\n' "$our_n" "$our_cpu" "$our_wall"
printf 'ratio    : %.1fx less processor time (target >= 5x); wall ratio %.1fx\n' \
  "$(echo "$lig_cpu / $our_cpu" | bc -l)" "$(echo "$lig_wall / $our_wall" | bc -l)"
