#!/bin/bash
# Kill and restart of the control ECU, each a separate process, in real time over Fast DDS.
#   control_ecu_restart.sh <activedoor> <source dir> <out dir> <domain>
# The world (an idle door) and the hal share the in-process CAN bus in one process; the control
# stack (deployment/door_control_ecu.yaml) runs as another. The test SIGKILLs the control ECU and
# checks that the hal notices the lost command source (fault 13 on component_health, actuator
# state FAULT), then starts it again and checks the defined recovery: the new state machine's
# fresh SAFE_STATE clears the hal's command-path latch, it resets to READY, and the hal passes
# commands again. Every wait is for a state, with a bound far beyond a loaded host's delays.
# The door runs at the HIL rig's 100 Hz with its freshness limits (deployment/hil): at 1 kHz a
# host with a busy loop on each core starves the 1.5 ms sensor-frame limit, and the hal then
# faults before anything is killed. Whether an automatic motion then completes depends on the
# host keeping the control deadlines in real time, so it is left to the scenario tests on the
# shared simulated clock.
set -u
activedoor=$1 src=$2 out=$3 domain=$4
rm -rf "$out" && mkdir -p "$out"
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; wait 2>/dev/null; }
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  # Where a process that stopped answering stands: the threads of the live ECUs.
  if command -v gdb >/dev/null; then
    for p in "${pids[@]}"; do
      kill -0 "$p" 2>/dev/null && gdb -p "$p" -batch -ex "thread apply all bt" >"$out/stacks-$p.log" 2>&1
    done
  fi
  for log in "$out"/*.log; do echo "== $log"; tail -20 "$log"; done
  exit 1
}

cat >"$out/world.yaml" <<YAML
ecu: live_door_world
door: front_left
binding: fastdds
domain: $domain
qos_profiles: $src/deployment/hil/qos_profiles.yaml
same_host_transport: udp
components:
  - name: world
    type: sim.scenario
    parameters:
      can_interface: inproc:door_bus
      scenario: $src/tests/integration/data/idle_door.yaml
      run_dir: $out/run
      step: 0.01
  - name: hal
    type: hal.door_hal
    parameters:
      can_interface: inproc:door_bus
      control_period: 10000
      sensor_timeout: 18
      command_timeout: 50
      slow_frame_timeout_cycles: 25
YAML

start_control() {
  "$activedoor" launch "$src/deployment/hil/door_control_ecu.yaml" --domain "$domain" \
    --duration 330 >"$out/control-$1.log" 2>&1 &
  control=$!
  pids+=("$control")
}

# <count> samples of <topic> as text, or what came within 20 s: echo waits for its count without
# an end, and a topic whose writer is gone (a killed ECU's, still in discovery) sends nothing.
sample() {
  timeout 20 "$activedoor" topic echo "$1" --count "${2:-1}" --wait 5 --domain "$domain" 2>/dev/null
}
# The hal's newest component_health sample among the next twelve (every component reports).
hal_health() { sample component_health 12 | awk '/^---/{if (hal) last=block; block=""; hal=0; next}
  {block=block $0 "\n"} /component_name: "hal"/{hal=1} END{if (hal) last=block; printf "%s", last}'; }
# Polls <command> until its output matches <pattern>, for at most <seconds>.
wait_for() {
  local what=$1 seconds=$2 pattern=$3
  shift 3
  local until=$((SECONDS + seconds)) text=""
  while ((SECONDS < until)); do
    text=$("$@")
    if grep -qE "$pattern" <<<"$text"; then return 0; fi
    sleep 1
  done
  echo "last output: $text"
  fail "$what: no match for '$pattern' within $seconds s"
}

"$activedoor" launch "$out/world.yaml" --duration 330 >"$out/world.log" 2>&1 &
pids+=("$!")
start_control first
wait_for "the first start" 180 "^state: MODE_READY" sample door_mode
# The hal passes the control ECU's commands: a working drive state and a gate that let the
# newest command through (a command path without commands shows GATE_BLOCKED_STALE_INPUT).
passing() {
  sample actuator_status | awk '/^state: ACTUATOR_STATE_(STANDBY|ACTIVE)$/{s=1}
    /^gate_decision: GATE_PASSED$/{g=1} END{if (s && g) print "passing"}'
}
wait_for "hal passes commands" 60 "passing" passing

kill -9 "$control"
wait_for "hal notices the kill" 60 "code: 13" hal_health
wait_for "drive de-energised" 30 "^state: ACTUATOR_STATE_FAULT" sample actuator_status
kill -0 "${pids[0]}" 2>/dev/null || fail "the world process stopped after the kill"

start_control second
wait_for "the restart" 180 "^state: MODE_READY" sample door_mode
source_back() { hal_health | awk '/component_name/{seen=1} /code: 13$/{lost=1} END{if (seen && !lost) print "source back"}'; }
wait_for "hal clears the lost command source" 60 "source back" source_back
wait_for "hal passes commands again" 120 "passing" passing
echo "PASS: the kill was noticed and the restart recovered"
