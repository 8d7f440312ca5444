#!/usr/bin/env bash
# The study's full experiment (configs/paper.toml) with a plain mpirun host file, for
# clusters without a scheduler. Run from the repository root:
#   examples/slurm/paper-mpirun.sh examples/slurm/hosts.example [NP]
# NP defaults to the sum of the slots in the host file (+1 for the coordinator, rank 0,
# which is mostly asleep and may share a core). When the job dies (a node fails, it is
# killed) the loop starts it again with --resume, which continues from
# runs/paper/experiment.sqlite without losing finished evaluations; at most RETRIES times.
set -euo pipefail
hostfile="${1:?usage: $0 HOSTFILE [NP]}"
slots=$(awk '!/^#/ && NF { n = 1; for (i = 2; i <= NF; ++i) if ($i ~ /^slots=/) { sub(/slots=/, "", $i); n = $i } s += n } END { print s + 0 }' "$hostfile")
np="${2:-$((slots + 1))}"
retries="${RETRIES:-20}"
for ((attempt = 0; attempt <= retries; ++attempt)); do
  echo "== $(date -u +%FT%TZ) attempt $attempt: mpirun -np $np on $hostfile"
  if mpirun --hostfile "$hostfile" --oversubscribe -np "$np" \
      tarsus experiment configs/paper.toml --mpi --resume --threads 1; then
    exit 0
  fi
  sleep 30
done
echo "giving up after $retries restarts" >&2
exit 1
