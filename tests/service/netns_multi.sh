#!/usr/bin/env bash
# Three daemons on three "hosts" as one service (CTest label netns): network namespaces h1..h3 joined by veth
# pairs to a bridge in a fourth namespace (the switch), UDP only, each participant's transport limited to its
# host's address. contimo-load on h1 (round-robin over the instances). Checks:
#   spread   every call answered once (lost 0, misrouted 0, late 0), each instance within 20 % of the mean;
#   drain    SIGTERM to one daemon mid-run: lost 0, it exits 0;
#   kill     SIGKILL to one mid-run: only calls sent before the client stopped choosing it may be lost (each is a
#            timeout: bounded below), misrouted 0; a run right after loses none and only the two left answer.
#
#   tests/service/netns_multi.sh CONTIMOD CONTIMO_LOAD
#   tests/service/netns_multi.sh CONTIMOD CONTIMO_LOAD --discovery-server FAST_DISCOVERY_SERVER PROFILE_DIR
#
# Fast DDS simple discovery (multicast: a route for 224.0.0.0/4 on each host's eth0; checked: each host sent
# multicast datagrams), or with --discovery-server the Fast DDS Discovery Server on h1, started as the README says
# with PROFILE_DIR/fast-discovery-server.xml, and every participant's profile made from
# PROFILE_DIR/discovery-server.xml (the shipped files with 127.0.0.1 replaced by the host's and the server's
# addresses), on a network without multicast: no multicast route on any host (checked: a multicast destination
# is unreachable), eth0 without the MULTICAST flag, the switch's ports flooding no multicast.
# Names carry the pid, so concurrent runs do not collide; everything is removed on exit, failure included.
# Needs root (or CAP_NET_ADMIN + CAP_SYS_ADMIN) and iproute2; exit 77 (skipped) where namespaces cannot be made.
set -u
contimod=${1:?usage: netns_multi.sh CONTIMOD CONTIMO_LOAD}
load=${2:?usage: netns_multi.sh CONTIMOD CONTIMO_LOAD}
discovery_server= ds_profile=
if [ "${3:-}" = --discovery-server ]; then
  discovery_server=${4:?--discovery-server needs FAST_DISCOVERY_SERVER PROFILE_DIR}
  ds_profile=${5:?--discovery-server needs FAST_DISCOVERY_SERVER PROFILE_DIR}/discovery-server.xml
  ds_server_profile=$(dirname "$ds_profile")/fast-discovery-server.xml
fi
tag="cm$$"
sw="$tag-sw"
hosts=("$tag-h1" "$tag-h2" "$tag-h3")
work=$(mktemp -d)
pids=()
daemon_pid=()  # by host number
subnet=10.18.0

cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
  for n in "${hosts[@]}" "$sw"; do ip netns del "$n" 2>/dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT

command -v ip >/dev/null || { echo "SKIP: needs iproute2 (ip)"; exit 77; }
ip netns add "$sw" 2>"$work/err" || { echo "SKIP: cannot create a network namespace: $(cat "$work/err")"; exit 77; }
die() { echo "FAIL: $*"; exit 1; }
ip -n "$sw" link add br0 type bridge || die "cannot create the bridge"
ip -n "$sw" link set br0 up
for i in 1 2 3; do
  h=${hosts[$((i - 1))]}
  ip netns add "$h" || die "cannot create $h"
  ip -n "$sw" link add "p$i" type veth peer name eth0 netns "$h" || die "cannot create the veth pair of $h"
  ip -n "$sw" link set "p$i" master br0 up
  ip -n "$h" addr add "$subnet.$i/24" dev eth0
  ip -n "$h" link set eth0 up
  ip -n "$h" link set lo up
  if [ -n "$discovery_server" ]; then
    ip -n "$h" link set eth0 multicast off
    bridge -n "$sw" link set dev "p$i" mcast_flood off || die "cannot turn multicast flooding off on p$i"
    ip -n "$h" route get 239.255.0.1 >/dev/null 2>&1 && die "$h can still reach a multicast group"
  else
    ip -n "$h" route add 224.0.0.0/4 dev eth0
  fi
done

# One profile per host: UDPv4 on its own address only; a 3 s lease (a killed daemon is dropped within it).
profile() {
  local addr=$1
  cat <<XML
<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>host_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>$addr</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="contimo_netns" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>host_udp</transport_id></userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
XML
}
# Discovery Server: the shipped profiles with this host's address and the server's (h1, port 11811).
ds_profile_for() {
  sed -e "s#<interfaceWhiteList><address>127.0.0.1</address>#<interfaceWhiteList><address>$1</address>#" \
      -e "s#<address>127.0.0.1</address><port>11811</port>#<address>$subnet.1</address><port>11811</port>#" "$2"
}
if [ -n "$discovery_server" ]; then
  for i in 1 2 3; do ds_profile_for "$subnet.$i" "$ds_profile" >"$work/h$i.xml"; done
  ds_profile_for "$subnet.1" "$ds_server_profile" >"$work/server.xml"
  for f in "$work/h2.xml" "$work/server.xml"; do
    grep -q "<address>$subnet.1</address><port>11811</port>" "$f" || die "$f: no server locator to replace"
    grep -q "<interfaceWhiteList><address>$subnet" "$f" || die "$f: no interfaceWhiteList address to replace"
  done
  ip netns exec "${hosts[0]}" "$discovery_server" -x "$work/server.xml" >"$work/server.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 50); do  # bounded: 5 s for the server's UDP port
    ip netns exec "${hosts[0]}" ss -Huln "sport = :11811" | grep -q . && break
    sleep 0.1
  done
  ip netns exec "${hosts[0]}" ss -Huln "sport = :11811" | grep -q . || die "no discovery server: $(cat "$work/server.log")"
else
  for i in 1 2 3; do profile "$subnet.$i" >"$work/h$i.xml"; done
fi

# Daemon i on host i (index 0..2); only host1's takes unaddressed requests.
start_daemon() {
  local i=$1 unaddressed=no
  [ "$i" = 1 ] && unaddressed=yes
  ip netns exec "${hosts[$((i - 1))]}" "$contimod" --domain 7 --profile "$work/h$i.xml" --instance-id "host$i" \
    --workers 1 --unaddressed $unaddressed --stats-s 0 --log-level warn >>"$work/daemon$i.log" 2>&1 &
  daemon_pid[$i]=$!
  pids+=($!)
}
for i in 1 2 3; do start_daemon $i; done

# contimo-load on h1: round-robin over `instances` daemons, bounded in count and time. Prints its table.
run_load() {
  local out=$1 instances=$2; shift 2
  timeout 60 ip netns exec "${hosts[0]}" "$load" --domain 7 --profile "$work/h1.xml" --spread round-robin \
    --instances "$instances" --clients 3 --warmup 10 --duration 20 --mix ik=1 "$@" >"$out" 2>"$out.err"
  local rc=$?
  [ $rc -eq 124 ] && echo "FAIL: contimo-load hung (killed after 60 s)"
  cat "$out" "$out.err"
  return $rc
}
field() { sed -nE "s/.*$1 ([0-9]+).*/\\1/p" "$2"; }
answered() { sed -nE "s/.* host$1=([0-9]+).*/\\1/p" "$2"; }
fail=0
check_clean() {  # name file: lost, misrouted, late all 0
  local n=$1 f=$2
  for what in lost misrouted late; do
    [ "$(field "$what" "$f")" = 0 ] || { echo "FAIL [$n]: $what $(field "$what" "$f")"; fail=1; }
  done
}

echo "== spread"
run_load "$work/spread.txt" 3 --requests 3000 --timeout-ms 3000
check_clean spread "$work/spread.txt"
total=0
for i in 1 2 3; do total=$((total + $(answered $i "$work/spread.txt" | grep . || echo 0))); done
for i in 1 2 3; do
  n=$(answered $i "$work/spread.txt")
  [ -n "$n" ] || { echo "FAIL [spread]: host$i answered nothing"; fail=1; continue; }
  # within 20 % of the mean: |3n - total| <= 0.2 total
  d=$((3 * n - total)); d=${d#-}
  [ $((5 * d)) -le "$total" ] || { echo "FAIL [spread]: host$i answered $n of $total"; fail=1; }
done

# Datagrams host i received so far (its eth0).
rx() { ip netns exec "${hosts[$(($1 - 1))]}" cat /sys/class/net/eth0/statistics/rx_packets; }
# Waits (bounded: 15 s) until host i has received 400 datagrams more than `base`: the load run has discovered the
# instances and is sending (discovery alone is tens of datagrams; discovery takes ~0.5 s with simple discovery,
# up to ~1.5 s through the server, so a fixed sleep would signal before some runs start).
wait_for_load() {
  local i=$1 base=$2
  for _ in $(seq 300); do
    [ $(($(rx "$i") - base)) -ge 400 ] && return 0
    sleep 0.05
  done
  echo "FAIL: no load reached host$i within 15 s"; fail=1
}

echo "== drain: SIGTERM to host3 mid-run"
base=$(rx 3)
run_load "$work/drain.txt" 3 --requests 4000 --timeout-ms 3000 &
lp=$!
wait_for_load 3 "$base"
kill -TERM "${daemon_pid[3]}"
wait "${daemon_pid[3]}"; rc=$?
[ $rc -eq 0 ] || { echo "FAIL [drain]: host3 exit status $rc"; fail=1; }
wait $lp
check_clean drain "$work/drain.txt"

echo "== kill: SIGKILL to host2 mid-run (host3 restarted first)"
start_daemon 3
base=$(rx 2)
run_load "$work/kill.txt" 3 --requests 6000 --timeout-ms 1000 &
lp=$!
wait_for_load 2 "$base"
kill -KILL "${daemon_pid[2]}"
wait $lp
lost=$(field lost "$work/kill.txt")
[ "$(field misrouted "$work/kill.txt")" = 0 ] || { echo "FAIL [kill]: misrouted"; fail=1; }
# Each lost call is a 1 s timeout of a call sent to host2 before the client stopped choosing it (its status older
# than 2.5 s): at most ~3 per client thread.
[ -n "$lost" ] && [ "$lost" -le 15 ] || { echo "FAIL [kill]: lost ${lost:-?} (at most 15 expected)"; fail=1; }
run_load "$work/after.txt" 2 --requests 1500 --timeout-ms 3000
check_clean after-kill "$work/after.txt"
[ -z "$(answered 2 "$work/after.txt")" ] || { echo "FAIL [after-kill]: the killed host2 answered"; fail=1; }

# IPv4 multicast datagrams host i sent (its namespace's IpExt OutMcastPkts in /proc/net/netstat).
mcast_sent() {
  ip netns exec "${hosts[$(($1 - 1))]}" awk '/^IpExt:/ { if (!n) { for (k = 1; k <= NF; ++k) col[$k] = k; n = 1 }
    else print $col["OutMcastPkts"] }' /proc/net/netstat
}
if [ -z "$discovery_server" ]; then  # simple discovery did use multicast (so the variant without it means something)
  for i in 1 2 3; do
    [ "$(mcast_sent $i)" -gt 0 ] 2>/dev/null || { echo "FAIL [multicast]: host$i sent no multicast datagram"; fail=1; }
  done
fi
echo "multicast datagrams sent: host1 $(mcast_sent 1), host2 $(mcast_sent 2), host3 $(mcast_sent 3)"

if [ $fail -ne 0 ]; then  # what the daemons (and the discovery server) said
  for f in "$work"/daemon*.log "$work"/server.log; do [ -s "$f" ] && { echo "-- $(basename "$f")"; tail -n 20 "$f"; }; done
fi
[ $fail -eq 0 ] && echo PASS
exit $fail
