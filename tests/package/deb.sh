#!/usr/bin/env bash
# The Debian packages: build contimo and contimo-dev with CPack, check their Depends, install the runtime package
# with apt in a fresh Debian 12 container, and run examples/consumer/ there against the packaged contimod.
#   tests/package/deb.sh BUILD_DIR SOURCE_DIR
# Kept cheap (CI time): the consumer is built on the host against the unpacked contimo-dev package (its CMake
# package, headers and libraries, nothing of the build tree), and inside the container apt resolves contimo-dev's
# Depends without installing them (no compilers in the container). apt takes the host's package lists and
# downloaded .debs through overlay mounts (the host's stay untouched), so only what the host never downloaded
# comes from the archive. Exit 77 (CTest: skipped) only when this machine cannot start containers.
set -uo pipefail
build=$1
src=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$build/deb-test
base=localhost/debian:bookworm
name=contimo-deb-test-$$
say() { printf '[deb] %s\n' "$*"; }
die() { printf '[deb] FAIL: %s\n' "$*"; exit 1; }
skip() { printf '[deb] SKIPPED: %s\n' "$*"; exit 77; }
source "$here/consumer_checks.sh"
source "$here/../deploy/base_image.sh"
t_start=$(date +%s)

# --- the packages --------------------------------------------------------------------------------------------
rm -rf "$work"
mkdir -p "$work"
cpack --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 || { tail -20 "$work/cpack.log"; die "cpack"; }
runtime_deb=$(ls "$work"/out/contimo_*.deb 2>/dev/null | head -1)
dev_deb=$(ls "$work"/out/contimo-dev_*.deb 2>/dev/null | head -1)
[[ -f $runtime_deb && -f $dev_deb ]] || die "cpack made no contimo_*.deb and contimo-dev_*.deb: $(ls "$work/out")"
say "built $(basename "$runtime_deb") ($(( $(stat -c %s "$runtime_deb") / 1000 )) kB), $(basename "$dev_deb") ($(( $(stat -c %s "$dev_deb") / 1000 )) kB) in $(( $(date +%s) - t_start )) s"
runtime_depends=$(dpkg-deb -f "$runtime_deb" Depends)
dev_depends=$(dpkg-deb -f "$dev_deb" Depends)
say "contimo Depends: $runtime_depends"
# (Ceres links statically: its own dependencies, glog and SuiteSparse, appear instead.)
for lib in libfastrtps2.9 libfastcdr1 coinor-libipopt1v5 libspdlog1.10 libgoogle-glog0v6; do
  grep -q "$lib" <<<"$runtime_depends" || die "contimo does not depend on $lib"
done
version=$(sed -n 's/^project(contimo VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
grep -q "contimo (= $version)" <<<"$dev_depends" || die "contimo-dev does not depend on contimo (= $version): $dev_depends"
# The split: programs and data in contimo, the SDK in contimo-dev, nothing in both.
runtime_files=$(dpkg-deb -c "$runtime_deb" | awk '{print $NF}')
dev_files=$(dpkg-deb -c "$dev_deb" | awk '{print $NF}')
for f in ./usr/bin/contimod ./usr/bin/contimo ./usr/bin/contimo-ipopt-worker ./usr/lib/contimo/libcontimo-local-solvers.so \
         ./usr/share/contimo/robots/cdr.json ./usr/share/contimo/profiles/loopback.xml \
         ./usr/lib/systemd/system/contimod.service; do
  grep -qx "$f" <<<"$runtime_files" || die "$f is not in contimo"
done
if command -v help2man >/dev/null; then  # the build makes man pages only with help2man
  grep -qx ./usr/share/man/man1/contimod.1.gz <<<"$runtime_files" || die "no man page contimod.1.gz in contimo"
fi
for f in ./usr/lib/cmake/contimo/contimoConfig.cmake ./usr/include/contimo_client/client.hpp \
         ./usr/share/contimo/idl/contimo.idl ./usr/lib/libcontimo_client.a; do
  grep -qx "$f" <<<"$dev_files" || die "$f is not in contimo-dev"
done
grep -q '^./usr/bin/' <<<"$dev_files" && die "contimo-dev ships programs"
grep -qE '^./usr/include/|\.a$' <<<"$runtime_files" && die "contimo ships headers or static libraries"
# The unit names the packaged contimod.
dpkg-deb --fsys-tarfile "$runtime_deb" | tar -xO ./usr/lib/systemd/system/contimod.service >"$work/contimod.service"
grep -qx 'ExecStart=/usr/bin/contimod $CONTIMOD_OPTIONS' "$work/contimod.service" || die "the packaged unit's ExecStart: $(grep ExecStart "$work/contimod.service")"

# --- the consumer, from the unpacked contimo-dev (and nothing of this tree) ------------------------------------
dpkg-deb -x "$dev_deb" "$work/root"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$src/examples/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/root/usr" \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" >"$work/consumer.log" 2>&1 &&
  cmake --build "$work/consumer" -j2 >>"$work/consumer.log" 2>&1 || { tail -20 "$work/consumer.log"; die "consumer build against contimo-dev"; }
grep -q "$work/root/usr/lib/cmake/contimo" "$work/consumer/CMakeCache.txt" || die "the consumer did not find the unpacked contimo-dev"
say "consumer built against the unpacked contimo-dev at $(( $(date +%s) - t_start )) s"

# --- a fresh Debian 12 container ------------------------------------------------------------------------------
command -v podman >/dev/null || skip "no podman (tests/deploy/test_container.sh installs it)"
[[ $(id -u) -eq 0 ]] || skip "runs as root only (as the container test)"
built_base=0
cleanup() {
  podman rm -f -t 0 "$name" >/dev/null 2>&1
  if [[ $built_base == 1 ]]; then podman rmi -f "$base" >/dev/null 2>&1; fi
}
trap cleanup EXIT
contimo_base_image "$base" || skip "cannot build a base image"
mounts=(-v "$work/out:/debs:ro" -v "$work/consumer:/consumer:ro")
# The host's apt state as a cache (":O": an overlay, the container's writes are thrown away).
if [[ -d /var/lib/apt/lists && -d /var/cache/apt/archives ]]; then
  mounts+=(-v /var/lib/apt/lists:/var/lib/apt/lists:O -v /var/cache/apt/archives:/var/cache/apt/archives:O)
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.sources /etc/apt/sources.list.d/*.list; do
    [[ -f $f ]] && mounts+=(-v "$f:$f:ro")
  done
  update=:
else
  update="apt-get update -q"
fi
domain=$((160 + $$ % 70))
t_container=$(date +%s)
podman --runtime runc run --rm --name "$name" --network host --ulimit nofile=1024:1024 --ulimit nproc=4096:4096 \
       "${mounts[@]}" \
       -e DOMAIN="$domain" -e VERSION="$version" "$base" bash -euo pipefail -c "
  export DEBIAN_FRONTEND=noninteractive
  $update >/dev/null
  apt-get install -y -q --no-install-recommends /debs/$(basename "$runtime_deb") >/tmp/apt.log 2>&1 || { tail -20 /tmp/apt.log; exit 1; }
  echo \"[deb] apt: \$(grep -c '^Setting up' /tmp/apt.log) packages set up\"
  apt-get install -s -q --no-install-recommends /debs/$(basename "$dev_deb") >/tmp/apt-dev.log 2>&1 ||
    { tail -20 /tmp/apt-dev.log; echo '[deb] FAIL: contimo-dev Depends do not resolve'; exit 1; }
  echo \"[deb] contimo-dev Depends resolve (\$(grep -c '^Inst' /tmp/apt-dev.log) packages)\"
  contimod --version | grep -q \"\$VERSION\"
  contimod --domain \"\$DOMAIN\" --log-level warn >/tmp/contimod.log 2>&1 &
  daemon=\$!
  for _ in \$(seq 1 100); do grep -q 'contimod ready' /tmp/contimod.log && break; sleep 0.1; done
  grep -q 'contimod ready' /tmp/contimod.log || { cat /tmp/contimod.log; exit 1; }
  /consumer/contimo-consumer \"\$DOMAIN\" >/tmp/consumer.out || { cat /tmp/contimod.log; exit 1; }
  cat /tmp/consumer.out
  kill -TERM \$daemon
  wait \$daemon
" >"$work/container.log" 2>&1
code=$?
cat "$work/container.log"
[[ $code == 0 ]] || die "in the container (exit $code)"
check_consumer_output "$(cat "$work/container.log")" "$src" || die "the consumer's answers in the container"
say "container: $(( $(date +%s) - t_container )) s; all: $(( $(date +%s) - t_start )) s"
say "all checks passed"
