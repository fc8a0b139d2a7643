#!/usr/bin/env bash
# Installs the package tailor from the build into a fresh prefix, as a user would.
#   install.sh <build dir> <prefix>
set -euo pipefail
build="$1"; prefix="$2"
rm -rf "$prefix"
mkdir -p "$(dirname "$prefix")"
cmake --install "$build" --prefix "$prefix" > "$prefix.log"
# The package is the HLS core and the harness: nothing of the rasteriser goes with it.
if find "$prefix" -path '*/raster/*' -o -path '*/board/*' -o -path '*/host/*' | grep -q .; then
  echo "install.sh: rasteriser files in the package:"; find "$prefix" -path '*/raster/*' -o -path '*/board/*' -o -path '*/host/*'
  exit 1
fi
test -f "$prefix/lib/cmake/tailor/tailorConfig.cmake"
echo "installed tailor into $prefix"
