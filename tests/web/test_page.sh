#!/bin/sh
# The lab page in headless chromium (tests/web/page.cjs): a daemon and a
# virtual table on bench-1, trishake-web beside them, a paper-1 run
# submitted while the page watches, then the daemon SIGKILLed. The
# screenshot goes to build/web-monitor.png.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/../table/table_harness.sh"
. "$(dirname "$0")/web.sh"
: "${TSWEB_NODE_MODULES:?}" "${TSWEB_SCREENSHOT:?}"
[ -x /usr/bin/chromium ] || fail "no /usr/bin/chromium (tools/dev setup installs it)"
DOMAIN=192
TABLE=required start_daemon $DOMAIN
start_table table
start_web
TSWEB_SUBMIT="timeout 30 $BIN/trishake submit --domain $DOMAIN --mode run --profile paper-1 --duration 3 --request-id web-run-1 --out $WORK/run.csv --measured $WORK/measured.csv" \
TSWEB_DAEMON_PID=$DPID TSWEB_NODE_MODULES=$TSWEB_NODE_MODULES \
  timeout 90 node "$(dirname "$0")/page.cjs" "$WEB_URL" "$TSWEB_SCREENSHOT" ||
  fail "page.cjs: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
echo "ok screenshot in $TSWEB_SCREENSHOT"
