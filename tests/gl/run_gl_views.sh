#!/usr/bin/env bash
# The same frames in every view: renders a GL program on our libOSMesa.so.8 in the csim, cycle
# and rtl views (TAILOR_VIEW) and requires the three images to be the same bytes.
#
# run_gl_views.sh PROGRAM LIBRARY_DIR DIR
set -euo pipefail
program=$1 library=$2 dir=$3
mkdir -p "$dir"
for view in csim cycle rtl; do
  echo "== $view"
  LD_LIBRARY_PATH="$library" TAILOR_VIEW=$view TAILOR_STATS="$dir/$view-stats.json" "$program" "$dir/$view.ppm"
done
status=0
for view in cycle rtl; do
  if cmp -s "$dir/csim.ppm" "$dir/$view.ppm"; then
    echo "$view: the same frame as the C-sim, byte for byte"
  else
    echo "$view: the frame DIFFERS from the C-sim's ($(cmp "$dir/csim.ppm" "$dir/$view.ppm" | head -1))"
    status=1
  fi
done
grep -h '"cycles"' "$dir/cycle-stats.json" "$dir/rtl-stats.json" | sed 's/^ */device cycles: /'
exit $status
