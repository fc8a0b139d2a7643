#!/usr/bin/env bash
# Every shipped module (rtl/*.v) through synth_ice40 with its checks, as ctest's rtl.<module>
# tests do for a sample (the rest there stop before LUT mapping): prints each module's iCE40
# cells and the seconds Yosys took, with progress on stderr.
#   bench/rtl_synth.sh [RTL_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
rtl="${1:-$root/rtl}"
files=("$rtl"/*.v)
printf '%-40s %8s %8s %8s %8s %7s\n' module SB_LUT4 SB_DFF* SB_MAC16 SB_RAM40 seconds
n=0
for v in "${files[@]}"; do
  n=$((n + 1))
  module="$(basename "$v" .v)"
  echo "rtl_synth: [$n/${#files[@]}] $module" >&2
  start=$(date +%s%N)
  out="$("$root/scripts/check-verilog" "$v")"
  tenths=$((($(date +%s%N) - start) / 100000000))
  # Cells of a kind (a prefix: SB_DFF sums every flip-flop variant).
  cell() { awk -v c="$1" 'index($1, c) == 1 { v += $NF } END { print v + 0 }' <<<"$out"; }
  printf '%-40s %8s %8s %8s %8s %5d.%d\n' "$module" "$(cell SB_LUT4)" "$(cell SB_DFF)" "$(cell SB_MAC16)" \
    "$(cell SB_RAM40_4K)" $((tenths / 10)) $((tenths % 10))
done
