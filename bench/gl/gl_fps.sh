#!/usr/bin/env bash
# A GL program's frames per second on Tailor's C-sim (our libOSMesa.so.8) against Mesa's
# llvmpipe on one thread, side by side: the three in turn, RUNS times each, then each scene's
# median fps and the median of the pairwise ratios. Tailor's C-sim runs twice: on the program's
# thread alone (TAILOR_OVERLAP=0), and with the board's side on a thread of its own, overlapped
# with the host's geometry as the board's FPGA is (TAILOR_OVERLAP=1, the default).
# Scenes vis and ir draw through the gv configuration, vis also through gv32 (8 bits a
# channel); ir128, the infrared fly-by at 128x128, through the ir configuration
# (TAILOR_CONFIG=ir, whose C-sim draws a frame's list whole, on the program's thread in both
# modes). GL_FPS_SCENES picks some of the scene:configuration pairs ("vis:gv vis:gv32").
#
# gl_fps.sh GL_FPS LIBRARY_DIR [FRAMES [RUNS]]
set -euo pipefail
program=$1 library=$2 frames=${3:-60} runs=${4:-5}
fps() { sed -E 's/.* ([0-9.]+) fps$/\1/'; }
median() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", a / b}'; }
summary() { # summary <label> <ratios...>: the median ratio and its range
  local label=$1
  shift
  printf '%s %sx (min %s, max %s)' "$label" "$(printf '%s\n' "$@" | median)" "$(printf '%s\n' "$@" | sort -g | head -1)" \
    "$(printf '%s\n' "$@" | sort -g | tail -1)"
}
for entry in ${GL_FPS_SCENES:-vis:gv vis:gv32 ir:gv ir128:ir}; do
  scene=${entry%%:*} config=${entry#*:}
  mesa=() serial=() overlapped=() serial_ratio=() overlapped_ratio=()
  for ((k = 0; k < runs; ++k)); do
    m=$(GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 "$program" "$scene" "$frames" | fps)
    s=$(LD_LIBRARY_PATH="$library" TAILOR_CONFIG=$config TAILOR_VIEW=csim TAILOR_OVERLAP=0 "$program" "$scene" "$frames" | fps)
    o=$(LD_LIBRARY_PATH="$library" TAILOR_CONFIG=$config TAILOR_VIEW=csim TAILOR_OVERLAP=1 "$program" "$scene" "$frames" | fps)
    mesa+=("$m") serial+=("$s") overlapped+=("$o")
    serial_ratio+=("$(ratio "$s" "$m")") overlapped_ratio+=("$(ratio "$o" "$m")")
    echo "  $scene ($config) run $((k + 1))/$runs: llvmpipe $m fps, Tailor csim $s fps (one thread), $o fps (overlapped)" >&2
  done
  printf '%s (%s): %d frames, %d runs each: llvmpipe (one thread) median %s fps; Tailor csim median %s fps on one thread, %s fps overlapped; %s; %s\n' \
    "$scene" "$config" "$frames" "$runs" "$(printf '%s\n' "${mesa[@]}" | median)" "$(printf '%s\n' "${serial[@]}" | median)" \
    "$(printf '%s\n' "${overlapped[@]}" | median)" "$(summary "ratio on one thread" "${serial_ratio[@]}")" \
    "$(summary "ratio overlapped" "${overlapped_ratio[@]}")"
done
