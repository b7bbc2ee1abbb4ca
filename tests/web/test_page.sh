#!/bin/sh
# The lab page in headless chromium (tests/web/page.cjs): a daemon and a
# table on bench-1 (tests/dds/faketable, answering each block with a known
# tracking error: light beside a browser), trishake-web beside them, a paper-1 run
# submitted while the page watches, then the daemon SIGKILLed. The
# screenshot goes to build/web-monitor.png.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/../dds/table.sh"
. "$(dirname "$0")/web.sh"
: "${TSWEB_NODE_MODULES:?}" "${TSWEB_SCREENSHOT:?}"
[ -x /usr/bin/chromium ] || fail "no /usr/bin/chromium (tools/dev setup installs it)"
DOMAIN=192
# The page is tested, not the pacing: the browser runs at nice 10 (in a lab
# it is on another machine), the daemon with half a second of lead, and the
# table is the fake one (the virtual table's plant, ASan-built beside a
# browser on 2 cores, fell behind: UNDERRUN).
TABLE=required start_daemon $DOMAIN --lead-time 0.5
start_answering_table table
start_web
TSWEB_SUBMIT="timeout 30 $BIN/trishake submit --domain $DOMAIN --mode run --profile paper-1 --duration 3 --request-id web-run-1 --out $WORK/run.csv --measured $WORK/measured.csv" \
TSWEB_DAEMON_PID=$DPID TSWEB_NODE_MODULES=$TSWEB_NODE_MODULES \
  timeout 90 nice -n 10 node "$(dirname "$0")/page.cjs" "$WEB_URL" "$TSWEB_SCREENSHOT" ||
  fail "page.cjs: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
echo "ok screenshot in $TSWEB_SCREENSHOT"
