#!/usr/bin/env bash
# The parse benchmark, now part of bench/run (bench/README.md): same as
# `bench/run --only parse`; any further arguments go to bench/run.
exec "$(dirname "$0")/run" --only parse "$@"
