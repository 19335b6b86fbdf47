#!/bin/bash
# The browser test (CTest label `browser`): contimod and contimo-gateway on a private DDS domain, then
# page_test.js in Debian's headless Chromium. puppeteer-core comes from the npm registry with `npm ci` (the
# committed package-lock.json) into the build folder, once; screenshots land in the build folder too.
#   run_browser_test.sh CONTIMOD CONTIMO_GATEWAY CONTIMO CONTIMO_LOAD WORK_DIR
set -euo pipefail
contimod=$1 gateway=$2 contimo=$3 load=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
for tool in node npm /usr/bin/chromium; do
  command -v "$tool" >/dev/null || { echo "run_browser_test.sh: $tool is missing (deploy/setup.sh installs nodejs, npm, chromium)" >&2; exit 1; }
done
mkdir -p "$work"
cp "$here/package.json" "$here/package-lock.json" "$here/page_test.js" "$work/"
if ! cmp -s "$here/package-lock.json" "$work/node_modules/.package-lock.json.installed" 2>/dev/null; then
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  cp "$here/package-lock.json" "$work/node_modules/.package-lock.json.installed"
fi

# A domain of the feature range (160..229), by pid as the C++ tests choose theirs.
domain=$((160 + $$ % 70))
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
"$contimod" --domain "$domain" --log-level warn >"$work/contimod.log" 2>&1 &
pids+=($!)
"$gateway" --domain "$domain" --listen 127.0.0.1:0 >"$work/gateway.out" 2>&1 &
pids+=($!)
port=
for _ in $(seq 100); do
  port=$(sed -n 's/.*"event":"listening".*"port":\([0-9]*\).*/\1/p' "$work/gateway.out" | head -1)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "contimo-gateway did not start:"; cat "$work/gateway.out"; exit 1; }
# (page_test.js waits until the page's stream says the daemon is live.)
node "$work/page_test.js" "http://127.0.0.1:$port/" "$work/screenshots" "$contimo" "$load" "$domain"
