#!/usr/bin/env bash
# The real hal process and sim.door_ecus as separate processes on vcan0, components over DDS
# (run inside tools/vcan-sandbox; vcan0 is switched to CAN FD).
#
#   hal_sim_ecus_hil_test.sh <activedoor> door  the simulated door (drive, sensor node, lock;
#                                               latched) and the hal close the loop: sensor_frame
#                                               carries the potentiometer, encoder and latch as
#                                               valid, latch_state MAIN_LATCH, angle ~0; no
#                                               sensor, drive or lock frame rejected on
#                                               component_health (a late frame may be);
#                                               candump sees every frame of both sides
#   hal_sim_ecus_hil_test.sh <activedoor> crc   the sensor node silent; cansend injects
#                                               DoorSensor_Fast frames: with a bad CRC they are
#                                               rejected and component_health names the
#                                               rejection (ERROR); the very same frames with the
#                                               right CRC are accepted (angle 0.5 rad on
#                                               sensor_frame, valid) and the fault clears. The
#                                               CRC byte is the only difference.
set -uo pipefail

activedoor=${1:?usage: $0 <activedoor> door|crc}
mode=${2:?usage: $0 <activedoor> door|crc}
here=$(cd "$(dirname "$0")" && pwd)
for t in cansend candump timeout python3; do
  command -v "$t" >/dev/null || { echo "FAIL: $t not found: run tools/install-deps"; exit 1; }
done

# shellcheck source-path=SCRIPTDIR source=hil_lib.sh
. "$here/hil_lib.sh"

# sensor_fast_frames good|bad: DoorSensor_Fast frames for cansend (FD, BRS, 12 bytes), one line
# per counter 0..255 (Profile 5's whole counter range, so a stream that cycles through them
# stays in sequence across the wrap): angle and accelerometer valid, hinge angle 0.5 rad (raw 10000), accel 0;
# the E2E Profile 5 CRC-16/CCITT-FALSE (over bytes 2..11, then data ID 3361 = 0x0D21 low byte
# first; stored low byte first) right, or inverted for "bad". Computed once: under UML a python
# start takes a good part of a second.
sensor_fast_frames() {
  python3 - "$1" <<'PY'
import sys
kind = sys.argv[1]
def crc16(data, c=0xFFFF):
    for b in data:
        c ^= b << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) & 0xFFFF if c & 0x8000 else (c << 1) & 0xFFFF
    return c
for k in range(256):
    # bytes 0-1 CRC, 2 counter, 3 flags (AngleValid 0x20, AccelValid 0x40), 4-5 angle raw
    payload = [0, 0, k, 0x60, 0x10, 0x27, 0, 0, 0, 0, 0, 0]
    c = crc16(payload[2:] + [0x21, 0x0D])
    payload[0], payload[1] = c & 0xFF, c >> 8
    if kind == "bad":
        payload[0] ^= 0xFF
    print("120##1" + "".join("%02X" % b for b in payload))
PY
}

# launch NAME YAML DOMAIN: starts `activedoor launch` in the background.
launch() {
  "$activedoor" launch "$here/$2" --domain "$3" --duration 1200 >"$dir/$1.log" 2>&1 &
  pids+=("$!")
  eval "${1}_pid=$!"
}

# hal_health DOMAIN: the newest component_health sample of the hal (echo of 12 samples).
hal_health() {
  "$activedoor" topic echo component_health --count 12 --wait 30 --domain "$1" >"$dir/health_all" 2>&1
  awk 'BEGIN {RS = "---"} /component_name: "hal"/ {last = $0} END {print last}' "$dir/health_all"
}

wait_for_hal() { # the hal sends Drive1_Command: it is up (else give up at once)
  timeout 60 candump -n 1 vcan0,100:7FF >/dev/null 2>&1
  check "the hal sends Drive1_Command (0x100) within 60 s" [ $? = 0 ]
  [ "$fail" = 0 ] || { show hal.log ecus.log; exit 1; }
}

case $mode in
door)
  launch ecus sim_ecus_vcan0.yaml 82
  launch hal hal_sim_ecus_vcan0.yaml 82
  wait_for_hal
  timeout 60 candump -n 1 vcan0,120:7FF >/dev/null 2>&1  # the simulated ECUs may start later
  check "the simulated sensor node sends DoorSensor_Fast (0x120) within 60 s" [ $? = 0 ]
  timeout 60 candump -L -n 400 vcan0 >"$dir/candump" 2>&1
  # candump -L: "(1797136664.449686) vcan0 120##1..." (FD)
  for id in 100 110 120 140 141; do
    check "candump sees id $id" grep -q " vcan0 $id#" "$dir/candump"
  done
  sleep 3  # E2E VALID everywhere (the lock's 20 ms frames need 4)
  "$activedoor" topic echo sensor_frame --count 1 --wait 30 --domain 82 >"$dir/frame" 2>&1
  check "topic echo sensor_frame exits 0" [ $? = 0 ]
  mask=$(awk '/^valid_mask:/ {print $2}' "$dir/frame")
  mask=${mask:-0}
  check "potentiometer, encoder and latch valid (valid_mask $mask has bits 0, 1, 8)" \
    [ $((mask & 0x103)) = $((0x103)) ]
  check "latch_state MAIN_LATCH (the simulated lock holds the door)" \
    grep -q '^latch_state: LATCH_MAIN_LATCH' "$dir/frame"
  angle=$(awk -F'[][]' '/^joint_angle:/ {print $2}' "$dir/frame")
  check "joint_angle ~ 0 rad (latched; got ${angle:-none})" \
    python3 -c "import sys; sys.exit(0 if abs(float('${angle:-9}')) < 0.01 else 1)"
  hal_health 82 >"$dir/health"
  check "component_health of the hal came" grep -q 'component_name: "hal"' "$dir/health"
  # Frames that decode and pass E2E: no fault names a rejected frame. A frame that came late is
  # a timing matter (the simulated ECUs run in real time on a possibly loaded host), not a
  # defect of the loop, so a "no fresh frame" fault alone is tolerated here.
  for what in DoorSensor_Fast Drive1_Feedback DoorLock_Status; do
    check "no $what frame rejected on the hal's health" \
      bash -c '! grep "$1" "$2" | grep -qv "no fresh frame"' _ "$what" "$dir/health"
  done
  check "the hal is still running" alive "$hal_pid"
  check "the simulated ECUs are still running" alive "$ecus_pid"
  [ "$fail" = 0 ] || { show hal.log ecus.log frame health health_all; head -20 "$dir/candump"; }
  ;;

crc)
  launch ecus sim_ecus_silent_vcan0.yaml 83
  launch hal hal_slow_sensor_vcan0.yaml 83
  sensor_fast_frames bad >"$dir/bad_frames"
  sensor_fast_frames good >"$dir/good_frames"
  mapfile -t bad_frames <"$dir/bad_frames"
  mapfile -t good_frames <"$dir/good_frames"
  check "bad and good frames differ in the CRC byte only" \
    [ "$(cut -c9- "$dir/bad_frames")" = "$(cut -c9- "$dir/good_frames")" ]
  wait_for_hal
  for k in 0 1 2 3 4 5; do cansend vcan0 "${bad_frames[$k]}"; done
  sleep 6  # past the start-up grace (5 sensor timeouts of 1 s)
  for k in 6 7; do cansend vcan0 "${bad_frames[$k]}"; done
  hal_health 83 >"$dir/health_bad"
  check "component_health: DoorSensor_Fast rejected as E2E ERROR (the CRC class)" \
    grep -q 'DoorSensor_Fast (0x120): no valid frame .*frames rejected: ERROR' "$dir/health_bad"
  "$activedoor" topic echo sensor_frame --count 1 --wait 30 --domain 83 >"$dir/frame_bad" 2>&1
  mask=$(awk '/^valid_mask:/ {print $2}' "$dir/frame_bad")
  check "bad-CRC frames: potentiometer not valid (valid_mask ${mask:-none})" \
    [ $(( ${mask:-1} & 1 )) = 0 ]

  # The same frames, CRC right, counters in sequence, 20 per second until we are done, from one
  # process on a raw CAN FD socket: a cansend per frame is a process start each, which a loaded
  # guest can stretch past the 1 s sensor timeout.
  start=$(date +%s.%N)
  python3 - "$dir/good_frames" <<'PY' &
import socket, struct, sys, time
frames = []
for line in open(sys.argv[1]).read().split():
    can_id, rest = line.split("##")
    frames.append((int(can_id, 16), int(rest[0], 16), bytes.fromhex(rest[1:])))
s = socket.socket(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)
s.setsockopt(socket.SOL_CAN_RAW, socket.CAN_RAW_FD_FRAMES, 1)
s.bind(("vcan0",))
k = 0
while True:
    can_id, flags, data = frames[k]
    s.send(struct.pack("=IBBBB64s", can_id, len(data), flags, 0, 0, data))
    k = (k + 1) % len(frames)
    time.sleep(0.05)
PY
  pids+=("$!")
  accepted=0
  until_s=$((SECONDS + 300))  # each echo starts a process and discovers: slow on a loaded guest
  while ((SECONDS < until_s)); do
    "$activedoor" topic echo sensor_frame --count 1 --wait 30 --domain 83 >"$dir/frame_good" 2>&1
    mask=$(awk '/^valid_mask:/ {print $2}' "$dir/frame_good")
    if [ $(( ${mask:-0} & 1 )) = 1 ]; then accepted=1; break; fi
    sleep 0.5
  done
  echo "right-CRC frames accepted after $(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN {printf "%.1f", b - a}') s"
  check "right-CRC frames: potentiometer valid on sensor_frame (valid_mask ${mask:-none})" [ "$accepted" = 1 ]
  angle=$(awk -F'[][]' '/^joint_angle:/ {print $2}' "$dir/frame_good")
  check "right-CRC frames: joint_angle 0.5 rad, the injected value (got ${angle:-none})" \
    python3 -c "import sys; sys.exit(0 if abs(float('${angle:-9}') - 0.5) < 1e-3 else 1)"
  cleared=0
  for try in $(seq 5); do
    hal_health 83 >"$dir/health_good"
    if grep -q 'component_name: "hal"' "$dir/health_good" &&
       ! grep -q 'DoorSensor_Fast' "$dir/health_good"; then cleared=1; break; fi
  done
  check "the DoorSensor_Fast fault cleared with the right CRC" [ "$cleared" = 1 ]
  check "the hal logged the rejection" grep -q 'fault 1: DoorSensor_Fast (0x120): .*frames rejected: ERROR' "$dir/hal.log"
  [ "$fail" = 0 ] || show hal.log ecus.log health_bad frame_bad frame_good health_good
  ;;

*)
  echo "usage: $0 <activedoor> door|crc"; exit 2 ;;
esac

exit "$fail"
