#!/usr/bin/env bash
# `activedoor can` and the hal against can-utils as independent peers on vcan0 (run inside
# tools/vcan-sandbox; vcan0 is switched to CAN FD, MTU 72, because the door bus is FD).
#
#   can_utils_hil_test.sh <activedoor> send   can send -> candump sees id 0x100 with the very
#                                             bytes send reported, and can dump decodes them as
#                                             E2E ok; bad names and values exit 2 naming which
#   can_utils_hil_test.sh <activedoor> crc    cansend 120##... with a bad CRC -> can dump reports
#                                             a CRC error
#   can_utils_hil_test.sh <activedoor> hal    activedoor launch hal_vcan0.yaml: Drive1_Command
#                                             sent cyclically (its rate is printed, not judged),
#                                             E2E ok, counter in sequence, zero torque;
#                                             a bad-CRC DoorSensor_Fast leaves it at zero torque
#                                             and component_health names the DoorSensor_Fast fault
set -uo pipefail

activedoor=${1:?usage: $0 <activedoor> send|crc|hal}
mode=${2:?usage: $0 <activedoor> send|crc|hal}
here=$(cd "$(dirname "$0")" && pwd)
for t in cansend candump timeout; do
  command -v "$t" >/dev/null || { echo "FAIL: $t not found: run tools/install-deps (can-utils)"; exit 1; }
done

# shellcheck source-path=SCRIPTDIR source=hil_lib.sh
. "$here/hil_lib.sh"

# repeat_until_done CMD...: run CMD every 0.2 s until every listener in $listeners exited
# (a listener may not be bound yet when the first frame goes), at most 100 times.
repeat_until_done() {
  local i p running
  for i in $(seq 100); do
    "$@" >>"$dir/sent" 2>&1 || return 1
    sleep 0.2
    running=0
    for p in $listeners; do alive "$p" && running=1; done
    [ "$running" = 0 ] && return 0
  done
  return 1
}

case $mode in
send)
  # Usage errors come before any socket: one line naming the culprit, exit 2.
  expect_usage() { # expect_usage TEXT ARGS...: exit 2 and TEXT in the error
    local text=$1; shift
    "$activedoor" can send "$@" >"$dir/out" 2>"$dir/err"
    local rc=$?
    check "can send $* -> exit 2 naming '$text' (rc $rc: $(head -1 "$dir/err"))" \
      bash -c '[ "$1" = 2 ] && grep -q -- "$2" "$3"' _ "$rc" "$text" "$dir/err"
  }
  expect_usage "no message 'Drive9_Command'" Drive9_Command.Enable=1
  expect_usage "has no signal 'Torque'" Drive1_Command.Torque=1
  expect_usage "TorqueSetpoint=200 is outside \[-150, 150\] Nm" Drive1_Command.TorqueSetpoint=200
  expect_usage "Mode=1 does not select TorqueSetpoint" Drive1_Command.Mode=1 Drive1_Command.TorqueSetpoint=1
  expect_usage "'abc' is not a number" Drive1_Command.Enable=abc

  candump -L -n 1 vcan0,100:7FF >"$dir/candump" 2>&1 &
  cd_pid=$!; pids+=("$cd_pid")
  "$activedoor" can dump --count 1 --timeout 60 >"$dir/dump" 2>&1 &
  dump_pid=$!; pids+=("$dump_pid")
  listeners="$cd_pid $dump_pid"
  sleep 1
  repeat_until_done "$activedoor" can send Drive1_Command.TorqueSetpoint=1.5 Drive1_Command.Enable=1
  check "can send exits 0 until candump and can dump have a frame" [ $? = 0 ]
  wait "$dump_pid"; dump_rc=$?
  # "sent 0x100 Drive1_Command [8] 46 10 03 96 00 00 00 00 (FD) on vcan0"
  sent_hex=$(awk 'NR == 1 {for (i = 5; i <= 12; i++) printf "%s", $i}' "$dir/sent")
  # candump -L, FD: "(1797136664.449686) vcan0 100##54610039600000000" (## then a flags nibble)
  seen=$(awk 'NF == 3 && $1 ~ /^\(/ {print $3}' "$dir/candump")
  check "candump saw id 100 as an FD frame (got '$seen')" [ "${seen%%##*}" = 100 ]
  check "candump saw the bytes can send reported ($sent_hex, got '${seen#*##?}')" \
    [ "${seen#*##?}" = "${sent_hex:-none}" ]
  check "can dump --count 1 exits 0 (rc $dump_rc)" [ "$dump_rc" = 0 ]
  check "can dump decodes it: Drive1_Command Enable=1 Mode=3 (Torque) TorqueSetpoint=1.5 Nm" \
    grep -q '^0x100 Drive1_Command .*Enable=1 .*Mode=3 (Torque) TorqueSetpoint=1.5 Nm' "$dir/dump"
  check "can dump reports E2E ok" grep -q 'E2E ok (counter 0)$' "$dir/dump"
  [ "$fail" = 0 ] || show sent candump dump
  ;;

crc)
  "$activedoor" can dump --count 1 --timeout 60 >"$dir/dump" 2>&1 &
  dump_pid=$!; pids+=("$dump_pid")
  listeners=$dump_pid
  sleep 1
  # A 12-byte FD frame with CRC 0x0000; the right Profile 5 CRC-16 for these bytes and data
  # ID 3361 is 0xF27D.
  repeat_until_done cansend vcan0 120##10000112233445566778899AA
  check "cansend until can dump has a frame" [ $? = 0 ]
  wait "$dump_pid"; dump_rc=$?
  check "can dump --count 1 exits 0 (rc $dump_rc)" [ "$dump_rc" = 0 ]
  check "can dump names the frame DoorSensor_Fast" grep -q '^0x120 DoorSensor_Fast' "$dir/dump"
  check "can dump reports a CRC error" grep -q 'E2E CRC error (0x0000, want 0xF27D)' "$dir/dump"
  [ "$fail" = 0 ] || show sent dump
  ;;

hal)
  "$activedoor" launch "$here/hal_vcan0.yaml" --domain 81 --duration 900 >"$dir/launch" 2>&1 &
  hal_pid=$!; pids+=("$hal_pid")
  # Up to 60 s for the hal to start (UML: one CPU), then 2000 frames: ~2 s of bus at 1 kHz.
  timeout 60 candump -t a -n 1 vcan0,100:7FF >/dev/null 2>&1
  check "the hal sends Drive1_Command (0x100) within 60 s" [ $? = 0 ]
  timeout 60 candump -t a -n 2000 vcan0,100:7FF >"$dir/rate" 2>&1
  # candump -t a: " (1797136664.449686)  vcan0  100  [08]  ..."
  rate=$(awk '{t = substr($1, 2, length($1) - 2) + 0; if (NR == 1) first = t; last = t; n++}
              END {if (n > 1 && last > first) printf "%.0f", (n - 1) / (last - first); else print 0}' \
         "$dir/rate")
  frames=$(wc -l <"$dir/rate")
  # The rate is the host's business (a loaded host or User-Mode Linux slows the cycle down);
  # tools/run-hil-rig reports rates. The behaviour: the hal keeps sending, cyclically.
  echo "Drive1_Command: $frames frames, $rate Hz on this host"
  check "the hal keeps sending Drive1_Command (2000 frames within 60 s)" test "$frames" -ge 2000

  # A DoorSensor_Fast with a bad CRC; the hal must keep commanding zero torque, brake engaged.
  cansend vcan0 120##10000112233445566778899AA
  cansend vcan0 120##10000112233445566778899AA
  "$activedoor" can dump --count 300 --timeout 60 >"$dir/dump" 2>&1
  check "can dump of the bus exits 0" [ $? = 0 ]
  commands=$(grep -c '^0x100 Drive1_Command' "$dir/dump")
  check "can dump saw Drive1_Command frames ($commands of 300)" [ "$commands" -ge 250 ]
  bad=$(grep '^0x100 Drive1_Command' "$dir/dump" |
        grep -Ecv 'Enable=0 BrakeRelease=0 FaultReset=0 (Mode=0 \(Off\)|Mode=3 \(Torque\) TorqueSetpoint=0 Nm)  E2E ')
  check "every Drive1_Command is zero torque with the brake engaged ($bad are not)" [ "$bad" = 0 ]
  wrong=$(grep '^0x100 Drive1_Command' "$dir/dump" | grep -cv 'E2E ok')
  check "every Drive1_Command is E2E ok, counter in sequence ($wrong are not)" [ "$wrong" = 0 ]

  "$activedoor" topic echo component_health --count 3 --wait 30 --domain 81 >"$dir/health" 2>&1
  check "topic echo component_health exits 0" [ $? = 0 ]
  check "component_health reports the DoorSensor_Fast fault" grep -q 'DoorSensor_Fast (0x120)' "$dir/health"
  check "the hal logged the DoorSensor_Fast fault" grep -q 'fault 1: DoorSensor_Fast' "$dir/launch"
  check "the hal is still running" alive "$hal_pid"
  [ "$fail" = 0 ] || { show launch health; head -5 "$dir/dump"; }
  ;;

*)
  echo "usage: $0 <activedoor> send|crc|hal"; exit 2 ;;
esac

exit "$fail"
