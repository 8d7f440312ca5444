#!/usr/bin/env bash
# The study's experiment at workstation scale (docs/results.md, issue #10), end to end:
#   experiment (configs/study-workstation.toml: 3 environments × 5 repeats × 15
#   generations) → cross-evaluation (as the study: one stride, the diagonal stored) and the
#   same on 4 gravel lanes no leg was selected on (`--lanes 4`, ~20 min more) → comparison
#   tables → HTML report → best legs.
# About a day on 2 cores (measured in the study's run, two runs at a time beside other
# work: soil 0.08 h, gravel 23.2 h and water 21.2 h of run time, ~22 h of the two cores);
# `nice` it to keep the machine usable. Re-running continues where it stopped: finished
# runs are skipped, a killed run resumes from its last stored evaluation, and the cross
# table is cached in the store. Where a checkpoint folder exists (scripts/checkpoint.sh;
# the study's complete one is in git history at c34b6a5, docs/results.md) and the run
# directory does not, the store is first rebuilt from it.
#
# Usage: scripts/study-workstation.sh [REPORT_DIR]   (default docs/results/study-workstation)
# Environment: TARSUS (the binary; default build/apps/tarsus/tarsus, built if missing);
# STUDY_CONFIG, STUDY_RUN and STUDY_CHECKPOINT replace the config, its run directory and
# the checkpoint folder (the tests run the pipeline on a small config).
set -euo pipefail
cd "$(dirname "$0")/.."
config=${STUDY_CONFIG:-configs/study-workstation.toml}
run=${STUDY_RUN:-runs/study-workstation}
checkpoint=${STUDY_CHECKPOINT:-checkpoints/study-workstation}
out=${1:-docs/results/study-workstation}
tarsus=${TARSUS:-build/apps/tarsus/tarsus}

if [ ! -x "$tarsus" ]; then
  scripts/install-deps.sh
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j"$(nproc)" --target tarsus
  tarsus=build/apps/tarsus/tarsus
fi
if [ ! -e "$run/experiment.sqlite" ] && [ -e "$checkpoint/store.sql" ]; then
  echo "study: rebuilding $run from $checkpoint"
  scripts/checkpoint.sh restore "$checkpoint" "$run"
fi

step() { echo "study: $* ($(date -u +%FT%TZ))"; }
step "experiment"
"$tarsus" experiment "$config" --out "$run"
step "cross-evaluation"
"$tarsus" cross "$run"
mkdir -p "$out"
# The stock legs' results of each environment in the experiment (baselines/results/): on
# the 4 held-out lanes of the --lanes 4 tables where there is such a file (gravel: then
# both sides of its evolved-against-stock row are the same 4 lanes, docs/baselines.md).
baselines=()
for env in $(sqlite3 -readonly "$run/experiment.sqlite" "SELECT DISTINCT env FROM runs ORDER BY env"); do
  if [ -e "baselines/results/$env-lanes4.json" ]; then
    baselines+=(--baseline "baselines/results/$env-lanes4.json")
  elif [ -e "baselines/results/$env.json" ]; then
    baselines+=(--baseline "baselines/results/$env.json")
  fi
done
# (and what an atomic write killed midway leaves: .NAME.tmpPID, in the report's folders too)
trap 'rm -f "$out"/*.tmp; find "$out" -type f -name ".*.tmp[0-9]*" -delete 2>/dev/null || true' EXIT
step "cross-evaluation on 4 held-out gravel lanes"
"$tarsus" cross "$run" --lanes 4
# Both cross tables come from the store's cache from here on.
step "comparison tables → $out/compare.txt, compare.json"
"$tarsus" compare "$run" --lanes 4 "${baselines[@]}" > "$out/compare.txt.tmp"
"$tarsus" compare "$run" --lanes 4 "${baselines[@]}" --json > "$out/compare.json.tmp"
mv "$out/compare.txt.tmp" "$out/compare.txt"
mv "$out/compare.json.tmp" "$out/compare.json"
step "report → $out/index.html"
"$tarsus" report "$run" --lanes 4 "${baselines[@]}" -o "$out"
step "best legs → $out/best"
# Printable (the mounting plate added) and re-evaluable (the voxels they were evaluated with).
"$tarsus" export "$run" --best --svg --bracket --voxels -o "$out/best"
step "done: $out/index.html, $out/compare.txt, $out/best/"
