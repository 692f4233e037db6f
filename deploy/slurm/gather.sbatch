#!/bin/bash
# Gathers a planned sweep once its array job has succeeded (submit-sweep.sh submits it with
# --dependency=afterok): OUT_DIR gets what `spectra submit` writes. When points are missing it
# fails and its output names the array indices to resubmit.
#SBATCH --job-name=spectra-gather
#SBATCH --cpus-per-task=1
#SBATCH --output=spectra-gather-%j.out
set -euo pipefail
: "${PLAN_DIR:?set PLAN_DIR to the folder that spectra sweep plan wrote}"
: "${OUT_DIR:?set OUT_DIR to the folder for the EXRs, manifest.json and contact_sheet.png}"
exec "${SPECTRA:-spectra}" sweep gather "$PLAN_DIR" -o "$OUT_DIR"
