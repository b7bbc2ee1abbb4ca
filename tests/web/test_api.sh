#!/bin/sh
# trishake-web's JSON against trishake status --json --long field by field,
# a finished request in /api/requests as status --request says, and bad
# requests (unknown paths, methods, a 200 kB query string, malformed and
# 300 slow or half-open connections) refused while others are answered
# (tests/web/check_api.py).
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/web.sh"
DOMAIN=191
start_daemon $DOMAIN
start_web
timeout 20 "$BIN/trishake" submit --domain $DOMAIN --mode predict --profile paper-1 \
  --request-id web-api-1 --out "$WORK/p.csv" >"$WORK/submit.out" 2>&1 ||
  fail "submit: exit $?: $(cat "$WORK/submit.out")"
timeout 20 "$BIN/trishake" status --domain $DOMAIN --json --long >"$WORK/status.json" ||
  fail "status --json --long: exit $?"
timeout 120 python3 "$(dirname "$0")/check_api.py" "$WEB_URL" "$WORK/status.json" web-api-1 \
  "$WEB_PID" || fail "check_api.py: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
kill -0 "$WEB_PID" || fail "trishake-web died"
stop_web
echo "ok trishake-web stopped on SIGTERM (exit 0)"
