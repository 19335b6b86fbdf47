#!/usr/bin/env bash
# The container image under a real runtime (podman): build the base if missing and the image, run contimod
# in it with the loopback-only profile, ask ik/fk from the host and from a second container, check the health
# check, stop it and check exit 0 within 2 s with none of its /dev/shm files left.
#   tests/deploy/test_container.sh HOST_CONTIMO
# Environment: CONTIMO_CONTAINER_CONTEXT (build context; default the repository root),
#   CONTIMO_CONTAINER_KEEP=1 (keep the test image afterwards).
# Exit 77 (CTest: skipped) only when this machine cannot start containers at all.
set -uo pipefail
host_contimo_exe=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
context=${CONTIMO_CONTAINER_CONTEXT:-$root}
base=localhost/debian:bookworm
image=localhost/contimo:test-$$
name=contimo-test-$$
client_name=contimo-test-client-$$
source "$root/tests/support/checks.sh" container
skip() { printf '[container] SKIPPED: %s\n' "$*"; exit 77; }
stop_container() {  # NAME WHAT: SIGTERM through podman, exit status 0, then removed
  podman stop -t 10 "$1" >/dev/null 2>&1
  local code
  code=$(podman inspect --format '{{.State.ExitCode}}' "$1")
  [[ $code == 0 ]] && say "$2: exit status 0 on stop" || fail "$2: exit status $code"
  podman rm -f "$1" >/dev/null 2>&1
}
sudo=()
[[ $(id -u) -eq 0 ]] || sudo=(sudo -n)

# --- what the test needs -------------------------------------------------------------------------------------
missing=()
for tool in podman buildah runc debootstrap; do command -v "$tool" >/dev/null || missing+=("$tool"); done
if [[ ${#missing[@]} -gt 0 ]]; then
  say "installing ${missing[*]}"
  { "${sudo[@]}" apt-get update -q && DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q podman buildah runc debootstrap; } \
    >/tmp/contimo-container-apt.$$.log 2>&1 ||
    { tail -5 /tmp/contimo-container-apt.$$.log; skip "cannot install podman/buildah/runc/debootstrap (need root or sudo)"; }
  rm -f /tmp/contimo-container-apt.$$.log
fi
[[ $(id -u) -eq 0 ]] || skip "runs as root only (rootless podman cannot raise the ulimits that run needs on these machines)"

# runc, host network: crun fails on these machines (cgroups hybrid mode); loopback is the only network here.
run=(podman --runtime runc run --network host --ulimit nofile=1024:1024 --ulimit nproc=4096:4096)
built_base=0 created_image=0
cleanup() {
  podman rm -f -t 0 "$name" "$name-secure" "$name-gateway" "$client_name" >/dev/null 2>&1
  [[ -n ${pki:-} ]] && rm -rf "$pki"
  if [[ $created_image == 1 && ${CONTIMO_CONTAINER_KEEP:-0} != 1 ]]; then podman rmi -f "$image" >/dev/null 2>&1; fi
  if [[ $built_base == 1 && ${CONTIMO_CONTAINER_KEEP:-0} != 1 ]]; then podman rmi -f "$base" >/dev/null 2>&1; fi
}
trap cleanup EXIT

# --- the base ------------------------------------------------------------------------------------------------
source "$here/base_image.sh"
contimo_base_image "$base" || skip "cannot build a base image (debootstrap/podman import failed)"
"${run[@]}" --rm "$base" true >/dev/null 2>&1 || skip "podman cannot start a container on this machine"

# --- build ---------------------------------------------------------------------------------------------------
version=$(sed -n 's/^project(contimo VERSION \([0-9.]*\).*/\1/p' "$context/CMakeLists.txt")
revision=$(git -C "$context" rev-parse HEAD 2>/dev/null || echo unknown)
say "building $image from $context (compiles contimo: a few minutes)"
t0=$(date +%s)
# --layers=false: no intermediate images are left behind; --format docker keeps the HEALTHCHECK.
# The compiler cache outlives the test, mounted into the build (the Containerfile's CONTIMO_CCACHE): ccache keys
# an object by compiler, flags and preprocessed source, so the image is the one a build without it makes; it only
# cuts the minutes of a rebuild of unchanged sources.
ccache_dir=${XDG_CACHE_HOME:-$HOME/.cache}/contimo-container-ccache
mkdir -p "$ccache_dir"
if ! podman build --isolation chroot --network host --format docker --layers=false \
       -v "$ccache_dir:/ccache" --build-arg CONTIMO_CCACHE=/ccache \
       --build-arg BASE="$base" --build-arg CONTIMO_VERSION="$version" --build-arg CONTIMO_REVISION="$revision" -f "$context/deploy/container/Containerfile" -t "$image" "$context" \
       >/tmp/contimo-image-build.$$.log 2>&1; then
  tail -30 /tmp/contimo-image-build.$$.log
  rm -f /tmp/contimo-image-build.$$.log
  echo "[container] FAIL: image build" >&2
  exit 1
fi
created_image=1
grep 'runtime packages:' /tmp/contimo-image-build.$$.log | tail -1
rm -f /tmp/contimo-image-build.$$.log
size=$(podman image inspect --format '{{.Size}}' "$image")
base_size=$(podman image inspect --format '{{.Size}}' "$base")
say "built in $(( $(date +%s) - t0 )) s; image $(( size / 1000000 )) MB (base $(( base_size / 1000000 )) MB)"
[[ $(podman image inspect --format '{{.Config.User}}' "$image") == contimo ]] || fail "image user is not 'contimo'"
[[ $(podman image inspect --format '{{.Config.StopSignal}}' "$image") == SIGTERM ]] || fail "STOPSIGNAL is not SIGTERM"
label() { podman image inspect --format "{{index .Config.Labels \"org.opencontainers.image.$1\"}}" "$image"; }
[[ $(label version) == "$version" ]] || fail "label org.opencontainers.image.version '$(label version)', not $version"
[[ $(label revision) == "$revision" ]] || fail "label org.opencontainers.image.revision '$(label revision)', not $revision"
[[ $(label title) == contimo ]] || fail "no org.opencontainers.image.title label"
image_version=$("${run[@]}" --rm "$image" contimod --version 2>/dev/null)
[[ $image_version == "contimod $version" ]] || fail "contimod --version in the image: '$image_version', not 'contimod $version'"

# --- run the daemon with a mounted profile and robot folder ----------------------------------------------------
# The opt-in shared-memory profile (the default one is UDP only): this also proves SHM across the container
# boundary and that the daemon removes its segments when it stops.
# Fast DDS 2.9 creates its shared-memory segments with mode 0644, so across a shared /dev/shm (--ipc host) all
# participants must run as the same user: the host client runs as the image's user, as a real host client
# must (or the container runs with --user of the host's client).
uid=$("${run[@]}" --rm "$image" id -u 2>/dev/null) || uid=
[[ $uid =~ ^[0-9]+$ && $uid != 0 ]] || { echo "[container] FAIL: cannot read the image's uid ('$uid')" >&2; exit 1; }
host_contimo() { setpriv --reuid="$uid" --regid="$uid" --clear-groups "$host_contimo_exe" "$@"; }
domain=$(( 180 + $$ % 40 ))
if ! "${run[@]}" -d --name "$name" --ipc host \
       -v "$root/deploy/profiles/loopback-shm.xml:/etc/contimo/profile.xml:ro" \
       -v "$root/deploy/robots:/etc/contimo/robots:ro" \
       -e CONTIMO_PROFILE=/etc/contimo/profile.xml -e CONTIMO_ROBOT_DIR=/etc/contimo/robots \
       -e CONTIMO_DOMAIN="$domain" -e CONTIMO_LOG_FORMAT=json "$image" >/dev/null; then
  echo "[container] FAIL: cannot start the daemon container" >&2
  exit 1
fi
ok=0
for _ in $(seq 1 30); do  # bounded: ~30 x (1 s timeout)
  if host_contimo --domain "$domain" --timeout 1 ping >/dev/null 2>&1; then ok=1; break; fi
  [[ $(podman inspect --format '{{.State.Running}}' "$name") == true ]] || break
done
if [[ $ok != 1 ]]; then
  podman logs "$name" 2>&1 | tail -20
  echo "[container] FAIL: the daemon in the container did not answer a ping from the host" >&2
  exit 1
fi
say "contimod in $name answers on domain $domain"
[[ $(podman exec "$name" id -u) != 0 ]] || fail "contimod runs as root"
# contimod logs its start-up line just after it starts serving, and since one-shot clients find it in ~50 ms a
# ping can be answered before that line is written (seen once): wait for it, bounded (~5 s).
started=0
for _ in $(seq 1 50); do
  if podman logs "$name" 2>/dev/null | grep -q '^{"time":.*"msg":"started: .*profile=/etc/contimo/profile.xml'; then
    started=1
    break
  fi
  sleep 0.1
done
[[ $started == 1 ]] ||
  { podman logs "$name" 2>&1 | head -5; fail "no JSON start-up line naming the mounted profile on stdout"; }

ik=(ik --robot cdr --position 0.075,0,-0.175 --json)
fk=(fk --robot planar --actuation 0.010146341178140603,0.004283924006576045,0.0013318983756904939 --json)
check_answer() {  # WHO OUTPUT-FILE
  grep -q '"status":"ok"' "$2" && say "$1: ok" || { cat "$2"; fail "$1: no ok answer"; }
}
out=$(mktemp)
host_contimo --domain "$domain" --timeout 5 "${ik[@]}" >"$out" 2>&1; check_answer "ik from the host" "$out"
host_contimo --domain "$domain" --timeout 5 "${fk[@]}" >"$out" 2>&1; check_answer "fk from the host" "$out"
# A second container: the client programs of the same image (their default, UDP-only profile) over loopback.
"${run[@]}" --rm --name "$client_name" --ipc host "$image" contimo --domain "$domain" --timeout 5 "${ik[@]}" >"$out" 2>&1
check_answer "ik from a second container" "$out"
"${run[@]}" --rm --name "$client_name" --ipc host "$image" contimo --domain "$domain" --timeout 5 "${fk[@]}" >"$out" 2>&1
check_answer "fk from a second container" "$out"

# --- contimo-gateway from the same image, as the compose file runs it (CONTIMO_DOMAIN read by the program) -------
gateway_name=$name-gateway
if "${run[@]}" -d --name "$gateway_name" --ipc host -e CONTIMO_DOMAIN="$domain" "$image" \
     contimo-gateway --listen 127.0.0.1:0 >/dev/null; then
  port=
  for _ in $(seq 1 100); do  # bounded: ~10 s to its "listening" line
    port=$(podman logs "$gateway_name" 2>/dev/null | listening_port)
    [[ -n $port ]] && break
    sleep 0.1
  done
  code=
  for _ in $(seq 1 50); do  # bounded: ~10 s until it has seen the daemon's status
    [[ -n $port ]] || break
    code=$(curl -s -m 2 -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/readyz")
    [[ $code == 200 ]] && break
    sleep 0.2
  done
  if [[ $code == 200 ]] &&
     curl -s -m 5 -H 'Content-Type: application/json' -d '{"robot": "cdr", "position": [0.075, 0, -0.175]}' \
       "http://127.0.0.1:$port/v1/ik" >"$out" && grep -q '"status":"ok"' "$out" &&
     curl -s -m 5 "http://127.0.0.1:$port/" | grep -q '<title>'; then
    say "gateway container: ready on port $port, HTTP ik ok, the page served"
  else
    podman logs "$gateway_name" 2>&1 | tail -5; cat "$out"; fail "gateway container: readyz '$code', no ik answer or page"
  fi
  stop_container "$gateway_name" "gateway container"
else
  fail "cannot start the gateway container"
fi

# --- health check: the image's own HEALTHCHECK, run by hand (no systemd timers here) ----------------------------
health=
for _ in $(seq 1 10); do  # bounded; a single probe may miss its 1 s when discovery is slow
  podman healthcheck run "$name" >/dev/null 2>&1
  health=$(podman inspect --format '{{.State.Health.Status}}' "$name" 2>/dev/null)
  [[ $health == healthy ]] && break
  sleep 1
done
[[ $health == healthy ]] && say "health check: healthy" || fail "health check: '$health', not healthy"

# --- stop: SIGTERM, exit 0 within 2 s, nothing left in /dev/shm ------------------------------------------------
pid=$(podman inspect --format '{{.State.Pid}}' "$name")
shm=$( { grep -o '/dev/shm/[^ ]*' "/proc/$pid/maps"; ls -l "/proc/$pid/fd" | grep -o '/dev/shm/.*'; } 2>/dev/null | sort -u)
[[ -n $shm ]] || fail "the daemon uses no /dev/shm files (shared memory transport not in use?)"
t0=$(date +%s%N)
podman stop -t 10 "$name" >/dev/null 2>&1
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
code=$(podman inspect --format '{{.State.ExitCode}}' "$name")
[[ $code == 0 ]] || fail "exit status $code after SIGTERM"
(( ms <= 2000 )) && say "stopped in $ms ms with exit status $code" || fail "stop took $ms ms (> 2000)"
podman logs "$name" 2>/dev/null | grep -q '"msg":"stopped in' || fail "no 'stopped in' log line"
left=()
for f in $shm; do [[ -e $f ]] && left+=("$f"); done
[[ ${#left[@]} == 0 ]] && say "/dev/shm: none of the daemon's $(wc -w <<<"$shm") files left" ||
  fail "left in /dev/shm: ${left[*]}"

# --- the same image with DDS Security: the cell mounted, the shipped secure profile -----------------------------
if command -v openssl >/dev/null; then
  pki=$(mktemp -d /tmp/contimo-container-pki.XXXXXX)
  secure_name=$name-secure
  "$root/deploy/security/make-test-pki.sh" "$pki" >/dev/null || fail "make-test-pki.sh"
  # The health check's own identity (motion-client: the daemon's service identity may not send pings), with the
  # client id prefix its permissions allow (contimo_reply/client-*).
  sed -e 's#/etc/contimo/security/identity/#/etc/contimo/health-identity/#g' \
      -e 's#<properties>#<properties><property><name>contimo.client_id_prefix</name><value>client</value></property>#' \
      "$root/deploy/profiles/secure.xml" >"$pki/health-profile.xml"
  # The keys are 0600; the container user (uid 10001) must own the ones it reads.
  chown -R 10001 "$pki/contimod" "$pki/client"
  chmod 755 "$pki"  # mktemp's 0700 would keep the container user out of the mounted cell
  mkdir -p "$pki/identity"  # mount point of the daemon's identity inside the read-only cell mount
  chmod 644 "$pki/health-profile.xml"
  if "${run[@]}" -d --name "$secure_name" --ipc host \
       -v "$pki:/etc/contimo/security:ro" -v "$pki/contimod:/etc/contimo/security/identity:ro" \
       -v "$pki/client:/etc/contimo/health-identity:ro" -v "$pki/health-profile.xml:/etc/contimo/health.xml:ro" \
       -e CONTIMO_PROFILE=/opt/contimo/share/contimo/profiles/secure.xml -e CONTIMO_HEALTH_PROFILE=/etc/contimo/health.xml \
       -e CONTIMO_DOMAIN="$domain" "$image" >/dev/null; then
    ok=0
    for _ in $(seq 1 15); do  # bounded: start-up plus authentication
      if host_contimo --profile "$pki/client/profile.xml" --domain "$domain" --timeout 2 ping >/dev/null 2>&1; then ok=1; break; fi
      [[ $(podman inspect --format '{{.State.Running}}' "$secure_name") == true ]] || break
    done
    if [[ $ok == 1 ]]; then
      host_contimo --profile "$pki/client/profile.xml" --domain "$domain" --timeout 5 "${ik[@]}" >"$out" 2>&1
      check_answer "secure container: ik from the host with the client certificate" "$out"
      if host_contimo --domain "$domain" --timeout 3 "${ik[@]}" >"$out" 2>&1; then
        fail "secure container answered a client without a certificate"
      else
        say "secure container: a client without a certificate gets no reply"
      fi
      health=
      for _ in $(seq 1 10); do  # bounded, as above
        podman healthcheck run "$secure_name" >/dev/null 2>&1
        health=$(podman inspect --format '{{.State.Health.Status}}' "$secure_name" 2>/dev/null)
        [[ $health == healthy ]] && break
        sleep 1
      done
      [[ $health == healthy ]] && say "secure container: health check healthy" || fail "secure container: health '$health'"
    else
      podman logs "$secure_name" 2>&1 | tail -10
      fail "secure container: no ping reply with the client certificate"
    fi
    stop_container "$secure_name" "secure container"
  else
    fail "cannot start the secure daemon container"
  fi
  rm -rf "$pki"
else
  say "openssl missing: secure container checks not run"
fi
rm -f "$out"

(( failures == 0 )) || podman logs "$name" 2>&1 | tail -20
finish
