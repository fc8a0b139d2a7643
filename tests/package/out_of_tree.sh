#!/usr/bin/env bash
# Configures, builds and tests examples/out_of_tree against the installed package only.
#   out_of_tree.sh <example source> <prefix> <work dir> <jobs>
set -euo pipefail
source="$1"; prefix="$2"; work="$3"; jobs="$4"
rm -rf "$work"
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$source" -B "$work" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" "${launcher[@]}" > "$work.configure.log" ||
  { cat "$work.configure.log"; exit 1; }
cmake --build "$work" -j "$jobs"
ctest --test-dir "$work" --output-on-failure -j "$jobs"
# The co-simulation ran, in three views (a test that never ran the RTL cannot pass this).
grep -q '20000 cycles, 3 views, .* all outputs equal' "$work/Testing/Temporary/LastTest.log"
