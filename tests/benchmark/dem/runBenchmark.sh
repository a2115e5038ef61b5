#!/bin/bash
# Builds and runs the DEM core bend benchmark (one core): base flux from an empty pipe to
# steady state, then 10x flux from a pre-filled pipe. Usage: runBenchmark.sh [buildDir]
set -e
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-$here/../../../build/benchmarkDem}
cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" -j2 > /dev/null
"$build/benchmarkBend" --flux-factor 1 --warmup 0.3 --measure 0.1
"$build/benchmarkBend" --flux-factor 10 --prefill --warmup 0.03 --measure 0.03
