#!/usr/bin/env bash
# contimo set-up: installs the Debian packages the project needs (only those missing), configures and builds.
# Idempotent: with everything in place a second run only rebuilds what changed.
#
#   deploy/setup.sh            install + build (build folder: $CONTIMO_BUILD_DIR, default ./build)
#   deploy/setup.sh demo       ... then run the demo (the daemon with a demo client)
#   deploy/setup.sh test       ... then run the whole test suite through CTest
#   deploy/setup.sh bench      ... then run the solver benchmarks
#   deploy/setup.sh --sanitize test   the same in an ASan/UBSan build (folder build-asan)
#   deploy/setup.sh --tsan test       the service's ThreadSanitizer suite (label tsan; folder build-tsan, builds
#                                     only what that suite runs: target contimo_tsan_suite)
#   deploy/setup.sh --no-service ...  leave out the DDS daemon and clients (solver, features and CLI only)
#   deploy/setup.sh --fuzz packages   also install clang-14 and libFuzzer's runtime (deploy/fuzz.sh builds and runs)
#   deploy/setup.sh packages          install the Debian packages only
# Compiler output of the builds configured here is cached with ccache (content-hashed, so a hit is the same
# object a compile would give); CONTIMO_CCACHE=0 turns it off. The cache is shared by every clone of this user.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
build=${CONTIMO_BUILD_DIR:-$root/build}
cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
# Sanitizer builds at -O1 (what the sanitizers' own docs advise): they check the same code, compile much faster
# than the default -O3 and keep stack traces exact.
sanitizer_flags=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g -DNDEBUG")
action=build
fuzz=0
tsan=0

for arg in "$@"; do
  case "$arg" in
    --sanitize) build=${CONTIMO_BUILD_DIR:-$root/build-asan}; cmake_args+=(-DCONTIMO_SANITIZE=ON -DCONTIMO_BUILD_BENCHMARKS=OFF "${sanitizer_flags[@]}") ;;
    --tsan) tsan=1; build=${CONTIMO_BUILD_DIR:-$root/build-tsan}; cmake_args+=(-DCONTIMO_TSAN=ON -DCONTIMO_BUILD_BENCHMARKS=OFF "${sanitizer_flags[@]}") ;;
    --werror) cmake_args+=(-DCONTIMO_WERROR=ON) ;;
    --no-service) cmake_args+=(-DCONTIMO_BUILD_SERVICE=OFF) ;;
    --fuzz) fuzz=1 ;;
    packages|build|demo|test|bench) action=$arg ;;
    -h|--help) sed -n '2,/^set /p' "$0" | grep '^#' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup.sh: unknown argument '$arg' (try --help)" >&2; exit 2 ;;
  esac
done

say() { printf '\033[1m[setup]\033[0m %s\n' "$*"; }

# --- Debian packages -------------------------------------------------------------------------------------------
packages=(
  build-essential cmake pkg-config git
  libeigen3-dev nlohmann-json3-dev libcli11-dev libspdlog-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  cyclonedds-dev cyclonedds-tools
  coinor-libipopt-dev liblapack-dev libblas-dev libgfortran-12-dev
  libceres-dev
  libcgal-dev  # the planar paper's alpha-shape workspace (contimo::planar_alpha, design --method alpha)
  libgtest-dev libgmock-dev libbenchmark-dev
  procps iproute2 ccache
  libcpp-httplib-dev prometheus curl  # contimo-gateway's HTTP server; promtool checks its /metrics; curl: the shell tests' HTTP client
  help2man python3  # man pages from --help (cmake/ContimoManPages.cmake); tests/deploy/systemd.sh's listener
)
# The browser test (tests/browser, label browser, part of `test`): Debian's Chromium, and Node.js with npm for
# puppeteer-core (installed by the test itself with `npm ci` from its committed lock file). A Node.js installed
# otherwise, with its own npm, is used as it is (Debian's npm package would fight it).
packages+=(chromium)
{ command -v node && command -v npm; } >/dev/null 2>&1 || packages+=(nodejs npm)
# Fuzzing only (deploy/fuzz.sh): libFuzzer ships with clang's runtime libraries, which the GCC build never needs;
# kept off the main list so a plain set-up does not pull in a second compiler.
if [ "$fuzz" = 1 ]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
    sudo=(sudo)
  fi
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  say "all ${#packages[@]} Debian packages present"
fi

[ "$action" = packages ] && exit 0

# --- configure and build ---------------------------------------------------------------------------------------
jobs=$(nproc 2>/dev/null || echo 2)
if [ "${CONTIMO_CCACHE:-1}" != 0 ] && command -v ccache >/dev/null; then
  cmake_args+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Paths relative to the clone and no working directory in the hash: a fresh clone elsewhere hits the cache.
  export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true
fi
if [ ! -f "$build/CMakeCache.txt" ]; then
  say "configuring $build"
  cmake -S "$root" -B "$build" "${cmake_args[@]}" >/dev/null
fi
say "building ($jobs jobs)"
# pipefail: a failed build fails the pipeline; the filter's own "nothing left to print" (grep exit 1) does not.
targets=()
[ "$tsan" = 1 ] && targets=(--target contimo_tsan_suite)
if ! cmake --build "$build" -j "$jobs" "${targets[@]}" -- --no-print-directory |
     { grep -vE '^\[ *[0-9]+%\] (Built target|Building|Linking)' || true; }; then
  echo "setup.sh: build failed (the compiler's messages are above)" >&2
  exit 1
fi

# --- the action --------------------------------------------------------------------------------------------------
case "$action" in
  build) say "built; binaries in $build" ;;
  demo)
    if [ -x "$here/run-demo.sh" ] && [ -x "$build/service/contimod" ]; then
      exec "$here/run-demo.sh" "$build"
    fi
    exec "$build/clients/contimo/contimo" demo --local
    ;;
  test)
    say "running the test suite"
    if [ "$tsan" = 1 ]; then
      cd "$build" && exec ctest --output-on-failure -j "$jobs" --timeout 300 -L '^tsan$'
    fi
    # Label soak (the 10^6-request soak, minutes) only when asked: ctest -L soak in the build folder.
    cd "$build" && exec ctest --output-on-failure -j "$jobs" --timeout 300 -LE '^soak$'
    ;;
  bench)
    exec "$build/tests/bench/contimo_bench"
    ;;
esac
