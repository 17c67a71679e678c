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
  echo "projections and the first mesh, the whole cycle with its stages); the peers (per-frame iso-surface,"
  echo "Canny, the enrichment modes) and the scaling from PeerComparison, on the same phantom in the same run;"
  echo "then the real studies, where ../shared/data/sunnybrook is present."
  for b in SliceInterpolationBenchmark ClusterBoundaryBenchmark ProjectionBenchmark ReconstructionBenchmark \
    LeftVentricleFinderBenchmark ReportBenchmark; do
    echo
    echo "## $b"
    echo
    echo '```'
    "$bin/$b" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | grep -v '^\*\*\*WARNING'
    echo '```'
  done
  echo
  "$bin/PeerComparison"
  echo
  # The program against the per-frame peer on every real study present (it says so where none is).
  "$bin/RealStudyPeerComparison"
  echo
  echo "## A cohort through the workflow engine (workflow/, Snakemake)"
  echo
  if command -v snakemake >/dev/null; then
    # How well Snakemake fills the cores with studies, and what it costs per study (issue #18).
    /usr/bin/python3 "$top/workflow/tests/bench_cohort.py" --program "$bin/dynamic-surface" \
      --phantom-program "$bin/dynamic-surface-phantom"
  else
    echo "Snakemake is not installed (scripts/ensure-packages.sh installs it): no cohort rows."
  fi
  if [ -d "$top/../shared/data/acdc" ]; then
    echo
    echo "## Real data: the whole pipeline with the program's defaults on the ACDC studies"
    echo
    echo "The seeded blood pool, tau from the box's 2-means, slice enrichment, the automatic edge length, 2 threads;"
    echo "the box is the expert labels' extent + 10 mm in-plane and one slice. Issue #14's target: at most 60 s."
    echo
    echo '```'
    "$bin/AcdcBenchmark" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | grep -v '^\*\*\*WARNING'
    echo '```'
  else
    echo
    echo "The ACDC studies were not at ../shared/data/acdc: no ACDC rows."
  fi
  if [ -d "$top/../shared/data/sunnybrook" ]; then
    echo
    echo "## Real data: the stages on the Sunnybrook studies"
    echo
    echo "Slice enrichment of each whole study (optical flow and linear), and the whole pipeline with the"
    echo "contour comparison's settings (docs/ACCURACY.md: tau from the box's 2-means, no enrichment, 3 mm"
    echo "edges; the box is the expert contours' extent + 10 mm), each stage's seconds as counters."
    echo
    echo '```'
    "$bin/SunnybrookBenchmark" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 | grep -v '^\*\*\*WARNING'
    echo '```'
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
