#!/bin/bash
# One Slurm array task per task of a plan that `spectra sweep plan` wrote to shared storage:
#
#   sbatch --array=0-$((TASKS - 1))%PARALLEL --export=ALL,PLAN_DIR=/shared/plan sweep.sbatch
#
# Each array index renders its points of the plan ($SLURM_ARRAY_TASK_ID picks them) on the
# CPUs Slurm gives it. A rerun or a resubmitted index skips the points already done, so
# resubmitting the indices that `spectra sweep gather` prints (--array=3,17,42) finishes a sweep
# without rendering anything twice. $SPECTRA names the binary when it is not on PATH.
#SBATCH --job-name=spectra-sweep
#SBATCH --cpus-per-task=2
#SBATCH --output=spectra-sweep-%A_%a.out
set -euo pipefail
: "${PLAN_DIR:?set PLAN_DIR to the folder that spectra sweep plan wrote}"
exec "${SPECTRA:-spectra}" sweep run "$PLAN_DIR" -t "${SLURM_CPUS_PER_TASK:-1}"
