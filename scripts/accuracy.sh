#!/usr/bin/env bash
# Regenerates the accuracy-against-cost study of docs/accuracy.md: runs the sweeps of
# configs/sweeps/ with `crackle sweep`, copies their figures and tables into docs/figures/,
# and rewrites docs/accuracy.md from the numbers.
#   scripts/accuracy.sh [BUILD_DIR]      (default: build; one thread per run)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
crackle="$build/bin/crackle"
python=/usr/bin/python3
[ -x "$crackle" ] || { echo "accuracy.sh: no $crackle (build it first)" >&2; exit 2; }
out="$root/out/accuracy"
figures="$root/docs/figures"
mkdir -p "$out" "$figures"
for sweep in p_wave_h p_wave_safety p_wave_seed p_wave_width brazilian_h brazilian_safety fracture_energy_h \
    fracture_energy_safety sneddon_h kgd_h; do
  "$crackle" sweep "$root/configs/sweeps/$sweep.yaml" --out "$out/$sweep" --threads 1
  cp "$out/$sweep/sweep.csv" "$figures/accuracy_$sweep.csv"
  # The width sweep's parameters are geometry lists: its figure says nothing the table does not.
  [ "$sweep" = p_wave_width ] || cp "$out/$sweep/sweep.png" "$figures/accuracy_$sweep.png"
done
"$python" "$root/scripts/accuracy_report.py" "$figures" "$root/docs/accuracy.md"
echo "wrote $root/docs/accuracy.md and $figures/accuracy_*.png"
