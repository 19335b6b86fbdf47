#!/usr/bin/env bash
# The README's set-up on a fresh Debian 12: a clean clone of this repository's HEAD in a container made from
# Debian's archive (debootstrap, as test_container.sh), then `deploy/setup.sh packages` (apt-get update and every
# package the project needs), then a configure and a build of one target per dependency family: the CLI with the
# local solvers module (Fast DDS, Ipopt/MUMPS, Ceres, CLI11, nlohmann-json), contimod (spdlog), a test (GoogleTest)
# and a benchmark (Google Benchmark), the gateway (cpp-httplib) and the Cyclone DDS client (idlc); the test tools
# promtool, chromium, node, npm, help2man, curl, python3 and fast-discovery-server must be on the path, and one
# planar design by alpha shapes (CGAL) is run. With --full: the README's whole test command instead (an hour on 2 cores).
# Proves that a dependency an issue adds is installed by the set-up, not only present on this machine.
#
#   tests/deploy/fresh_setup.sh [--full]       (root; podman, buildah, runc, debootstrap are installed if missing)
set -euo pipefail
full=0
[[ ${1:-} == --full ]] && full=1
root=$(cd "$(dirname "$0")/../.." && pwd)
base=localhost/debian:bookworm
say() { printf '\033[1m[fresh-setup]\033[0m %s\n' "$*"; }
for tool in podman runc debootstrap; do
  command -v "$tool" >/dev/null || { apt-get update -q && apt-get install -y -q podman buildah runc debootstrap; break; }
done
work=$(mktemp -d /tmp/contimo-fresh.XXXXXX)
built_base=0
cleanup() {
  rm -rf "$work"
  if [[ $built_base == 1 ]]; then podman rmi -f "$base" >/dev/null 2>&1 || true; fi
}
trap cleanup EXIT
if ! podman image exists "$base"; then
  mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
  mirror=${mirror:-http://deb.debian.org/debian}
  say "building the base $base from $mirror (debootstrap, ~35 s)"
  debootstrap --variant=minbase bookworm "$work/rootfs" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -5 "$work/debootstrap.log"; exit 1; }
  tar -C "$work/rootfs" -c . | podman import - "$base" >/dev/null
  built_base=1
  rm -rf "$work/rootfs"
fi
git clone -q "$root" "$work/src"
if [[ $full == 1 ]]; then
  steps='deploy/setup.sh test'
else
  steps='deploy/setup.sh packages &&
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null &&
    cmake --build build -j2 --target contimo contimod contimo_calibration_tests contimo_bench contimo-gateway \
      contimo-cyclone -- --no-print-directory |
      grep -E "error:|Built target (contimo|contimod|contimo_calibration_tests|contimo_bench|contimo_local_solvers|contimo-gateway|contimo-cyclone)$" &&
    command -v promtool chromium node npm help2man curl python3 fast-discovery-server &&
    build/clients/contimo/contimo --local design --robot planar --sweep r_base=0.285:0.285:0.005 --method alpha |
      tail -1 &&
    build/clients/contimo/contimo --local ik --robot cdr --position 0.3,0,-0.1 --constrained always | tail -1 &&
    build/tests/calibration/contimo_calibration_tests --gtest_brief=1 | tail -2'
fi
say "in a fresh container: $steps"
t0=$(date +%s)
podman --runtime runc run --rm --network host --ulimit nofile=1024:1024 --ulimit nproc=4096:4096 \
  -v "$work/src:/src" -w /src "$base" bash -c "set -euo pipefail; $steps"
say "passed in $(( $(date +%s) - t0 )) s"
