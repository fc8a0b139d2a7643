#!/bin/sh
# Checks every module of an emitted random block with scripts/check-verilog: lint -Wall, then
# Yosys synth_ice40 and check -assert.
#   check_modules.sh <folder of the module files and modules.txt> <path of scripts/check-verilog>
# check-verilog also exits 1 after both passed when Yosys lists no cells for the module (its
# last grep finds nothing under pipefail); such a module counts as passed.
set -u
dir="$1"
check="$2"
status=0
for m in $(cat "$dir/modules.txt"); do
  if ! out=$("$check" "$dir/$m" 2>&1); then
    case "$out" in
      *"passes synth_ice40 and check -assert"*) ;;
      *) echo "$out"; status=1 ;;
    esac
  fi
done
exit $status
