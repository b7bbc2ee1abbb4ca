#!/bin/sh
# trishake-web's JSON against trishake status --json --long field by field,
# a finished request in /api/requests as status --request says, and bad
# requests (unknown paths, methods, a 200 kB query string, malformed and
# 300 slow or half-open connections, Host names it does not answer to)
# refused while others are answered (tests/web/check_api.py).
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/web.sh"
DOMAIN=191
# A lead of 250 ms, as dds_stalled_monitor's: a gateway that held the
# daemon up (a writer of its own, a reader that blocked the run's writers)
# would cost seconds; a sanitized build on two busy cores does not come near.
LEAD_US=250000
start_daemon $DOMAIN --lead-time 0.25
start_web --allow-host bench-pc.lab
timeout 20 "$BIN/trishake" submit --domain $DOMAIN --mode predict --profile paper-1 \
  --request-id web-api-1 --out "$WORK/p.csv" >"$WORK/submit.out" 2>&1 ||
  fail "submit: exit $?: $(cat "$WORK/submit.out")"
timeout 20 "$BIN/trishake" status --domain $DOMAIN --json --long >"$WORK/status.json" ||
  fail "status --json --long: exit $?"
# A 10 kHz run on the bench while the bad requests come: its blocks still go
# out on schedule, and it arrives whole.
ts predict --profile paper-1 --rate 10000 --duration 8 --ramp 0.2 --out "$WORK/run.predict.csv" \
  2>/dev/null || fail "local predict of the run"
spawn timeout 40 "$BIN/trishake" submit --domain $DOMAIN --mode run --profile paper-1 --rate 10000 \
  --duration 8 --ramp 0.2 --request-id web-api-run --out "$WORK/run.csv"
RUN=$LAST
wait_for_log "web-api-run from" 10 || fail "the run did not arrive"
timeout 120 python3 "$(dirname "$0")/check_api.py" "$WEB_URL" "$WORK/status.json" web-api-1 \
  "$WEB_PID" || fail "check_api.py: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
kill -0 "$WEB_PID" || fail "trishake-web died"
grep -q "web-api-run REQ_DONE" "$WORK/daemon.log" &&
  echo "note: the run ended before the bad requests did"
expect_exit 0 "$RUN" "the run's submit"
cmp -s "$WORK/run.csv" "$WORK/run.predict.csv" || fail "the run's CSV differs from its prediction"
set -- $(pacing_of web-api-run); P99=$1; MAX=$2
awk -v m="$MAX" -v lead="$LEAD_US" 'BEGIN { exit !(m < lead) }' ||
  fail "the run's blocks late during the bad requests: p99 $P99 us, max $MAX us"
echo "ok a 10 kHz run during the bad requests: DONE, identical, every block on time (p99 $P99 us, max $MAX us)"
stop_web
echo "ok trishake-web stopped on SIGTERM (exit 0)"
