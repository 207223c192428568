#!/usr/bin/env bash
# The main job, for now: two ECU processes of the front-left door talk over Fast DDS, and the
# `activedoor topic` tools show their topics live. Run from the repository after building.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${ACTIVEDOOR_BIN:-build/default/tools/activedoor/activedoor}
[ -x "$bin" ] || { echo "demo: $bin not found; build first (see README)" >&2; exit 1; }
export ACTIVEDOOR_DOMAIN=${ACTIVEDOOR_DOMAIN:-42}
seconds=${DEMO_SECONDS:-12}

pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT

"$bin" launch deployment/demo_sensor_ecu.yaml --duration "$seconds" & pids+=($!)
"$bin" launch deployment/demo_control_ecu.yaml --duration "$seconds" & pids+=($!)
sleep 3

step() { printf '\n\033[1m$ activedoor %s\033[0m\n' "$*"; "$bin" "$@"; }
step topic list
step topic info door_estimate
step topic hz sensor_frame --count 2
step topic echo door_estimate --count 1
step topic echo door_mode --count 1
step topic echo component_health --count 2
wait
printf '\nlock-step, the same components on a simulated clock:\n'
"$bin" launch deployment/demo_lockstep.yaml
