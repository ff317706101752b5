#!/usr/bin/env bash
# One shard of a glassbot sweep per task of a Slurm job array:
#   sbatch --array=0-$((N-1)) scripts/slurm/sweep.sbatch SWEEP.yaml OUTDIR [glassbot sweep flags]
# Task I of N runs the ids with id mod N = I into OUTDIR/shard-I, with --resume, so a requeued
# or resubmitted task continues where it stopped. Then join and report:
#   glassbot sweep merge OUTDIR/shard-* --out OUTDIR/merged && glassbot sweep report OUTDIR/merged
# The executable is $GLASSBOT if set, else `glassbot` on PATH, else the repository's own build.
# Relative paths resolve against the submit directory (sbatch starts the task there).
#SBATCH --job-name=glassbot-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 SWEEP.yaml OUTDIR [glassbot sweep flags]" >&2
  exit 2
fi
sweep=$1
out=$2
shift 2
index=${SLURM_ARRAY_TASK_ID:?not a job array task: submit with sbatch --array=0-(N-1)}
count=${SLURM_ARRAY_TASK_COUNT:?not a job array task: submit with sbatch --array=0-(N-1)}

exe=${GLASSBOT:-}
if [ -z "$exe" ]; then
  if command -v glassbot > /dev/null; then
    exe=$(command -v glassbot)
  else
    # sbatch runs a copy of this script; the original (and its repository) is the job's Command
    script=$(scontrol show job "${SLURM_JOB_ID:-0}" 2> /dev/null | sed -n 's/^ *Command=\([^ ]*\).*/\1/p')
    for root in "$(dirname "${script:-.}")/../.." "${SLURM_SUBMIT_DIR:-.}"; do
      if [ -x "$root/build/release/cli/glassbot" ]; then
        exe="$root/build/release/cli/glassbot"
        break
      fi
    done
  fi
fi
if [ -z "$exe" ]; then
  echo "sweep.sbatch: no glassbot executable: set GLASSBOT, put glassbot on PATH or build the repository" >&2
  exit 2
fi

echo "sweep.sbatch: task $index/$count on $(hostname): $exe sweep $sweep --out $out/shard-$index"
exec "$exe" sweep "$sweep" --out "$out/shard-$index" --shard "$index/$count" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume "$@"
