#!/bin/sh
# 50 clients on trishake-web's event stream (tests/web/streams.c) for the
# whole of a 10 kHz paper-1 run on a table. Asserts:
#   - every client got 200, then state events with no gap over GAP_MS from
#     its first to the end of its stream, no resync, its stream open for
#     the whole run and ended by the gateway stopping (SIGTERM, exit 0);
#   - the gateway's RSS bounded: from the clients connected to the run's
#     end it grows by less than RSS_SLACK_KB (else TSWEB_RSS_SLACK_KB,
#     CMake's: 40 MB sanitized; else 8192, its ring of
#     4096 events, ~1 kB each, fills in ~80 s at 50 states a second, and
#     50 clients' threads take nothing more as they go);
#   - the run DONE (no UNDERRUN in the logs), its CSV equal, byte for
#     byte, to `trishake predict` of it.
# The pacing's 10 % goal with and without clients is bench-web's figure.
# RUN_S: TRISHAKE_WEB_STREAMS_S, else TSWEB_STREAMS_S (CMake: 30 s, 10 s
# in the sanitized build), else 30.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/../table/table_harness.sh"
. "$(dirname "$0")/web.sh"
RUN_S=${TRISHAKE_WEB_STREAMS_S:-${TSWEB_STREAMS_S:-30}}
N=${TSWEB_STREAM_CLIENTS:-50}
# State events come at 50 Hz (20 ms); after a second without one the page
# says the server is silent (TSC_SERVER_SILENCE_MIN_S): a longer gap would
# be a false alarm on every page.
GAP_MS=${TSWEB_GAP_MS:-1000}
SLACK_KB=${RSS_SLACK_KB:-${TSWEB_RSS_SLACK_KB:-8192}}
# Under AddressSanitizer freed memory waits in a quarantine before reuse,
# 256 MB in all and 1 MB in each thread's own: the gateway's RSS climbed by
# 50 to 60 MB in a 10 s run with its 50 stream threads, whatever it leaked.
# A 4 MB quarantine and 64 kB a thread fill as the clients connect.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=4:thread_local_quarantine_size_kb=64"
export ASAN_OPTIONS
TABLE=required start_daemon 220
# The table: tests/dds/faketable answering each block (light, as
# test_page.sh has it), unless TSWEB_STREAMS_TABLE=virtual: trishake-table,
# whose underrun would fail the run, but which beside other work on 2 cores
# (load 11 to 60, at nice 10) underran here with a single stream client.
if [ "${TSWEB_STREAMS_TABLE:-fake}" = fake ]; then
  . "$(dirname "$0")/../dds/table.sh"
  start_answering_table table
  TABLE_LOG=$WORK/table.err
else
  start_table table
  TABLE_LOG=$WORK/table.log
fi
start_web
ts predict --profile paper-1 --rate 10000 --duration "$RUN_S" --ramp 0.2 \
  --out "$WORK/run.predict.csv" 2>/dev/null || fail "local predict of the run"

spawn timeout $((RUN_S + 90)) "$TESTBIN/web_streams" "${WEB_URL}api/stream" $N $((RUN_S + 60)) \
  "$GAP_MS" >"$WORK/streams.out" 2>"$WORK/streams.err"
STREAMS=$LAST
n=0
until grep -q '^ready' "$WORK/streams.out"; do
  n=$((n + 1)); [ $n -le 300 ] && kill -0 "$STREAMS" 2>/dev/null || break
  sleep 0.05
done
grep -q '^ready' "$WORK/streams.out" ||
  fail "the $N stream clients did not all get a state: $(cat "$WORK/streams.err" "$WORK/streams.out")"
sleep 1
rss0=$(vm_rss_kb "$WEB_PID")
(
  i=0
  while [ $i -le $((RUN_S + 20)) ] && kill -0 "$WEB_PID" 2>/dev/null; do
    vm_rss_kb "$WEB_PID"; i=$((i + 1)); sleep 1
  done
) >"$WORK/rss.log" &
PIDS="$PIDS $!"

timeout $((RUN_S + 60)) "$BIN/trishake" submit --domain "$DOMAIN" --mode run --profile paper-1 \
  --rate 10000 --duration "$RUN_S" --ramp 0.2 --request-id web-streams-run \
  --out "$WORK/run.csv" 2>"$WORK/run.err" || fail "the run: exit $?: $(cat "$WORK/run.err")"
wait_for_log "web-streams-run REQ_DONE" 5 || fail "the run not DONE in the daemon's log"
! grep -q UNDERRUN "$WORK/daemon.log" "$TABLE_LOG" || fail "an underrun: $(grep UNDERRUN "$WORK/daemon.log" "$TABLE_LOG")"
cmp "$WORK/run.predict.csv" "$WORK/run.csv" || fail "the run's CSV differs from its prediction"
echo "ok run: $(($(wc -l <"$WORK/run.csv") - 1)) samples at 10 kHz with $N stream clients, DONE, equal to its prediction"
grep "pacing web-streams-run" "$WORK/daemon.log" | sed 's/^/  /'

rss1=$(vm_rss_kb "$WEB_PID")
echo "gateway RSS: ${rss0} kB with the clients connected, ${rss1} kB at the run's end; series (kB):" $(tr '\n' ' ' <"$WORK/rss.log")
peak=$(sort -n "$WORK/rss.log" | tail -n 1)
[ $((peak - rss0)) -lt "$SLACK_KB" ] || fail "the gateway's RSS grew by $((peak - rss0)) kB (bound $SLACK_KB kB)"

kill -TERM "$WEB_PID"
wait "$WEB_PID"; rc=$?
[ $rc = 0 ] || fail "trishake-web after SIGTERM: exit $rc"
wait "$STREAMS"; rc=$?
tail -n 1 "$WORK/streams.out"
[ $rc = 0 ] || fail "web_streams: exit $rc: $(grep FAIL "$WORK/streams.out" | head -n 5) $(cat "$WORK/streams.err")"
short=$(awk -v s="$RUN_S" '/^client / { for (i = 1; i < NF; i++) if ($(i + 1) == "s," && $(i - 1) == "stream" && $i < s) n++ }
  END { print n + 0 }' "$WORK/streams.out")
[ "$short" = 0 ] || fail "$short stream clients' streams lasted less than the run ($RUN_S s)"
echo "ok $N stream clients: 200, states throughout the run (gaps under $GAP_MS ms), each stream ended by the gateway's stop"
