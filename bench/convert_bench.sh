#!/usr/bin/env bash
# The conversion benchmark, now part of bench/run (bench/README.md): same as
# `bench/run --only convert`; any further arguments go to bench/run.
exec "$(dirname "$0")/run" --only convert "$@"
