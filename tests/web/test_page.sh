#!/bin/sh
# The lab page in headless chromium (tests/web/page.cjs): a daemon and a
# table on bench-1 (tests/dds/faketable, answering each block with a known
# tracking error: light beside a browser), trishake-web beside them, a paper-1 run
# submitted while the page watches, then the daemon SIGKILLed. The
# screenshot goes to build/web-monitor.png.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/../dds/table.sh"
. "$(dirname "$0")/web.sh"
start_page_bench 192
start_web
TSWEB_SUBMIT="timeout 30 $BIN/trishake submit --domain $DOMAIN --mode run --profile paper-1 --duration 3 --request-id web-run-1 --out $WORK/run.csv --measured $WORK/measured.csv" \
TSWEB_DAEMON_PID=$DPID TSWEB_NODE_MODULES=$TSWEB_NODE_MODULES \
  timeout 90 nice -n 10 node "$(dirname "$0")/page.cjs" "$WEB_URL" "$TSWEB_SCREENSHOT" ||
  fail "page.cjs: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
echo "ok screenshot in $TSWEB_SCREENSHOT"
