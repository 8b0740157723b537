#!/usr/bin/env bash
# The program check of the robot program: socnav_fw against a SCIP 2.0 sensor on 127.0.0.1 (the
# stand-alone emulator, looking at the paper scenario's people), camera none and base none (a dry run), on the depot map. The loop runs, the legs and
# track stages run every cycle, a goal sent over the channel is planned and its commands are
# logged, and SIGTERM ends it with exit 0 and a report. The flight recorder writes a file for the
# first supervisor stop, one for the `record` command and one on exit; the one on exit replays identical
# (or, with the camera's images in the loop, is refused by name).
# With CAMERA dummy, the camera is OpenNI2's Dummy device and the vision stages run on its frames,
# with BlazeFace as the face finder and HOG searching the frames in slices, on the camera worker's
# thread.
#   check_socnav_fw_robot.sh SOCNAV_FW SOCNAV_CTL SCIP_EMULATOR LIDAR_PORT COMMAND_PORT MAP WORKDIR
#                            SOCNAV_REPLAY [CAMERA]
set -u
fw=$1 ctl=$2 emulator=$3 lidar_port=$4 port=$5 map=$6 work=$7 replay=$8 camera=${9:-none}
mkdir -p "$work"
rm -rf "$work/rec" && mkdir -p "$work/rec"
fail() { echo "FAIL: $*"; echo "--- socnav_fw:"; cat "$work/fw.log"; exit 1; }

if [ "$camera" = dummy ]; then
  camera_yaml='{driver: openni2, uri: "Dummy"}'
  vision_yaml='perception: {camera_people: vision, gaze: {face_finder: blazeface}, people_search: {finder: hog}}'
else
  camera_yaml='{driver: none}'
  vision_yaml=''
fi
cat > "$work/robot.yaml" <<YAML
$vision_yaml
devices:
  lidar: {driver: hokuyo_scip, host: "127.0.0.1", port: $lidar_port}
  camera: $camera_yaml
  base: {driver: none}
map:
  yaml: "$map"
  initial_pose: {x_m: 2.0, y_m: 2.0, yaw_rad: 0.0}
command:
  address: "127.0.0.1"
  port: $port
recorder: {seconds: 30, directory: "$work/rec"}
# The emulator's scans are of the paper's room, not of the depot: a localiser would rightly call
# the robot lost there and refuse the goal.
localisation: {enabled: false}
YAML

"$emulator" --port "$lidar_port" --seconds 60 > "$work/emulator.log" 2>&1 &
emulator_pid=$!
sleep 0.3
"$fw" --config "$work/robot.yaml" --json "$work/fw.json" > "$work/fw.log" 2>&1 &
pid=$!
trap 'kill $pid $emulator_pid 2>/dev/null' EXIT

for _ in $(seq 100); do "$ctl" --connect "127.0.0.1:$port" --timeout-ms 100 status > "$work/status.json" 2>/dev/null && break; sleep 0.1; done
grep -q '"pose":{"x":2,"y":2,"yaw":0}' "$work/status.json" || fail "status: $(cat "$work/status.json")"
grep -q '"pose_source":"odometry from the configured initial pose"' "$work/status.json" || fail "pose source: $(cat "$work/status.json")"
"$ctl" --connect "127.0.0.1:$port" goal 0.1 0.1 > "$work/wall.json"
grep -q '"error":"refused"' "$work/wall.json" || fail "goal in a wall: $(cat "$work/wall.json")"
"$ctl" --connect "127.0.0.1:$port" goal 28 13 > "$work/goal.json" || fail "goal: $(cat "$work/goal.json")"
sleep 1.5
"$ctl" --connect "127.0.0.1:$port" status > "$work/status.json"
grep -q '"goal_state":"active"' "$work/status.json" || fail "goal not active: $(cat "$work/status.json")"
grep -q '"action":"go"\|"action":"wait"' "$work/status.json" || fail "no action: $(cat "$work/status.json")"
"$ctl" --connect "127.0.0.1:$port" stop | grep -q '"ok":true' || fail "stop"
sleep 0.5
"$ctl" --connect "127.0.0.1:$port" status | grep -q '"stops":\["operator-stop"\]' || fail "stop not held"
"$ctl" --connect "127.0.0.1:$port" resume | grep -q '"ok":true' || fail "resume"
"$ctl" --connect "127.0.0.1:$port" record | grep -q '"ok":true' || fail "record"
sleep 0.3

kill -TERM $pid; wait $pid; rc=$?
trap 'kill $emulator_pid 2>/dev/null' EXIT
[ $rc -eq 0 ] || fail "socnav_fw exited $rc on SIGTERM"
grep -q 'dry run: .* vx=0\.[0-9]*[1-9]' "$work/fw.log" || fail "no moving command logged"
grep -q 'stopped by signal' "$work/fw.log" || fail "no orderly stop"
# The first stop raised writes one (a stop within recorder.seconds of it writes none).
for why in 'stop-*' command exit; do
  ls "$work/rec/"socnav-*-$why.rec > /dev/null 2>&1 || fail "no flight recording for $why: $(ls "$work/rec")"
done
grep -q '3 flight recording(s) written, 0 failed' "$work/fw.log" || fail "recordings: $(grep flight "$work/fw.log")"
"$replay" "$work/rec/"socnav-*-exit.rec > "$work/replay.log" 2>&1; replay_rc=$?
if [ "$camera" = dummy ]; then
  [ $replay_rc -eq 2 ] && grep -q 'camera images' "$work/replay.log" || fail "replay of a vision run: $replay_rc $(cat "$work/replay.log")"
else
  [ $replay_rc -eq 0 ] && grep -q '^identical' "$work/replay.log" || fail "replay: $replay_rc $(cat "$work/replay.log")"
fi
python3 - "$work/fw.json" "$camera" <<'PY' || fail "report: $(cat "$work/fw.json")"
import json, sys
r = json.load(open(sys.argv[1]))
cycles = r["timing"]["cycles"]
stages = {s["name"]: s for s in r["timing"]["stages"]}
assert cycles >= 20, cycles
for name in ("sense", "legs", "track", "plan", "control"):
    assert stages[name]["count"] == cycles, (name, stages[name]["count"], cycles)
if sys.argv[2] == "dummy":  # a frame every cycle at 30 Hz: persons and gaze run on most
    for name in ("persons", "gaze"):
        assert stages[name]["count"] >= cycles // 2, (name, stages[name]["count"], cycles)
        assert stages[name]["heap_allocations"] == 0, (name, stages[name])
    # OpenNI2 is read on the driver's own thread, and the face finder runs on the camera worker's:
    # the loop's thread stays off the heap.
    assert r["memory"]["heap_allocations_after_init"] == 0, r["memory"]
    gaze = r["timing"]["gaze"]
    assert gaze["face_finder"] == "blazeface" and gaze["on_worker_thread"], gaze
    assert gaze["frames_judged"] > 0, gaze
    assert gaze["people_finder"] == "hog" and gaze["slices_searched"] > 0, gaze
    assert gaze["search_failures"] == 0, gaze
assert r["commands"]["executed"] >= 5 and r["commands"]["refused"] == 1, r["commands"]
assert r["base"]["moving_commands"] > 0, r["base"]
assert r["lidar"]["scans_used"] >= cycles - 2, r["lidar"]
assert r["memory"]["heap_allocations_after_init"] == 0, r["memory"]
print(f"socnav_fw: {cycles} cycles, legs and track every cycle, {r['base']['moving_commands']} moving commands logged")
PY
