#!/usr/bin/env bash
# One GL comparison test: renders a program with llvmpipe, softpipe and "ours", then compares.
#
# run_gl_test.sh COMPARE PROGRAM NAME DIR RESULTS OURS PSNR [REFERENCE_PRELOAD]
#   COMPARE  the gl_compare executable        PROGRAM  the test program (writes a PPM)
#   NAME     the test's name                  DIR      where this test's images go
#   RESULTS  where NAME.json goes (one line)  PSNR     gl_compare's --psnr bar in dB
#   OURS     what renders the image under test:
#              llvmpipe | softpipe           the system Mesa itself (to test this harness)
#              library:<dir>                 LD_LIBRARY_PATH=<dir> (a libOSMesa.so.8 there)
#              preload:<libOSMesa.so.8>      LD_PRELOAD=<file>
#   REFERENCE_PRELOAD  if given, llvmpipe's and softpipe's runs have LD_PRELOAD=<it>, for a
#              program that links libGL before libOSMesa (preload_glu).
# With GL_TEST_GREY=1 in the environment (a grey configuration, TAILOR_CONFIG=ir), every image
# is compared as its luma, and there is no RGB555 ceiling; with GL_TEST_NO_CEILING=1 (a
# configuration of 8-bit channels, TAILOR_CONFIG=gv32) there is none either.
# Also reports, never fails on, llvmpipe's image quantised to RGB555 against the same references
# (RESULTS/NAME.rgb555.json): the ceiling that the gv configuration's frame puts on ours.
set -euo pipefail
compare=$1 program=$2 name=$3 dir=$4 results=$5 ours=$6 psnr=$7 reference_preload=${8:-}
mkdir -p "$dir" "$results"
rm -f "$dir"/*.ppm "$dir"/*.png "$results/$name.json" "$results/$name.rgb555.json"

reference=()
if [[ -n $reference_preload ]]; then reference=(LD_PRELOAD="$reference_preload"); fi

run() { # run <label> <env assignments...>: renders $dir/<label>.ppm
  local label=$1
  shift
  echo "== $label: env $* $(basename "$program")"
  env "$@" "$program" "$dir/$label.ppm"
}

run llvmpipe "${reference[@]}" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0
run softpipe "${reference[@]}" GALLIUM_DRIVER=softpipe
case $ours in
  llvmpipe) run ours "${reference[@]}" GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 ;;
  softpipe) run ours "${reference[@]}" GALLIUM_DRIVER=softpipe ;;
  library:*) run ours LD_LIBRARY_PATH="${ours#library:}" TAILOR_CONFIG="${TAILOR_CONFIG:-gv}" \
    TAILOR_STATS="$dir/ours-stats.json" ;;
  preload:*) run ours LD_PRELOAD="${ours#preload:}" TAILOR_CONFIG="${TAILOR_CONFIG:-gv}" \
    TAILOR_STATS="$dir/ours-stats.json" ;;
  *) echo "run_gl_test.sh: unknown OURS '$ours'" >&2; exit 2 ;;
esac
references=(--llvmpipe "$dir/llvmpipe.ppm" --softpipe "$dir/softpipe.ppm" --psnr "$psnr")
if [[ ${GL_TEST_GREY:-0} == 1 ]]; then
  references+=(--grey)
elif [[ ${GL_TEST_NO_CEILING:-0} == 1 ]]; then
  echo "== no RGB555 ceiling: the configuration has 8-bit channels"
else
  echo "== the ceiling: llvmpipe quantised to RGB555 (reported only)"
  "$compare" --report-only --quantise-ours-rgb555 --name "$name" --ours-label llvmpipe-rgb555 --ours "$dir/llvmpipe.ppm" \
    "${references[@]}" --json "$results/$name.rgb555.json"
fi
echo "== the test"
"$compare" --name "$name" --ours-label "${ours%%:*}" --ours "$dir/ours.ppm" "${references[@]}" \
  --diff "$dir/diff.png" --json "$results/$name.json"
