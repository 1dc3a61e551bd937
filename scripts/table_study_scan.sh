#!/bin/bash
# The README's table study, the scan part: for every macrocell pitch and camera orientation
# (rotation, mirror) tried, topo-showers -> topo-derive -> topo-tables compare against tables/,
# one line each: pitch, rotation, mirror, mean combinations per bin, mean fraction of the 1-1
# gammas kept, mean Jaccard index of the bins.
#
# Usage: scripts/table_study_scan.sh BUILD_DIR OUT_DIR EVENTS SEED "PITCHES" "ROTATIONS"
set -euo pipefail
if [ $# -ne 6 ]; then
  echo "usage: $0 BUILD_DIR OUT_DIR EVENTS SEED \"PITCHES\" \"ROTATIONS\"" >&2
  exit 2
fi
build=$1 out=$2 events=$3 seed=$4 pitches=$5 rotations=$6
mkdir -p "$out"
printf '%-6s %-8s %-6s %12s %7s %8s\n' pitch rotation mirror combinations kept% Jaccard
for pitch in $pitches; do
  for mirror in false true; do
    for rotation in $rotations; do
      "$build/bin/topo-showers" --events "$events" --seed "$seed" --out "$out/scan_gammas.txt" \
        --cell-pitch "$pitch" --rotation "$rotation" --mirror="$mirror" 2>/dev/null
      derived=$("$build/bin/topo-derive" "$out/scan_gammas.txt" --out "$out/scan_tables" \
        --ring-target | awk '/^mean of/ {print $5, $6}')
      jaccard=$("$build/bin/topo-tables" compare "$(dirname "$0")/../tables" "$out/scan_tables" |
        awk '/^mean Jaccard/ {print $6}')
      printf '%-6s %-8s %-6s %12s %7s %8s\n' "$pitch" "$rotation" "$mirror" $derived "$jaccard"
    done
  done
done
