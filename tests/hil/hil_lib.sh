# shellcheck shell=bash disable=SC2034  # its variables are the sourcing script's
# Shared by the HIL test scripts that run inside tools/vcan-sandbox (source it): a scratch
# directory $dir, background processes in pids (killed at exit), check/show for the verdicts
# ($fail is 1 once a check failed), alive, and vcan0 switched to CAN FD (the door bus is FD).

dir=$(mktemp -d) || exit 1
pids=()
cleanup() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT

fail=0
check() { # check DESCRIPTION CONDITION...
  local what=$1; shift
  if "$@"; then echo "ok: $what"; else echo "FAIL: $what"; fail=1; fi
}
show() { local f; for f in "$@"; do echo "--- $f"; cat "$dir/$f" 2>/dev/null; done; }
alive() { kill -0 "$1" 2>/dev/null; }  # alive PID: the process still runs

# CAN FD on vcan0 (an interface must be down to change its MTU).
if [ "$(cat /sys/class/net/vcan0/mtu 2>/dev/null)" != 72 ]; then
  ip link set vcan0 down && ip link set vcan0 mtu 72 && ip link set vcan0 up ||
    { echo "FAIL: cannot switch vcan0 to CAN FD (mtu 72)"; exit 1; }
fi
