#!/usr/bin/env bash
# The program check of the command channel, as an operator uses it: socnav_sim on the empty
# scenario in real time with its channel on 127.0.0.1; socnav_ctl sends a goal 1.5 m ahead and
# the status reports it reached within the time that takes (6.8 s at 0.22 m/s, 25 s allowed).
# Malformed, oversized, unknown, unauthenticated and flooding lines get error replies, a goal in
# a wall is refused with the state kept, and the loop keeps its deadlines: 0 misses.
#   check_socnav_sim_realtime.sh SOCNAV_SIM SOCNAV_CTL PORT WORKDIR
set -u
sim=$1 ctl=$2 port=$3 work=$4
mkdir -p "$work"
fail() { echo "FAIL: $*"; echo "--- socnav_sim:"; cat "$work/sim.log"; exit 1; }
ctl() { "$ctl" --connect "127.0.0.1:$port" --secret s3cret "$@"; }

printf 'command:\n  secret: "s3cret"\n  telemetry_period_ms: 200\n' > "$work/sim.yaml"
"$sim" --scenario empty --realtime --command "127.0.0.1:$port" --config "$work/sim.yaml" \
  --json "$work/sim.json" > "$work/sim.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null' EXIT

for _ in $(seq 100); do ctl --timeout-ms 100 status > "$work/status.json" 2>/dev/null && break; sleep 0.1; done
grep -q '"goal_state":"none"' "$work/status.json" || fail "no status before the goal: $(cat "$work/status.json")"

# A goal in the wall (cell 6,1): refused, and the state stays as it was.
ctl goal 4.875 1.125 > "$work/wall.json"; rc=$?
[ $rc -eq 1 ] && grep -q '"error":"refused"' "$work/wall.json" || fail "goal in a wall ($rc): $(cat "$work/wall.json")"
ctl status | grep -q '"goal_state":"none"' || fail "a refused goal changed the state"

ctl goal 1.875 1.125 > "$work/goal.json" || fail "goal refused: $(cat "$work/goal.json")"
grep -q '"goal_state":"active"' "$work/goal.json" || fail "goal not active: $(cat "$work/goal.json")"

# Bad lines while it drives: each refused with its own error.
expect_error() {
  local what=$1 error=$2; shift 2
  "$ctl" --connect "127.0.0.1:$port" "$@" > "$work/bad.json"; local rc=$?
  [ $rc -eq 1 ] && grep -q "\"error\":\"$error\"" "$work/bad.json" || fail "$what ($rc): $(cat "$work/bad.json")"
}
expect_error "malformed line" malformed send '{"cmd":"goal","x":1,'
expect_error "not JSON" malformed send 'goal 1 2'
expect_error "unknown command" unknown_command --secret s3cret send '{"cmd":"dance","secret":"s3cret"}'
expect_error "no secret" unauthenticated status
expect_error "wrong secret" unauthenticated --secret nope status
expect_error "oversized line" oversized send "{\"cmd\":\"status\",\"pad\":\"$(head -c 3000 /dev/zero | tr '\0' x)\"}"
# A flood: 40 lines in one burst; those past the cycle's allowance are refused as a flood.
python3 - "$port" > "$work/flood.txt" <<'PY' || fail "flood: $(cat "$work/flood.txt")"
import socket, sys, time
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.settimeout(2.0)
for _ in range(40):
    s.sendto(b'{"cmd":"status","secret":"s3cret"}', ("127.0.0.1", int(sys.argv[1])))
replies = []
try:
    while len(replies) < 40:
        replies.append(s.recv(8192).decode())
except socket.timeout:
    pass
flood = sum('"error":"flood"' in r for r in replies)
print(len(replies), "replies,", flood, "refused as a flood")
sys.exit(0 if flood > 0 else 1)
PY

reached=0
for _ in $(seq 250); do
  ctl status > "$work/status.json" 2>/dev/null
  if grep -q '"goal_state":"reached"' "$work/status.json"; then reached=1; break; fi
  sleep 0.1
done
[ $reached -eq 1 ] || fail "not reached within 25 s: $(cat "$work/status.json")"
grep -q '"pose":{"x":' "$work/status.json" || fail "status without a pose: $(cat "$work/status.json")"
ctl --count 2 watch > "$work/watch.txt" || fail "watch: $(cat "$work/watch.txt")"
[ "$(grep -c '"type":"telemetry"' "$work/watch.txt")" -eq 2 ] || fail "watch: $(cat "$work/watch.txt")"
ctl status | grep -q '"deadline_misses":0,' || fail "deadline misses: $(ctl status)"

kill -TERM $pid; wait $pid; rc=$?
trap - EXIT
[ $rc -eq 0 ] || fail "socnav_sim exited $rc on SIGTERM"
grep -q '"deadline_misses": 0,' "$work/sim.json" || fail "the report counts deadline misses"
echo "socnav_sim --realtime --command: goal reached, bad lines refused, 0 deadline misses"
