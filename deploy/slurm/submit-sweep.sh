#!/bin/bash
# Submits a planned sweep to Slurm: an array job of its tasks, at most PARALLEL at once, and a
# gather job that runs when every task has succeeded. Prints the two job ids.
#
#   spectra sweep plan scene.xml --sweep thickness=0:1500:10 --spp 256 --points-per-task 4 -o /shared/plan
#   deploy/slurm/submit-sweep.sh /shared/plan /shared/out 50
#
# Extra arguments go to both sbatch calls (e.g. --partition=cpu --account=lab).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 PLAN_DIR OUT_DIR [PARALLEL] [sbatch options...]" >&2
  exit 2
fi
plan_dir=$(cd "$1" && pwd)
out_dir=$2
parallel=${3:-50}
shift $(( $# < 3 ? $# : 3 ))
here=$(cd "$(dirname "$0")" && pwd)
tasks=$(sed -n 's/^ *"tasks": *\([0-9][0-9]*\),*$/\1/p' "$plan_dir/plan.json")
if [ -z "$tasks" ]; then
  echo "$0: no task count in $plan_dir/plan.json" >&2
  exit 2
fi
array=$(sbatch --parsable "$@" --array="0-$((tasks - 1))%$parallel" \
  --export="ALL,PLAN_DIR=$plan_dir" "$here/sweep.sbatch")
gather=$(sbatch --parsable "$@" --dependency="afterok:${array%%;*}" \
  --export="ALL,PLAN_DIR=$plan_dir,OUT_DIR=$out_dir" "$here/gather.sbatch")
echo "array job $array ($tasks tasks, $parallel at once), gather job $gather"
