# Helpers of the trishake-web tests, sourced after tests/dds/harness.sh.

# start_web [trishake-web flags...]: the gateway on $DOMAIN, on a port the
# kernel picks; its URL in $WEB_URL, pid in $WEB_PID, log in $WORK/web.log.
start_web() {
  spawn "$BIN/trishake-web" --domain "$DOMAIN" --listen 127.0.0.1:0 "$@" 2>"$WORK/web.log"
  WEB_PID=$LAST
  n=0
  until grep -q '^trishake-web: serving http://' "$WORK/web.log" 2>/dev/null; do
    n=$((n + 1)); [ $n -gt 200 ] && fail "trishake-web did not start: $(cat "$WORK/web.log")"
    kill -0 "$WEB_PID" 2>/dev/null || fail "trishake-web exited: $(cat "$WORK/web.log")"
    sleep 0.05
  done
  WEB_URL=$(sed -n 's|^trishake-web: serving \(http://[^ ]*/\) .*|\1|p' "$WORK/web.log" | head -n 1)
}

# vm_rss_kb PID: the resident memory of PID (kB).
vm_rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status"; }

# stop_web: SIGTERM to the gateway, waited for (bounded: 5 s); it must exit 0.
stop_web() {
  kill -TERM "$WEB_PID"
  n=0
  while kill -0 "$WEB_PID" 2>/dev/null; do
    n=$((n + 1)); [ $n -gt 100 ] && fail "trishake-web did not stop within 5 s of SIGTERM"
    sleep 0.05
  done
  wait "$WEB_PID"; rc=$?
  [ $rc = 0 ] || fail "trishake-web after SIGTERM: exit $rc"
}

# start_page_bench DOMAIN: what a browser test needs, a daemon on DOMAIN and
# its table on bench-1. The page is tested, not the pacing: the browser runs
# at nice 10 (in a lab it is on another machine), the daemon with half a
# second of lead, and the table is the fake one (the virtual table's plant,
# ASan-built beside a browser on 2 cores, fell behind: UNDERRUN).
start_page_bench() {
  : "${TSWEB_NODE_MODULES:?}" "${TSWEB_SCREENSHOT:?}"
  [ -x /usr/bin/chromium ] || fail "no /usr/bin/chromium (tools/dev setup installs it)"
  TABLE=required start_daemon "$1" --lead-time 0.5
  start_answering_table table
}
