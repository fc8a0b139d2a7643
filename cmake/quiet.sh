#!/bin/sh
# Runs a build step with its output in a log file, shown only when the step fails.
log="$1"
shift
if "$@" > "$log" 2>&1; then exit 0; fi
status=$?
cat "$log"
exit $status
