#!/bin/sh
# A Fast DDS submitter is SIGKILLed mid-run. Its writers offer the Cyclone
# clients' lease (0.8 s; MANUAL_BY_PARTICIPANT, asserted every 50 ms by a
# thread of its own), so the daemon notices within ~1.1 s (0.8 s lease +
# 0.25 s grace + up to 50 ms) and, by the default policy, ramps the
# run down to rest: REQ_FAILED / REASON_CLIENT_LOST. A Fast DDS submitter
# that lives is never taken for lost (the other tests' runs complete).
# Prints the time from the kill to the daemon's "client ... lost".
. "$(dirname "$0")/fast.sh"
# TRISHAKE_DEATH_BOUND_S: `tools/dev stress` asks for the 1.5 s a lab expects, under load.
BOUND_S=${TRISHAKE_DEATH_BOUND_S:-3} # 0.8 s lease + 0.25 s grace + 50 ms + a loaded CI machine's slack
start_daemon 95 --log-level debug
spawn timeout 60 "$BIN/trishake-fastdds" submit --domain "$DOMAIN" --request-id lost-fast \
  --mode run --profile paper-1 --rate 1000 --duration 6 --ramp 0.2 --out /dev/null \
  2>"$WORK/lost-fast.err"
P=$LAST
wait_for_log "lost-fast REQ_RUNNING" 10 || fail "lost-fast never ran"
sleep 1.5 # longer than the lease: a live client is not lost
grep -q "lost-fast: client .* lost" "$WORK/daemon.log" && fail "a live Fast DDS client was taken for lost"
# timeout's one child: the client itself (killing `timeout` would leave it).
C=$(cat "/proc/$P/task/$P/children" | tr -d ' ')
[ -n "$C" ] || fail "no client process under $P"
t_kill=$(date +%s.%N)
kill -KILL "$C"
wait_for_log "lost-fast: client .* lost at" 10 || fail "the lost Fast DDS client was not noticed"
t_seen=$(date +%s.%N)
dt=$(awk -v a="$t_kill" -v b="$t_seen" 'BEGIN { printf "%.3f", b - a }')
echo "Fast DDS client lost noticed $dt s after the SIGKILL (bound $BOUND_S s)"
awk -v t="$dt" -v b="$BOUND_S" 'BEGIN { exit !(t < b) }' || fail "noticed after $dt s"
wait_for_log "lost-fast REQ_FAILED REASON_CLIENT_LOST" 5 || fail "lost-fast: no final status"
grep "lost-fast REQ_FAILED" "$WORK/daemon.log" | grep -q "client trishake-fastdds-submit@.* lost .*ramped down to rest" ||
  fail "lost-fast: $(grep 'lost-fast REQ_FAILED' "$WORK/daemon.log")"
echo "ok Fast DDS client lost: $(grep 'lost-fast REQ_FAILED' "$WORK/daemon.log" | sed 's/.*REQ_FAILED //')"
