#!/bin/sh
# --realtime on puts the daemon's run thread, and it alone, at SCHED_FIFO 40
# (the policy and priority read back from /proc), and a run goes through it
# whole; without the privilege the daemon says so and runs on at an
# ordinary priority; off (the default) no thread of the daemon is real-time.
. "$(dirname "$0")/harness.sh"

# rt_threads PID: "policy:priority" of each of PID's real-time threads
# (stat fields 41 and 40; the name, field 2, holds no space here).
rt_threads() {
  for t in /proc/"$1"/task/*; do
    awk '$41 != 0 { print $41 ":" $40 }' "$t/stat" 2>/dev/null
  done
}

start_daemon 204 --realtime off
[ -z "$(rt_threads "$DPID")" ] || fail "--realtime off: real-time threads: $(rt_threads "$DPID")"
kill -TERM "$DPID"; wait "$DPID"
echo "ok --realtime off: no real-time thread"

: >"$WORK/daemon.log"
start_daemon 204 --realtime on
if grep -q 'no real-time priority for the run thread' "$WORK/daemon.log"; then
  skip "not allowed to take SCHED_FIFO here: $(grep 'no real-time' "$WORK/daemon.log")"
fi
wait_for_log "run thread at SCHED_FIFO 40" 5 || fail "no line for the run thread's priority"
rt=$(rt_threads "$DPID")
[ "$rt" = "1:40" ] || fail "--realtime on: real-time threads \"$rt\", expected one, 1:40 (SCHED_FIFO 40)"
ts predict --profile paper-1 --rate 10000 --duration 2 --ramp 0.2 --out "$WORK/run.predict.csv" \
  2>/dev/null || fail "local predict"
ts submit --domain "$DOMAIN" --mode run --profile paper-1 --rate 10000 --duration 2 --ramp 0.2 \
  --request-id rt-run --out "$WORK/run.csv" 2>"$WORK/run.err" || fail "the run: $(cat "$WORK/run.err")"
cmp -s "$WORK/run.csv" "$WORK/run.predict.csv" || fail "the run's CSV differs from its prediction"
echo "ok --realtime on: the run thread alone at SCHED_FIFO 40 ($rt); a 10 kHz run DONE, identical;" \
  "$(grep -o 'pacing rt-run:.*' "$WORK/daemon.log")"
kill -TERM "$DPID"; wait "$DPID"

# Without CAP_SYS_NICE (and RLIMIT_RTPRIO 0): refused, said, and served.
: >"$WORK/daemon.log"
DAEMON_REAL=$DAEMON
DAEMON="setpriv --bounding-set -sys_nice --inh-caps -sys_nice -- prlimit --rtprio=0 $DAEMON_REAL"
# shellcheck disable=SC2086
$DAEMON --domain 204 --table none --realtime on 2>"$WORK/daemon.log" &
DPID=$!
PIDS="$PIDS $DPID"
wait_for_log "serving " 15 || fail "the unprivileged daemon did not serve"
grep -q 'no real-time priority for the run thread (Operation not permitted)' "$WORK/daemon.log" ||
  fail "no warning of the refused priority"
[ -z "$(rt_threads "$DPID")" ] || fail "unprivileged: real-time threads: $(rt_threads "$DPID")"
ts submit --domain 204 --mode run --profile paper-1 --rate 1000 --duration 0.5 --request-id rt-low \
  --out "$WORK/low.csv" 2>"$WORK/low.err" || fail "the unprivileged run: $(cat "$WORK/low.err")"
echo "ok unprivileged: $(grep -o 'no real-time priority.*(Operation not permitted)' "$WORK/daemon.log"); the run DONE"
