#!/usr/bin/env bash
# Fuzzing (tests/fuzz/README.md): installs clang and libFuzzer's runtime if missing (deploy/setup.sh --fuzz),
# configures build-fuzz with clang++-14 and CONTIMO_FUZZ=ON (only the fuzz targets and the libraries they link),
# builds them and runs each fuzzer bounded through CTest (label "fuzz"). A crash, leak, timeout or OOM fails the
# run and prints the reproducer's path.
#
#   deploy/fuzz.sh              build, then CONTIMO_FUZZ_SECONDS (default 40) per fuzzer, two at a time (CI)
#   deploy/fuzz.sh 600          ... 600 s per fuzzer (on demand; the same as CONTIMO_FUZZ_SECONDS=600)
#   deploy/fuzz.sh build        build only
# Build folder: $CONTIMO_FUZZ_BUILD_DIR, default ./build-fuzz. New corpus entries stay in build-fuzz/tests/fuzz/work.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
build=${CONTIMO_FUZZ_BUILD_DIR:-$root/build-fuzz}
action=run
case "${1:-}" in
  "") ;;
  build) action=build ;;
  -h|--help) sed -n '2,/^set /p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
  *[!0-9]*) echo "fuzz.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  *) export CONTIMO_FUZZ_SECONDS=$1 ;;
esac
secs=${CONTIMO_FUZZ_SECONDS:-40}
export CONTIMO_FUZZ_SECONDS=$secs

say() { printf '\033[1m[fuzz]\033[0m %s\n' "$*"; }
start=$(date +%s)
# Packages (the project's and clang-14, libclang-rt-14-dev) and nothing else: setup.sh --fuzz only installs.
"$here/setup.sh" --fuzz packages

if [ ! -f "$build/CMakeCache.txt" ]; then
  say "configuring $build (clang++-14, CONTIMO_FUZZ=ON)"
  # -O1 -g (assertions on): what the sanitizers advise, quick to compile; Eigen's and contimo's asserts stay live.
  cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++-14 -DCONTIMO_FUZZ=ON -DCONTIMO_BUILD_TESTS=OFF \
        -DCONTIMO_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" >/dev/null
fi
say "building the fuzz targets (2 jobs)"
if ! cmake --build "$build" -j 2 -- --no-print-directory | { grep -vE '^\[ *[0-9]+%\] (Built target|Building|Linking)' || true; }; then
  echo "fuzz.sh: build failed (the compiler's messages are above)" >&2
  exit 1
fi
say "built in $(( $(date +%s) - start )) s"
[ "$action" = build ] && exit 0

say "fuzzing ${secs} s per target, two at a time"
cd "$build"
status=0
ctest -L fuzz -j 2 --output-on-failure --timeout $(( secs + 300 )) || status=$?
say "done in $(( $(date +%s) - start )) s (build included)"
exit $status
