#!/usr/bin/env bash
# System test (issue 5, "several hosts"; docs/several_hosts.md): the central planner and the
# robot agents each in a network namespace of their own, talking Fast DDS over UDP through veth
# pairs, without shared memory (participant profile fleetmap_lan_udp_only), so every message
# crosses the namespaces' links.
#
# Hosts (namespaces named fmnet<pid>-*, addresses that exist only inside them):
#   sw  a bridge br0 (the switch, multicast snooping off) with one port per host of 10.77.0.0/24
#   pl  planner         10.77.0.1/24   (scenario B: also the Discovery Server, UDP 11811)
#   a1  agent 1         10.77.0.11/24
#   a2  agent 2         10.77.0.12/24
#   rt  router          10.77.0.254/24 and 10.77.1.254/24, IPv4 forwarding on, no multicast
#                       routing: unicast passes, multicast discovery does not
#   a3  agent 3         10.77.1.13/24, behind rt
#
# Scenario A, multicast discovery: planner + agents 1 and 2 on the switch explore the sim tests'
# KTH floor; once the run is under way agent 2's link is cut (`ip link set eth0 down` in its
# namespace) for 10 s and restored. Checks: the planner counts robot 2 lost and returned, the run ends OK, every
# region each agent published is integrated exactly once (regions.json sequences against
# agent_<id>.json sensing_operations), agent 3 behind the router does not discover the planner
# by multicast (the negative control of scenario B).
# Scenario B, Discovery Server: fast-discovery-server in pl; planner and agent 1 are its clients
# through ROS_DISCOVERY_SERVER with fleetmap_lan_udp_only, agent 3 behind the router through the
# XML client profile config/dds/fastdds_discovery_client_ip.xml. Before the server runs, a client
# does not find the planner (so the clients do not use multicast). Agent 3's link is cut for 10 s
# and restored with the checks of A; the run ends OK with every region integrated once.
# After each link up the host's static routes are applied again: Linux deletes them on link down.
#
# Exit 0 when every check passes, 1 when one fails (each failure says what was expected and
# what was found), 77 (CTest: skipped) when network namespaces cannot be made here (not root, no
# CAP_SYS_ADMIN). Every namespace and every process started in them is removed on exit.
# Usage: netns_fleet_test.sh CENTRAL_PLANNER ROBOT_AGENT FLEETMAP SOURCE_DIR OUT_DIR
set -u
planner_bin=${1:?central_planner} agent_bin=${2:?robot_agent} fleetmap_bin=${3:?fleetmap}
src=${4:?source dir} out=${5:?out dir}
profiles="$src/config/dds/fastdds_profiles.xml"
client_xml="$src/config/dds/fastdds_discovery_client_ip.xml"
world="$src/config/worlds/kth/50055647.world"   # the sim tests' KTH floor
domain=42            # the fleet's default: nothing outside these namespaces can hear it
# Slow enough that the run outlasts the cut and the agent's recovery. Before agents watched
# their interfaces, one whose 10 s silence recreation fell just before its link came back heard
# nothing until the next one, 10 s later, and at time scale 10 the run could end first (21 Dec
# 2026); now the agent recreates its participant when the link is back (checked below).
time_scale=5
cut_s=10
run_timeout_s=240    # per scenario
tag="fmnet$$"         # fmnet<pid>-<host>: unique per run; see remove_stale below
pl="$tag-pl" sw="$tag-sw" a1="$tag-a1" a2="$tag-a2" rt="$tag-rt" a3="$tag-a3"
namespaces=()
status=0

log() { echo "[$(date +%T.%3N)] $*"; }
fail() { echo "FAIL: $*"; status=1; }
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }

# Every process still in one of our namespaces (only this script starts any) gets SIGTERM, then
# SIGKILL, by pid; then the namespaces go, and their veth pairs with them.
# shellcheck disable=SC2317  # called by the trap
cleanup() {
  local ns pids=()
  for ns in "${namespaces[@]}"; do
    mapfile -t pids < <(ip netns pids "$ns" 2>/dev/null)
    ((${#pids[@]})) && kill "${pids[@]}" 2>/dev/null
  done
  sleep 0.5
  for ns in "${namespaces[@]}"; do
    mapfile -t pids < <(ip netns pids "$ns" 2>/dev/null)
    ((${#pids[@]})) && kill -9 "${pids[@]}" 2>/dev/null
    ip netns delete "$ns" 2>/dev/null
  done
  namespaces=()
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Namespaces of an earlier run of this test that was killed before its trap ran (SIGKILL): the
# name carries that run's pid; they are removed when no such process runs any more.
remove_stale() {
  local ns pid pids=()
  for ns in $(ip netns list 2>/dev/null | awk '{ print $1 }'); do
    [[ $ns =~ ^fmnet([0-9]+)-(sw|pl|a1|a2|rt|a3|probe)$ ]] || continue
    pid=${BASH_REMATCH[1]}
    if [[ $pid == "$$" ]] || kill -0 "$pid" 2>/dev/null; then continue; fi
    mapfile -t pids < <(ip netns pids "$ns" 2>/dev/null)
    ((${#pids[@]})) && kill -9 "${pids[@]}" 2>/dev/null
    ip netns delete "$ns" && echo "removed namespace $ns left by an earlier run"
  done
}

# --- can we make hosts here? -------------------------------------------------------------------
if [[ $(id -u) -ne 0 ]]; then
  echo "SKIPPED: network namespaces need root (CAP_SYS_ADMIN); running as uid $(id -u)"; exit 77
fi
if ! probe=$(ip netns add "$tag-probe" 2>&1); then
  echo "SKIPPED: 'ip netns add' is not permitted here: $probe"; exit 77
fi
ip netns delete "$tag-probe"
remove_stale
for f in "$planner_bin" "$agent_bin" "$fleetmap_bin" "$profiles" "$client_xml" "$world"; do
  [[ -e $f ]] || { echo "FAIL: missing $f"; exit 1; }
done
command -v fastdds >/dev/null || { echo "FAIL: fastdds (Debian fastdds-tools) not found"; exit 1; }
rm -rf "$out"; mkdir -p "$out"

# --- the hosts ---------------------------------------------------------------------------------
host() {  # host NS: a namespace with lo up
  ip netns add "$1" || { echo "FAIL: ip netns add $1"; exit 1; }
  namespaces+=("$1")
  ip -n "$1" link set lo up
}
wire() {  # wire NS_A IF_A NS_B IF_B: a veth pair made inside NS_A, its peer moved to NS_B
  ip -n "$1" link add "$2" type veth peer name "$4" netns "$3" &&
    ip -n "$1" link set "$2" up && ip -n "$3" link set "$4" up
}
address() { ip -n "$1" addr add "$3" dev "$2"; }

# host_routes NS: the static routes of host NS, as its network configuration would set them at
# boot and again whenever its link comes up (Linux deletes the routes through an interface that
# is set down; only the interface's own subnet comes back by itself).
host_routes() {
  case $1 in
    "$a3") ip -n "$1" route replace default via 10.77.1.254 ;;
    *) ip -n "$1" route replace 10.77.1.0/24 via 10.77.0.254 &&
         ip -n "$1" route replace 224.0.0.0/4 dev eth0 ;;   # no default route: multicast by eth0
  esac
}

build_hosts() {
  local ns
  for ns in "$sw" "$pl" "$a1" "$a2" "$rt" "$a3"; do host "$ns"; done
  ip -n "$sw" link add br0 type bridge mcast_snooping 0 && ip -n "$sw" link set br0 up
  for ns in pl a1 a2 rt; do
    wire "$sw" "p-$ns" "$tag-$ns" eth0 || { echo "FAIL: veth to $ns"; exit 1; }
    ip -n "$sw" link set "p-$ns" master br0
  done
  address "$pl" eth0 10.77.0.1/24
  address "$a1" eth0 10.77.0.11/24
  address "$a2" eth0 10.77.0.12/24
  address "$rt" eth0 10.77.0.254/24
  wire "$rt" eth1 "$a3" eth0 || { echo "FAIL: veth router to a3"; exit 1; }
  address "$rt" eth1 10.77.1.254/24
  address "$a3" eth0 10.77.1.13/24
  ip netns exec "$rt" sysctl -qw net.ipv4.ip_forward=1
  for ns in "$pl" "$a1" "$a2" "$a3"; do host_routes "$ns"; done
  if command -v ping >/dev/null; then
    ip netns exec "$a1" ping -q -c 1 -W 2 10.77.0.1 >/dev/null || fail "a1 cannot ping the planner"
    ip netns exec "$a3" ping -q -c 1 -W 2 10.77.0.1 >/dev/null ||
      fail "a3 cannot ping the planner through the router"
  else
    log "ping not installed (iputils-ping): unicast through the router is shown by scenario B alone"
  fi
  log "hosts: $sw (br0) <- $pl 10.77.0.1, $a1 .11, $a2 .12, $rt .254 | $rt 10.77.1.254 <- $a3 .13"
}

# --- processes ---------------------------------------------------------------------------------
# start NS LOG ENV... -- CMD...: runs CMD inside NS in the background, logs to LOG; sets $!.
start() {
  local ns=$1 logfile=$2; shift 2
  local envs=()
  while [[ $1 != -- ]]; do envs+=("$1"); shift; done
  shift
  ip netns exec "$ns" env "${envs[@]}" "$@" >"$logfile" 2>&1 &
}

# Start poses: the ones `fleetmap sim --seed 1` picks on this floor (PickStartPoses).
start_pose() {
  case $1 in
    1) echo -10.056177,-8.842453,-1.549925 ;;
    2) echo 3.614676,-0.651989,2.921221 ;;
    3) echo 2.768023,5.996545,1.776860 ;;
  esac
}

start_agent() {  # start_agent DIR NS ID PROFILE ENV...
  local dir=$1 ns=$2 id=$3 profile=$4; shift 4
  start "$ns" "$dir/logs/robot_agent_$id.log" "$@" -- "$agent_bin" --robot-id "$id" \
    --world "$world" --start "$(start_pose "$id")" --domain "$domain" --seed 1 \
    --time-scale "$time_scale" --no-odometry-noise --out "$dir" --profiles "$profiles" \
    --participant-profile "$profile" --idle-timeout 120
}

start_planner() {  # start_planner DIR ROBOTS PROFILE ENV...
  local dir=$1 robots=$2 profile=$3; shift 3
  start "$pl" "$dir/logs/central_planner.log" "$@" -- "$planner_bin" --robots "$robots" \
    --domain "$domain" --seed 1 --out "$dir" --profiles "$profiles" \
    --participant-profile "$profile" --start-timeout 60 --move-timeout 120
}

# wait_for PID SECONDS: the exit status of PID, or 124 when it still runs after SECONDS.
wait_for() {
  local pid=$1 deadline=$((SECONDS + $2))
  while kill -0 "$pid" 2>/dev/null; do
    ((SECONDS >= deadline)) && return 124
    sleep 0.2
  done
  wait "$pid"
}

# wait_log FILE PATTERN SECONDS: 0 once FILE has a line matching PATTERN (grep -E).
wait_log() {
  local deadline=$((SECONDS + $3))
  until grep -qE "$2" "$1" 2>/dev/null; do
    ((SECONDS >= deadline)) && return 1
    sleep 0.05
  done
}

json() { python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }

# check_run DIR IDS...: outcome OK, every agent ended 0, every region published integrated once.
check_run() {
  local dir=$1; shift
  local outcome id published integrated
  outcome=$(json "$dir/planner.json" 'd["outcome"]' 2>/dev/null)
  [[ $outcome == OK ]] ||
    fail "$dir: planner outcome: expected OK, got '${outcome:-no planner.json}' ($(json \
      "$dir/planner.json" 'd["reason"]' 2>/dev/null))"
  for id in "$@"; do
    published=$(json "$dir/agent_$id.json" 'd["sensing_operations"]' 2>/dev/null)
    [[ -n $published ]] || { fail "$dir: no agent_$id.json"; continue; }
    # The sequences of robot id in the planner's regions.json: must be 0..published-1, once each.
    integrated=$(python3 - "$dir/regions.json" "$id" "$published" <<'EOF'
import collections, json, sys
regions, rid, published = json.load(open(sys.argv[1])), int(sys.argv[2]), int(sys.argv[3])
seqs = [r["sequence"] for r in regions if r["robot_id"] == rid]
dup = sorted(s for s, n in collections.Counter(seqs).items() if n > 1)
lost = sorted(set(range(published)) - set(seqs))
extra = sorted(set(seqs) - set(range(published)))
print(f"{len(seqs)} integrated of {published} published; duplicated {dup}; lost {lost}; "
      f"unknown {extra}")
sys.exit(0 if not dup and not lost and not extra else 1)
EOF
    ) || fail "$dir: robot $id regions: expected each of 0..$((published - 1)) once, got: $integrated"
    log "$dir: robot $id: $integrated"
  done
}

# no_shared_memory SCENARIO PID...: nothing may bypass the links: no process maps shared memory
# (Fast DDS' SHM transport or data sharing would use /dev/shm, common to every namespace).
no_shared_memory() {
  local scenario=$1 pid shm; shift
  for pid in "$@"; do
    shm=$(grep -c '/dev/shm/' "/proc/$pid/maps" 2>/dev/null)
    [[ ${shm:-0} -eq 0 ]] || fail "scenario $scenario: expected no shared memory mapped by" \
      "$(tr '\0' ' ' <"/proc/$pid/cmdline" | cut -c1-60), found $shm mappings:" \
      "$(grep -o '/dev/shm/[^ ]*' "/proc/$pid/maps" | sort -u | head -3 | tr '\n' ' ')"
  done
}

# cut_and_heal SCENARIO PLANNER_LOG NS ROBOT: once the run is under way (ROBOT was given a goal,
# 3 goals in all), the link of NS goes down for $cut_s s and up again; the planner must log
# ROBOT lost before the link comes back and returned within 60 s after. Prints the times.
cut_and_heal() {
  local scenario=$1 plog=$2 ns=$3 robot=$4 t_down t_lost t_up t_back cut
  if ! wait_log "$plog" "goal [0-9]+ -> robot $robot " 120 || ! wait_log "$plog" 'goal [3-9] -> ' 120
  then
    fail "scenario $scenario: expected the run under way (a goal for robot $robot, 3 goals), got:"
    tail -5 "$plog"
  fi
  log "scenario $scenario: under way ($(grep -c 'planner: goal' "$plog") goals); cutting $ns's link"
  t_down=$(now)
  ip -n "$ns" link set eth0 down
  if wait_log "$plog" "robot $robot silent" $((cut_s - 1)); then
    t_lost=$(now)
    log "scenario $scenario: planner marked robot $robot lost $(elapsed "$t_down" "$t_lost") s" \
      "after link down"
  else
    fail "scenario $scenario: expected 'robot $robot silent' within $((cut_s - 1)) s of the cut," \
      "got none"
  fi
  sleep "$(awk -v d="$t_down" -v c="$cut_s" -v n="$(now)" 'BEGIN { s = d + c - n; print (s > 0 ? s : 0) }')" &
  wait $!   # a background sleep, so that SIGTERM (ctest's timeout) is handled at once
  t_up=$(now)
  if ! { ip -n "$ns" link set eth0 up && host_routes "$ns"; }; then
    fail "scenario $scenario: could not bring $ns's link and routes back"
  fi
  cut=$(elapsed "$t_down" "$t_up")
  log "scenario $scenario: $ns's link up again after $cut s"
  awk -v c="$cut" -v want="$cut_s" 'BEGIN { exit !(c >= want) }' ||
    fail "scenario $scenario: expected the link down for $cut_s s, it was down $cut s"
  if wait_log "$plog" "robot $robot heard again" 60; then
    t_back=$(now)
    log "scenario $scenario: planner marked robot $robot returned $(elapsed "$t_up" "$t_back") s" \
      "after link up"
  else
    fail "scenario $scenario: expected 'robot $robot heard again' within 60 s of link up, got none"
  fi
  # The agent saw its interface come back and made a participant that has it (Fast DDS lists
  # interfaces only at creation).
  local alog
  alog="$(dirname "$plog")/robot_agent_$robot.log"
  if grep -q "network interfaces changed from \[lo 127.0.0.1\] to \[eth0 " "$alog"; then
    log "scenario $scenario: $(grep -o 'robot_agent [0-9]*: the network interfaces changed.*' \
      "$alog" | tail -1)"
  else
    fail "scenario $scenario: expected robot_agent $robot to log its interfaces changing back to" \
      "eth0 and a new participant, got: $(grep -c recreated "$alog") recreation(s)"
  fi
}

# check_lost_and_returned SCENARIO DIR: planner.json counts a robot lost and returned.
check_lost_and_returned() {
  local lost returned
  lost=$(json "$2/planner.json" 'd["robots_lost"]' 2>/dev/null)
  returned=$(json "$2/planner.json" 'd["robots_returned"]' 2>/dev/null)
  [[ ${lost:-0} -ge 1 ]] || fail "scenario $1: planner.json robots_lost: expected >= 1, got '$lost'"
  [[ ${returned:-0} -ge 1 ]] ||
    fail "scenario $1: planner.json robots_returned: expected >= 1, got '$returned'"
  log "scenario $1: robots_lost $lost, robots_returned $returned"
  grep -E 'silent|heard again' "$2/logs/central_planner.log"
}

# --- scenario A: multicast discovery, a link cut and healed ------------------------------------
scenario_a() {
  local dir="$out/multicast" t0 planner rc id
  mkdir -p "$dir/logs"
  log "scenario A: multicast discovery, planner + agents 1, 2; agent 2's link cut for $cut_s s"
  t0=$(now)
  start_planner "$dir" 2 fleetmap_lan_udp_only; planner=$!
  local agents=()
  start_agent "$dir" "$a1" 1 fleetmap_lan_udp_only; agents+=($!)
  start_agent "$dir" "$a2" 2 fleetmap_lan_udp_only; agents+=($!)
  local plog="$dir/logs/central_planner.log"

  # Negative control for scenario B: behind the router, multicast discovery finds nothing.
  ip netns exec "$a3" "$fleetmap_bin" --log-level warn echo status --domain "$domain" --count 1 \
    --timeout 6 --profiles "$profiles" --participant-profile fleetmap_lan_udp_only \
    >"$dir/a3_multicast_echo.jsonl" 2>"$dir/logs/a3_multicast_echo.log"
  rc=$?
  [[ $rc -eq 1 ]] || fail "a3 behind the router: expected no planner status by multicast" \
    "(echo exit 1), got exit $rc: $(head -c 300 "$dir/a3_multicast_echo.jsonl")"
  # ... while agent 2 on the switch hears it.
  ip netns exec "$a2" "$fleetmap_bin" --log-level warn echo status --domain "$domain" --count 1 \
    --timeout 20 --profiles "$profiles" --participant-profile fleetmap_lan_udp_only \
    >"$dir/a2_multicast_echo.jsonl" 2>"$dir/logs/a2_multicast_echo.log" ||
    fail "a2 on the switch: expected the planner's status by multicast, got none"

  no_shared_memory A "$planner" "${agents[@]}"
  cut_and_heal A "$plog" "$a2" 2

  wait_for "$planner" "$run_timeout_s"; rc=$?
  [[ $rc -eq 0 ]] || fail "scenario A: central_planner: expected exit 0, got $rc"
  for id in 1 2; do
    wait_for "${agents[id - 1]}" 30; rc=$?
    [[ $rc -eq 0 ]] || fail "scenario A: robot_agent $id: expected exit 0, got $rc"
  done
  log "scenario A: run took $(elapsed "$t0" "$(now)") s"
  check_run "$dir" 1 2
  check_lost_and_returned A "$dir"
}

# --- scenario B: Discovery Server, an agent behind the router ----------------------------------
scenario_b() {
  local dir="$out/discovery_server" t0 planner server rc id
  mkdir -p "$dir/logs"
  log "scenario B: Discovery Server 10.77.0.1:11811; planner + agent 1 (ROS_DISCOVERY_SERVER)," \
    "agent 3 behind the router (XML client profile)"
  start_planner "$dir" 2 fleetmap_lan_udp_only ROS_DISCOVERY_SERVER=10.77.0.1:11811; planner=$!
  # Control: before the server runs, a client on the same switch does not find the planner, so
  # ROS_DISCOVERY_SERVER did make both clients (scenario A's same echo finds it by multicast).
  ip netns exec "$a1" env ROS_DISCOVERY_SERVER=10.77.0.1:11811 "$fleetmap_bin" --log-level warn \
    echo status --domain "$domain" --count 1 --timeout 5 --profiles "$profiles" \
    --participant-profile fleetmap_lan_udp_only >"$dir/a1_no_server_echo.jsonl" \
    2>"$dir/logs/a1_no_server_echo.log"
  rc=$?
  [[ $rc -eq 1 ]] || fail "scenario B: without the server, expected a1 to find no planner status" \
    "(echo exit 1), got exit $rc: $(head -c 300 "$dir/a1_no_server_echo.jsonl")"
  # fast-discovery-server itself, not the `fastdds discovery` Python wrapper, so that stopping
  # it by pid stops the server (the wrapper does not pass signals on).
  local server_bin
  server_bin=$(command -v fast-discovery-server || command -v fastdds)
  if [[ $server_bin == */fastdds ]]; then
    start "$pl" "$dir/logs/discovery_server.log" -- fastdds discovery -i 0 -l 10.77.0.1 -p 11811
  else
    start "$pl" "$dir/logs/discovery_server.log" -- "$server_bin" -i 0 -l 10.77.0.1 -p 11811
  fi
  server=$!
  wait_log "$dir/logs/discovery_server.log" 'Server is running' 10 ||
    { fail "scenario B: the Discovery Server did not start:"; cat "$dir/logs/discovery_server.log"; }
  t0=$(now)
  start_agent "$dir" "$a1" 1 fleetmap_lan_udp_only ROS_DISCOVERY_SERVER=10.77.0.1:11811
  local agent1=$!
  start_agent "$dir" "$a3" 3 fleetmap_discovery_client_ip FASTRTPS_DEFAULT_PROFILES_FILE="$client_xml"
  local agent3=$!
  cut_and_heal B "$dir/logs/central_planner.log" "$a3" 3
  no_shared_memory B "$planner" "$agent1" "$agent3"
  wait_for "$planner" "$run_timeout_s"; rc=$?
  [[ $rc -eq 0 ]] || { fail "scenario B: central_planner: expected exit 0, got $rc";
                       tail -5 "$dir/logs/central_planner.log"; }
  wait_for "$agent1" 30; rc=$?
  [[ $rc -eq 0 ]] || fail "scenario B: robot_agent 1: expected exit 0, got $rc"
  wait_for "$agent3" 30; rc=$?
  [[ $rc -eq 0 ]] || fail "scenario B: robot_agent 3: expected exit 0, got $rc"
  log "scenario B: run took $(elapsed "$t0" "$(now)") s from the agents' start"
  kill "$server" 2>/dev/null
  check_run "$dir" 1 3
  check_lost_and_returned B "$dir"
  grep -q 'goal [0-9]* -> robot 3 ' "$dir/logs/central_planner.log" ||
    fail "scenario B: expected robot 3 (behind the router) to be given a goal, got none"
}

build_hosts
scenario_a
scenario_b
if [[ $status -eq 0 ]]; then
  echo "netns_fleet_test: all checks passed"
else
  echo "netns_fleet_test: FAILED (outputs in $out)"
fi
exit $status
