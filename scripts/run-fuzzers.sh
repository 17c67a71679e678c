#!/usr/bin/env bash
# ./run fuzz [SECONDS]: builds the libFuzzer targets in fuzz/ with clang (ASan + UBSan) and runs each for
# SECONDS (default 600), from a seed corpus of small valid inputs (and a Sunnybrook DICOM file where the
# shared data is there). Findings (crash-*, leak-*, timeout-*) are written to build-fuzz/findings/.
# DYNAMIC_SURFACE_FUZZERS="ImageFileFuzzer:image" runs one target (TARGET:CORPUS pairs).
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-600}"
build="$top/build-fuzz"
"$top/scripts/ensure-packages.sh" "$top/scripts/debian-packages-fuzz.txt"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang CXX=clang++ cmake -S "$top/fuzz" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
fi
cmake --build "$build" --parallel "$(nproc)"
mkdir -p "$build/corpus/image" "$build/corpus/dicom" "$build/corpus/arguments" "$build/findings"
"$build/WriteFuzzSeeds" "$build/corpus/image" "$build/corpus/dicom" "$build/corpus/arguments"
dicom="$top/../shared/data/sunnybrook/SC-HF-I-1/dicom/1.dcm"
[ -f "$dicom" ] && cp "$dicom" "$build/corpus/dicom/sunnybrook.dcm"
export LSAN_OPTIONS="suppressions=$top/fuzz/lsan.supp"
for pair in ${DYNAMIC_SURFACE_FUZZERS:-DicomFileFuzzer:dicom ImageFileFuzzer:image CommandLineFuzzer:arguments}; do
  target="${pair%%:*}"
  corpus="$build/corpus/${pair##*:}"
  echo "== $target, $seconds s" >&2
  log="$build/findings/$target.log"
  status=0
  (cd "$build/findings" && "$build/$target" -max_total_time="$seconds" -max_len=140000 -rss_limit_mb=2048 \
    -timeout=10 -print_final_stats=1 "$corpus" > "$log" 2>&1) || status=$?
  grep -E "^stat::number_of_executed_units|^stat::new_units_added|^#[0-9]+ +DONE" "$log" >&2 || true
  if [ "$status" -ne 0 ]; then
    echo "$target found a problem (exit $status); see $log" >&2
    exit 1
  fi
done
