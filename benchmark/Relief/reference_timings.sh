#!/bin/sh
# Copyright (c) 2026 CGAL Relief contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Reruns the extraction benchmark (Release) and rewrites reference_timings.md
# and doc/Relief/fig/extraction_timings.png.
#
#   benchmark/Relief/reference_timings.sh [BUILD_DIR]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=${1:-$root/build-release}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --target bench_extraction -j2 >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$build/benchmark/Relief/bench_extraction" --benchmark_filter='^BM_(Extraction|LaplacianLDLT|FairKnownRegion|SmoothShapeStep)/' \
  --benchmark_out="$tmp/timings.json" --benchmark_out_format=json
# peak memory of the extraction alone at the largest size (mesh generation included)
/usr/bin/time -v "$build/benchmark/Relief/bench_extraction" --benchmark_filter='Extraction/1000/' \
  2>"$tmp/time.txt" >/dev/null
peak=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$tmp/time.txt")
{
  echo "# Reference timings of the extraction"
  echo
  echo "Machine: $(nproc) cores, $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -n 1)," \
       "$(awk '/MemTotal/ {printf "%.0f GB", $2 / 1048576}' /proc/meminfo) of memory"
  echo "Compiler: $(${CXX:-c++} --version | head -n 1); Release build"
  echo "Date: $(date -u +%Y-%m-%d)"
  echo "Command: benchmark/Relief/reference_timings.sh (bench_extraction, one iteration per size)"
  echo
  /usr/bin/python3 "$here/timings_table.py" "$tmp/timings.json" "$root/doc/Relief/fig/extraction_timings.png" "$peak"
} >"$here/reference_timings.md"
cat "$here/reference_timings.md"
