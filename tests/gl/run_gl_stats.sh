#!/usr/bin/env bash
# Runs a GL program on our libOSMesa.so.8 and requires fields of its TAILOR_STATS file, and
# lines of its output, to be what the test says.
#
# run_gl_stats.sh PROGRAM LIBRARY_DIR DIR CHECK...
#   CHECK  key=value   the statistics JSON has the line "key": value (first frame or the cache)
#          out:text    the program's standard output or error has a line containing text
set -euo pipefail
program=$1 library=$2 dir=$3
shift 3
mkdir -p "$dir"
env LD_LIBRARY_PATH="$library" TAILOR_STATS="$dir/stats.json" "$program" "$dir/frame.ppm" >"$dir/output.txt" 2>&1
cat "$dir/output.txt"
status=0
for check in "$@"; do
  if [[ $check == out:* ]]; then
    if grep -qF -- "${check#out:}" "$dir/output.txt"; then echo "ok: output has '${check#out:}'"; else echo "MISSING in the output: '${check#out:}'"; status=1; fi
    continue
  fi
  key=${check%%=*} value=${check#*=}
  if grep -qE "^ *\"$key\": $value,?\$" "$dir/stats.json"; then
    echo "ok: \"$key\": $value"
  else
    echo "WRONG: \"$key\" is not $value: $(grep -E "^ *\"$key\":" "$dir/stats.json" | head -1)"
    status=1
  fi
done
exit $status
