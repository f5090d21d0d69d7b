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
# The two smaller sizes take a second or less per run, where the shared machine's
# load moves a single run by a third: their table gives the median of five runs
# in random order. The larger sizes run once.
bench="$build/benchmark/Relief/bench_extraction"
timed='BM_(Extraction|LaplacianLDLT|FairKnownRegion|SmoothShapeStep)'
"$bench" --benchmark_filter="^$timed(Sphere)?/(122|245)/" --benchmark_repetitions=5 \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_out="$tmp/small.json" --benchmark_out_format=json
"$bench" --benchmark_filter="^$timed/(500|1000)/" --benchmark_out="$tmp/large.json" --benchmark_out_format=json
# peak memory of the extraction alone at the largest size (mesh generation included)
/usr/bin/time -v "$bench" --benchmark_filter='Extraction/1000/' \
  2>"$tmp/time.txt" >/dev/null
peak=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$tmp/time.txt")
{
  echo "# Reference timings of the extraction"
  echo
  echo "Machine: $(nproc) cores, $(sed -n 's/^model name[^:]*: //p' /proc/cpuinfo | head -n 1)," \
       "$(awk '/MemTotal/ {printf "%.0f GB", $2 / 1048576}' /proc/meminfo) of memory"
  echo "Compiler: $(${CXX:-c++} --version | head -n 1); Release build"
  echo "Date: $(date -u +%Y-%m-%d)"
  echo "Command: benchmark/Relief/reference_timings.sh (bench_extraction: 14,884 and 60,025 vertices the median of five runs in random order, the larger sizes one run)"
  echo
  /usr/bin/python3 "$here/timings_table.py" "$root/doc/Relief/fig/extraction_timings.png" "$peak" "$tmp/small.json" "$tmp/large.json"
} >"$here/reference_timings.md"
cat "$here/reference_timings.md"
