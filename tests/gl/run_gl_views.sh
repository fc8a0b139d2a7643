#!/usr/bin/env bash
# The same frames in every view: renders a GL program on our libOSMesa.so.8 in the C-sim and
# in each view named, and requires each image to be the C-sim's bytes.
#
# run_gl_views.sh PROGRAM LIBRARY_DIR DIR [VIEW ...]
#   VIEW  cycle | rtl        (TAILOR_VIEW), as the hardware draws the frame
#         csim-serial        the C-sim on the calling thread (TAILOR_OVERLAP=0), whose
#                            statistics must be the overlapped C-sim's too
#   (default: csim-serial cycle rtl)
set -euo pipefail
program=$1 library=$2 dir=$3
shift 3
views=("$@")
if [[ ${#views[@]} == 0 ]]; then views=(csim-serial cycle rtl); fi
mkdir -p "$dir"
render() { # render <label> <env assignments...>
  local label=$1
  shift
  echo "== $label"
  env LD_LIBRARY_PATH="$library" TAILOR_STATS="$dir/$label-stats.json" "$@" "$program" "$dir/$label.ppm"
}
render csim TAILOR_VIEW=csim
status=0
for view in "${views[@]}"; do
  case $view in
    csim-serial) render "$view" TAILOR_VIEW=csim TAILOR_OVERLAP=0 ;;
    cycle | rtl) render "$view" TAILOR_VIEW="$view" ;;
    *) echo "run_gl_views.sh: unknown view '$view'" >&2; exit 2 ;;
  esac
  if cmp -s "$dir/csim.ppm" "$dir/$view.ppm"; then
    echo "$view: the same frame as the C-sim, byte for byte"
  else
    echo "$view: the frame DIFFERS from the C-sim's ($(cmp "$dir/csim.ppm" "$dir/$view.ppm" | head -1))"
    status=1
  fi
  if [[ $view == csim-serial ]]; then
    if cmp -s "$dir/csim-stats.json" "$dir/$view-stats.json"; then
      echo "$view: the same statistics as the overlapped C-sim"
    else
      echo "$view: the statistics DIFFER from the overlapped C-sim's:"
      diff "$dir/csim-stats.json" "$dir/$view-stats.json" | head -20 || true
      status=1
    fi
  else
    grep -h '"cycles"' "$dir/$view-stats.json" | sed "s/^ */$view device cycles: /"
  fi
done
exit $status
