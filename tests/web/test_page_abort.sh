#!/bin/sh
# The abort button in headless chromium (tests/web/page_abort.cjs): absent
# on a read-only gateway while a run goes on; on an --allow-abort one a
# dismissed confirmation aborts nothing, an accepted one aborts the run;
# then the table SIGKILLed: the card says the table is silent.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/../dds/table.sh"
. "$(dirname "$0")/web.sh"
# The aborted run is long: a browser on a loaded host is slow to click.
start_page_bench 211
page() { # MODE REQUEST_ID DURATION_S
  TSWEB_REQUEST=$2 TSWEB_TABLE_PID=$TPID TSWEB_NODE_MODULES=$TSWEB_NODE_MODULES \
  TSWEB_SUBMIT="timeout 60 $BIN/trishake submit --domain $DOMAIN --mode run --profile paper-1 --duration $3 --request-id $2 --out $WORK/$2.csv" \
    timeout 90 nice -n 10 node "$(dirname "$0")/page_abort.cjs" "$WEB_URL" "$1" ||
    fail "page_abort.cjs $1: exit $?; gateway log: $(tail -n 20 "$WORK/web.log")"
}
start_web
page readonly pa-ro-1 3
stop_web
start_web --allow-abort
page abort pa-run-1 40
grep -q "pa-run-1 REQ_ABORTED" "$WORK/daemon.log" || fail "pa-run-1 not ABORTED in the daemon's log"
echo "ok"
