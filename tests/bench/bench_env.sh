# Sourced by the benchmark scripts (bench_env.sh NAME): a scratch directory `work`, the daemons' `pids` (append
# each one started) and their clean-up at exit, and `run`, the command prefix every daemon and client takes: as
# root a network namespace of the script's own (NAME and the pid; its loopback only, so no other participant on
# the machine can meet these), otherwise empty (the loopback profile's domain $CONTIMO_BENCH_DOMAIN, default 7).
domain=${CONTIMO_BENCH_DOMAIN:-7}
work=$(mktemp -d)
pids=()
ns=
bench_cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  [ -z "$ns" ] || ip netns del "$ns" 2>/dev/null || true
  rm -rf "$work"
}
trap bench_cleanup EXIT
run=()
if [ "$(id -u)" = 0 ] && ip netns add "$1$$" 2>/dev/null; then
  ns=$1$$
  ip -n "$ns" link set lo up
  run=(ip netns exec "$ns")
fi
