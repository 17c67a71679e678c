#!/usr/bin/env bash
# Runs every benchmark (median and spread of 3 runs) and writes docs/BENCHMARKS.md with what they printed.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$top/build/bin"
out="$top/docs/BENCHMARKS.md"
tmp="$(mktemp)"
{
  echo "# Benchmarks"
  echo
  echo "Written by \`./run bench\` (scripts/run-benchmarks.sh) on $(date -u +%Y-%m-%d): $(nproc) cores,"
  echo "$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), $(free -g | awk '/Mem:/ {print $2}') GiB."
  echo "Each row is Google Benchmark's mean, median, standard deviation and coefficient of variation of 3 runs."
  echo
  echo "The stage tables come from Google Benchmark programs (one per stage: slice enrichment, boundary votes,"
  echo "projections and the first mesh, the whole cycle with its stages); the peers and the scaling from"
  echo "PeerComparison, on the same phantom in the same run."
  for b in SliceInterpolationBenchmark ClusterBoundaryBenchmark ProjectionBenchmark ReconstructionBenchmark; do
    echo
    echo "## $b"
    echo
    echo '```'
    "$bin/$b" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | grep -v '^\*\*\*WARNING'
    echo '```'
  done
  echo
  "$bin/PeerComparison"
  if [ -d "$top/../shared/data/sunnybrook" ]; then
    echo
    echo "## Real data: slice enrichment on the Sunnybrook studies (leave-one-slice-out)"
    echo
    echo '```'
    "$bin/OpticalFlowSliceInterpolationSunnybrookTest" 2>&1 | grep -v '^\['
    echo '```'
  else
    echo
    echo "The Sunnybrook studies were not at ../shared/data/sunnybrook: no real-data rows."
  fi
} > "$tmp"
mv "$tmp" "$out"
echo "wrote $out"
