#!/usr/bin/env bash
# Runs the doc-test examples of one Markdown file: C++ examples are compiled against the
# project's libraries and must exit 0; shell examples run with the built commands on PATH.
#   run_doc_examples.sh <extractor> <file.md> <c++ compiler> <source dir> <bin dirs> <libs...>
set -euo pipefail
extractor="$1"; doc="$2"; cxx="$3"; source_dir="$4"; bin_dirs="$5"; shift 5
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# What a failed shell example wrote to text files in its folder (its redirected output, say):
# the last lines of each, since the folder goes when this script ends.
show_logs() {
  find "$work" -maxdepth 2 -name '*.txt' -newer "$work/list" -print | sort | while read -r f; do
    echo "--- ${f#"$work"/} (last 40 lines)"
    tail -n 40 "$f"
  done
}
"$extractor" "$doc" "$work" > "$work/list"
while read -r example; do
  case "$example" in
    *.cpp)
      if ! "$cxx" -std=gnu++20 -O1 -I"$source_dir" "$example" "$@" -o "${example%.cpp}" 2> "$work/err"; then
        echo "$doc: C++ example $(basename "$example") does not compile:"; cat "$example"; cat "$work/err"; exit 1
      fi
      (cd "$work" && "${example%.cpp}") || { echo "$doc: C++ example $(basename "$example") failed:"; cat "$example"; exit 1; }
      ;;
    *.sh)
      (cd "$work" && PATH="$bin_dirs:$PATH" TAILOR_SOURCE="$source_dir" bash -euo pipefail "$example") ||
        { echo "$doc: shell example $(basename "$example") failed:"; cat "$example"; show_logs; exit 1; }
      ;;
  esac
  echo "ok: $(basename "$example")"
done < "$work/list"
