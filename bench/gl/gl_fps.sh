#!/usr/bin/env bash
# A GL program's frames per second on Tailor's C-sim (our libOSMesa.so.8) against Mesa's
# llvmpipe on one thread, side by side: the two in turn, RUNS times each, then each scene's
# median fps and the median of the pairwise ratios.
#
# gl_fps.sh GL_FPS LIBRARY_DIR [FRAMES [RUNS]]
set -euo pipefail
program=$1 library=$2 frames=${3:-60} runs=${4:-5}
fps() { sed -E 's/.* ([0-9.]+) fps$/\1/'; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
for scene in vis ir; do
  ours=() mesa=() ratio=()
  for ((k = 0; k < runs; ++k)); do
    m=$(GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 "$program" "$scene" "$frames" | fps)
    o=$(LD_LIBRARY_PATH="$library" TAILOR_VIEW=csim "$program" "$scene" "$frames" | fps)
    mesa+=("$m") ours+=("$o") ratio+=("$(awk -v a="$o" -v b="$m" 'BEGIN {printf "%.3f", a / b}')")
    echo "  $scene run $((k + 1))/$runs: llvmpipe $m fps, Tailor csim $o fps" >&2
  done
  printf '%s: %d frames, %d runs each: llvmpipe (one thread) median %s fps, Tailor csim median %s fps, ratio %sx (min %s, max %s)\n' \
    "$scene" "$frames" "$runs" "$(printf '%s\n' "${mesa[@]}" | median)" "$(printf '%s\n' "${ours[@]}" | median)" \
    "$(printf '%s\n' "${ratio[@]}" | median)" "$(printf '%s\n' "${ratio[@]}" | sort -g | head -1)" "$(printf '%s\n' "${ratio[@]}" | sort -g | tail -1)"
done
