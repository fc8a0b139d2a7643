#!/usr/bin/env bash
# tailor-bitgen's sign-off checks on two small routed designs: a DSP with every register
# bypassed (clocked by a constant) must fail, naming the cell; a registered DSP must pass.
#   check_routed_test.sh <tailor-bitgen> <folder of the .v files> <work folder>
set -euo pipefail
bitgen="$1"; src="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"; cd "$work"
printf 'set_io clk 35\nset_io rst 10\nset_io din 4\nset_io dout 2\n' > pins.pcf
route() {
  yosys -q -p "read_verilog $src/$1.v; synth_ice40 -dsp -top $1 -json $1.json"
  sed '/rst/d' pins.pcf > "$1.pcf"
  [[ "$1" == combinational_dsp ]] && cp pins.pcf "$1.pcf"
  nextpnr-ice40 --up5k --package sg48 --json "$1.json" --pcf "$1.pcf" --asc "$1.asc" --freq 30 \
    --report "$1_report.json" --write "$1_routed.json" --timing-allow-fail > "$1_nextpnr.log" 2>&1
}
route combinational_dsp
route registered_dsp
# Yosys names the input pin's net clk; nextpnr promotes it to a global buffer.
clock=$(python3 -c "import json; print([k for k in json.load(open('registered_dsp_report.json'))['fmax']][0])")
if "$bitgen" check-routed combinational_dsp_routed.json combinational_dsp_report.json --clock "$clock" 2> fail.txt; then
  echo "check-routed passed a DSP clocked by a constant" >&2; exit 1
fi
grep -q "cell .* (ICESTORM_DSP): CLK .*a constant" fail.txt || { echo "no cell named:" >&2; cat fail.txt >&2; exit 1; }
cat fail.txt
"$bitgen" check-routed registered_dsp_routed.json registered_dsp_report.json --clock "$clock"
