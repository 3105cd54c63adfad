#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang (ASan + UBSan) and runs each reader's fuzzer.
#   tests/fuzz/run.sh            # 60 s per reader (about 6 minutes)
#   tests/fuzz/run.sh 3600       # one hour per reader
# Seeds are the shipped models and test data; crashes are written to build-fuzz/crashes/.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ -n "${missing[*]:-}" ]; then
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi
cmake -S . -B build-fuzz -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPLASTER_FUZZ=ON \
  -DPLASTER_NATIVE=OFF -DPLASTER_BUILD_TESTS=OFF -DPLASTER_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_stl fuzz_off fuzz_obj fuzz_ply fuzz_vtu fuzz_vtk
mkdir -p build-fuzz/crashes
# An absurd allocation must fail as std::bad_alloc (which the readers turn into "cannot parse"),
# as it does outside ASan, instead of aborting the fuzzer.
export ASAN_OPTIONS=allocator_may_return_null=1
status=0
for format in stl off obj ply vtu vtk; do
  corpus=build-fuzz/corpus/$format
  mkdir -p "$corpus"
  find models tests/data -name "*.$format" -size -200k -exec cp {} "$corpus/" \; 2>/dev/null || true
  # VTK 9.1's legacy reader leaks on malformed files (vtkUnstructuredGridReader::ReadMeshSimple);
  # a one-shot CLI does not care, so leaks are not reported for that harness.
  leaks=1; [ "$format" = vtk ] && leaks=0
  echo "fuzzing the .$format reader for $seconds s"
  build-fuzz/bin/fuzz_$format "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=10 -detect_leaks=$leaks \
    -rss_limit_mb=4096 -artifact_prefix=build-fuzz/crashes/$format- -print_final_stats=1 2>build-fuzz/fuzz_$format.log \
    || { status=1; echo "  crash or leak: see build-fuzz/fuzz_$format.log and build-fuzz/crashes/"; }
  grep -E "stat::number_of_executed_units|Done" build-fuzz/fuzz_$format.log | tail -2 || true
done
exit $status
