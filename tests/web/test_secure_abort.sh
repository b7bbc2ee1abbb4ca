#!/bin/sh
# trishake-web --allow-abort under DDS Security (the test PKI of the
# sec_make_pki fixture, tests/security): with the monitor's identity, whose
# permissions grant no Control writer, it exits 1 at start naming the
# permission; read-only with that identity it serves; with the operator's
# it serves with aborts allowed and aborts a running run. Domain 212.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/web.sh"
: "${TRISHAKE_PKI:?}"
PKI=$TRISHAKE_PKI
DOMAIN=212
"$DAEMON" --domain $DOMAIN --table none --secure "$PKI/daemon" 2>"$WORK/daemon.log" &
DPID=$!
PIDS="$PIDS $DPID"
timeout 15 "$BIN/trishake" status --domain $DOMAIN --secure "$PKI/operator" --wait 10 >/dev/null ||
  fail "secure trishaked on domain $DOMAIN not ready within 10 s"

timeout 30 "$BIN/trishake-web" --domain $DOMAIN --listen 127.0.0.1:0 --secure "$PKI/monitor" \
  --allow-abort >"$WORK/mon.out" 2>"$WORK/mon.err"
rc=$?
[ $rc = 1 ] || fail "--allow-abort as the monitor: exit $rc, expected 1: $(cat "$WORK/mon.err")"
grep -q 'allow-abort: bench "bench-1": .*Not Allowed By Security.*may not publish trishake_Control' \
  "$WORK/mon.err" || fail "--allow-abort as the monitor: no message naming the permission: $(cat "$WORK/mon.err")"
grep -q 'serving' "$WORK/mon.err" && fail "--allow-abort as the monitor served: $(cat "$WORK/mon.err")"
echo "ok --allow-abort as the monitor: exit 1: $(cat "$WORK/mon.err")"

# The same identity, read-only: it serves.
start_web --secure "$PKI/monitor"
grep -q 'read-only' "$WORK/web.log" || fail "the monitor's gateway: $(cat "$WORK/web.log")"
stop_web
echo "ok the monitor's identity, read-only: served"

# The operator's: aborts allowed, and one aborts a run.
start_web --secure "$PKI/operator" --allow-abort
grep -q 'aborts allowed' "$WORK/web.log" || fail "the operator's gateway: $(cat "$WORK/web.log")"
spawn timeout 30 "$BIN/trishake" submit --domain $DOMAIN --secure "$PKI/operator" --mode run \
  --profile paper-1 --duration 8 --request-id sec-web-1 --out "$WORK/run.csv"
RUN=$LAST
timeout 60 python3 "$(dirname "$0")/check_abort.py" "$WEB_URL" abort-only sec-web-1 ||
  fail "check_abort.py abort-only: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
expect_exit 6 "$RUN" "sec-web-1's submit (aborted)"
echo "ok the operator's gateway aborted sec-web-1; its submit exited 6"
stop_web
