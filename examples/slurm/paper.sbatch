#!/bin/bash
# The study's full experiment (configs/paper.toml) on a Slurm cluster, requeued on
# preemption. Submit from the repository root:   sbatch examples/slurm/paper.sbatch
#
# Rank 0 drives all 30 runs and writes runs/paper/experiment.sqlite; every other rank
# evaluates legs from one shared queue. When the job is preempted or killed, Slurm
# requeues it (--requeue) and the same command continues from the store (--resume):
# finished generations are kept, only the evaluations in flight are redone, and the
# results equal those of an uninterrupted run. The log is appended to (--open-mode).
#SBATCH --job-name=tarsus-paper
#SBATCH --ntasks=61                 # 1 coordinator (mostly asleep) + 60 evaluation ranks
#SBATCH --cpus-per-task=1           # evaluation threads per rank (passed as --threads)
#SBATCH --mem-per-cpu=2G
#SBATCH --time=2-00:00:00
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=tarsus-paper.log
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
echo "== $(date -u +%FT%TZ) job ${SLURM_JOB_ID:-?} start (restart ${SLURM_RESTART_COUNT:-0}) on ${SLURM_JOB_NUM_NODES:-?} nodes"
# OpenMPI from Debian talks to srun through PMIx; use --mpi=pmi2 where the site has no PMIx.
srun --mpi=pmix tarsus experiment configs/paper.toml --mpi --resume \
  --threads "${SLURM_CPUS_PER_TASK:-1}"
echo "== $(date -u +%FT%TZ) job ${SLURM_JOB_ID:-?} done"
