#!/usr/bin/env bash
# Throughput of `tarsus evolve` (evaluations per minute) with the threaded evaluator and
# under mpirun, per environment (docs/scaling.md). Usage:
#   bench/mpi_scaling.sh BUILD_DIR ENV POPULATION GENERATIONS [OUT_DIR]
# Environment: CONFIG=F.toml adds --config F.toml (e.g. a tournament of 2 for a population
# of 2); CASES="threads-1 mpi-np3" picks the cases (default: all four).
# Runs, niced: --threads 1; --threads 2; mpirun -np 2 (1 worker rank); mpirun -np 3
# (2 worker ranks). Prints one line per case: evaluations, wall s, user+sys CPU s,
# evaluations per minute, and the 1-minute load average before the case.
set -euo pipefail
build="${1:?build dir}"; env="${2:?env}"; pop="${3:?population}"; gens="${4:?generations}"
out="${5:-/tmp/tarsus_scaling}"
bin="$build/apps/tarsus/tarsus"
mkdir -p "$out"
# run_case NAME "LAUNCHER..." EXTRA_FLAGS...
run_case() {
  local name="$1" launcher="$2"; shift 2
  local dir="$out/$env-$name"
  rm -rf "$dir"
  local load; load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f "%e %U %S" -o "$out/$env-$name.time" nice $launcher "$bin" evolve --env "$env" \
    --population "$pop" --generations "$gens" --seed 5 --out "$dir" ${CONFIG:+--config "$CONFIG"} "$@" >/dev/null 2>"$out/$env-$name.log"
  read -r wall user sys < "$out/$env-$name.time"
  local evals; evals=$(sqlite3 "$dir/experiment.sqlite" "SELECT SUM(evaluations) FROM generations")
  awk -v n="$name" -v e="$evals" -v w="$wall" -v u="$user" -v s="$sys" -v l="$load" -v env="$env" \
    'BEGIN { printf "%-7s %-12s evaluations %4d  wall %8.1f s  cpu %8.1f s  %7.2f eval/min  load %s\n", env, n, e, w, u + s, 60 * e / w, l }'
}
mpi="mpirun --allow-run-as-root --oversubscribe"
for c in ${CASES:-threads-1 mpi-np2 threads-2 mpi-np3}; do
  case "$c" in
    threads-1) run_case threads-1 "" --threads 1 ;;
    threads-2) run_case threads-2 "" --threads 2 ;;
    mpi-np2) run_case mpi-np2 "$mpi -np 2" --mpi --threads 1 ;;
    mpi-np3) run_case mpi-np3 "$mpi -np 3" --mpi --threads 1 ;;
    *) echo "unknown case $c" >&2; exit 2 ;;
  esac
done
