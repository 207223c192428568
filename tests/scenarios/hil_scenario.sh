#!/bin/sh
# usage: hil_scenario.sh <activedoor> <scenario.yaml> <out-dir> <domain> once|--repeat
#                        [more options of `activedoor sim --hil`, e.g. --world/--ecus]
#
# Runs the scenario with the door's ECUs as separate processes on the world's simulated clock
# (`activedoor sim --hil`, real Fast DDS, real SocketCAN on vcan0) and in lock-step, and checks:
#   * the --hil run meets every expectation (its exit status);
#   * every expectation has the same verdict in both runs (their texts may differ: a limit in
#     control cycles is one cycle wider where the run has a transport between the processes);
#   * the modes change in the same order, each within 30 ms of lock-step, and the door ends
#     within 5 mrad of lock-step. Lock-step delivers a sample at the instant it is written; on
#     the shared clock each DDS hop takes one 1 ms instant, and the longest chain (world -> hal
#     -> estimator -> state machine -> control law -> hal) has five hops: 5 ms. phi_obs comes
#     from the collision check, once per 10 ms on a fixed grid; its obstacles come hops later
#     than in lock-step (hal -> obstacle detection -> collision), so a change of phi_obs can
#     take effect one check later: 10 ms more, a motion shifted by up to 15 ms. The end of a
#     motion (-> READY) is the moment the speed stays below a threshold, which a motion shifted
#     by 15 ms reaches up to 15 ms earlier or later again: 30 ms. The door's end position is
#     held tighter: it stops where phi_obs or the target says, the same in both runs, and at
#     its speeds near the end (<= 1 rad/s) the 5 ms of the chain are at most 5 mrad.
#   * with --repeat, a second --hil run writes the same trace.csv, byte for byte.
set -eu
activedoor=$1 scenario=$2 out=$3 domain=$4 repeat=$5
shift 5

fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$out" && mkdir -p "$out"
"$activedoor" sim "$scenario" --hil --domain "$domain" --quiet --out "$out/hil" "$@" > "$out/hil.txt" 2>&1 ||
  { cat "$out/hil.txt"; fail "the --hil run does not meet its expectations"; }
cat "$out/hil.txt"
"$activedoor" sim "$scenario" --quiet --out "$out/lockstep" > "$out/lockstep.txt" 2>&1 || true

verdicts() { grep -E '^(PASS|FAIL)  ' "$1" | cut -c1-4; }
verdicts "$out/hil.txt" > "$out/hil.verdicts"
verdicts "$out/lockstep.txt" > "$out/lockstep.verdicts"
diff "$out/lockstep.verdicts" "$out/hil.verdicts" ||
  fail "the verdicts differ from lock-step (< lock-step, > --hil)"

modes() { sed -n 's/^- \([0-9.e-]*\) s: \(.*\)$/\1 \2/p' "$1/summary.md"; }
modes "$out/lockstep" > "$out/lockstep.modes"
modes "$out/hil" > "$out/hil.modes"
cut -d' ' -f2- "$out/lockstep.modes" > "$out/lockstep.sequence"
cut -d' ' -f2- "$out/hil.modes" > "$out/hil.sequence"
diff "$out/lockstep.sequence" "$out/hil.sequence" || fail "the mode sequence differs from lock-step"
awk 'NR == FNR { t[FNR] = $1; next }
     { d = $1 - t[FNR]; if (d < 0) d = -d;
       if (d > 0.030) { printf "mode change %d (%s) at %s s, lock-step %s s\n", FNR, $0, $1, t[FNR]; bad = 1 } }
     END { exit bad }' "$out/lockstep.modes" "$out/hil.modes" ||
  fail "a mode changes more than 30 ms from lock-step"

final_angle() { tail -n 1 "$1/trace.csv" | cut -d, -f2; }
awk -v a="$(final_angle "$out/lockstep")" -v b="$(final_angle "$out/hil")" 'BEGIN {
  d = a - b; if (d < 0) d = -d;
  printf "final angle: lock-step %s rad, --hil %s rad\n", a, b; exit d > 0.005 }' ||
  fail "the final angle differs from lock-step by more than 5 mrad"

if [ "$repeat" = "--repeat" ]; then
  "$activedoor" sim "$scenario" --hil --domain "$domain" --quiet --out "$out/hil-again" "$@" \
    > "$out/hil-again.txt" 2>&1 || { cat "$out/hil-again.txt"; fail "the second --hil run failed"; }
  cmp "$out/hil/trace.csv" "$out/hil-again/trace.csv" ||
    fail "two runs on the simulated clock differ"
  echo "two runs on the simulated clock: the same trace.csv"
fi
echo "agrees with lock-step"
