#!/bin/sh
# trishake-web's POST /api/abort (tests/web/check_abort.py): read-only (the
# default) it refuses (403) and the run goes on to DONE; with --allow-abort
# bad requests (type, Origin, JSON, unknown bench or request, a big body)
# get their status and change nothing, good ones abort a queued request and
# then the running run (ABORTED, their submits exit 6), the same again is
# refused (409). Then the table SIGKILLed: table_silent, the server not
# silent; and the daemon stopped (SIGSTOP): an abort gets 504.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/../dds/table.sh"
. "$(dirname "$0")/web.sh"
DOMAIN=210
CHECK="timeout 60 python3 $(dirname "$0")/check_abort.py"
TABLE=required start_daemon $DOMAIN --lead-time 0.5
start_answering_table table
TABLE_PID=$TPID

# Read-only.
start_web
grep -q 'read-only' "$WORK/web.log" || fail "no read-only in: $(cat "$WORK/web.log")"
spawn timeout 30 "$BIN/trishake" submit --domain $DOMAIN --mode run --profile paper-1 \
  --duration 5 --request-id ro-run-1 --out "$WORK/ro.csv"
RUN=$LAST
$CHECK "$WEB_URL" readonly ro-run-1 || fail "check_abort.py readonly: exit $?"
expect_exit 0 "$RUN" "ro-run-1's submit"
grep -q "ro-run-1 REQ_DONE" "$WORK/daemon.log" || fail "ro-run-1 not DONE"
echo "ok ro-run-1 DONE, untouched by the read-only gateway"
stop_web

# --allow-abort.
start_web --allow-abort
grep -q 'aborts allowed' "$WORK/web.log" || fail "no 'aborts allowed' in: $(cat "$WORK/web.log")"
spawn timeout 30 "$BIN/trishake" submit --domain $DOMAIN --mode run --profile paper-1 \
  --duration 8 --request-id ab-run-1 --out "$WORK/ab.csv"
RUN=$LAST
wait_for_log "ab-run-1 from" 10 || fail "ab-run-1 never started"
spawn timeout 30 "$BIN/trishake" submit --domain $DOMAIN --mode run --profile paper-2 \
  --duration 1 --request-id ab-q-1 --out "$WORK/q.csv"
QUEUED=$LAST
$CHECK "$WEB_URL" abort ab-run-1 ab-q-1 || fail "check_abort.py abort: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
expect_exit 6 "$RUN" "ab-run-1's submit (aborted)"
expect_exit 6 "$QUEUED" "ab-q-1's submit (aborted while queued)"
grep -q "ab-run-1 REQ_ABORTED" "$WORK/daemon.log" || fail "ab-run-1 not ABORTED in the daemon's log"
echo "ok ab-run-1 ABORTED, its submit exited 6"
$CHECK "$WEB_URL" again ab-run-1 || fail "check_abort.py again: exit $?"
$CHECK "$WEB_URL" table-silent "$TABLE_PID" || fail "check_abort.py table-silent: exit $?"
kill -STOP "$DPID"
$CHECK "$WEB_URL" stalled ab-run-1 || fail "check_abort.py stalled: exit $?"
kill -CONT "$DPID"
kill -0 "$WEB_PID" || fail "trishake-web died"
stop_web
echo "ok"
