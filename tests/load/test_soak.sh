#!/bin/sh
# Load and soak: for SOAK_S seconds (TRISHAKE_SOAK_S, default 180) one
# daemon serves 8 long-lived predict clients (tests/load/loadgen.c: back to
# back 0.5 s / 10 kHz predictions, every row checked against the local
# model), 32 monitors, and a run that lasts the whole time. Asserts:
#   - every prediction complete and equal to the local model (loadgen), no
#     client error;
#   - the run's CSV equal, byte for byte, to `trishake predict` of it;
#   - every monitor saw every request finish (the statuses are reliable: as
#     many REQ_DONE as requests made) and a strictly increasing state stream;
#   - the daemon's RSS bounded: after a warm-up (first third) it grows by
#     less than RSS_SLACK_KB (default 8192) plus Cyclone's leak per request
#     made meanwhile (CYCLONE_LEAK_B, below) to the end (soaks of 60 s or more);
#   - the daemon stops cleanly on SIGTERM (exit 0; under ASan its leak check
#     runs at that exit and would fail it).
# Prints the latency figures of every client, the RSS series and the totals.
. "$(dirname "$0")/../dds/harness.sh"
# TRISHAKE_STRESS_SOAK_S: a shorter soak for `tools/dev stress`.
SOAK_S=${TRISHAKE_STRESS_SOAK_S:-${TRISHAKE_SOAK_S:-180}}
SLACK_KB=${RSS_SLACK_KB:-8192}
# Debian 12's libddsc (Cyclone 0.10.2) never drops the reference a writer's
# history index takes on each new instance's key (dds_whc.c, fixed upstream
# in 5cbf5c0, Cyclone 11.0), so every request id the daemon writes on a
# reliable writer (its status; a prediction's command and force blocks)
# stays in memory until the daemon exits: measured 450-600 B a request
# (README.md, "Known limits"). The allowance is that, with some margin; a
# leak of the daemon's own of a few hundred bytes a request or more, or any
# growth with time, still fails.
CYCLONE_LEAK_B=${CYCLONE_LEAK_B:-768}
# Under AddressSanitizer freed memory waits in a quarantine of up to 256 MB
# before reuse, so the daemon's RSS climbed for the whole sanitized soak
# (seen: 308 MB after the warm-up, 351 MB at the peak) whatever it leaked.
# A 16 MB quarantine fills within the warm-up (then: 65 MB, flat), and the
# RSS check means the same there as in the plain build.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=16"
export ASAN_OPTIONS
N_PREDICT=8
N_MONITOR=32
# The status writer is renewed every 256 statuses, not the default 4096: the
# history a writer holds until its renewal (server/README.md) is bounded,
# but at 4096 it reached its high-water mark of ~20 MB within the warm-up
# or after it, as the machine's speed had it, which hid or faked growth.
start_daemon 140 --status-renew 256

RUN_S=$((SOAK_S - 5))
ts predict --profile paper-1 --rate 1000 --duration "$RUN_S" --ramp 0.5 \
  --out "$WORK/run.predict.csv" 2>/dev/null || fail "local predict of the run"

m=1
while [ $m -le $N_MONITOR ]; do
  spawn timeout $((SOAK_S + 60)) "$BIN/trishake" monitor --domain "$DOMAIN" --csv \
    --duration $((SOAK_S + 15)) >"$WORK/mon$m.csv" 2>"$WORK/mon$m.err"
  eval "MON$m=\$LAST"
  m=$((m + 1))
done
sleep 3

# The daemon's resident set every 5 s (bounded by the soak's length).
(
  i=0
  while [ $i -le $((SOAK_S / 5 + 10)) ] && kill -0 "$DPID" 2>/dev/null; do
    echo "$((i * 5)) $(awk '/^VmRSS/ { print $2 }' "/proc/$DPID/status" 2>/dev/null)" \
      "$(grep -c ' REQ_DONE' "$WORK/daemon.log")"
    i=$((i + 1)); sleep 5
  done
) >"$WORK/rss.log" &
PIDS="$PIDS $!"

spawn timeout $((SOAK_S + 60)) "$BIN/trishake" submit --domain "$DOMAIN" --mode run \
  --profile paper-1 --rate 1000 --duration "$RUN_S" --ramp 0.5 --request-id soak-run \
  --out "$WORK/run.csv" 2>"$WORK/run.err"
RUN=$LAST
sleep 1
i=1
while [ $i -le $N_PREDICT ]; do
  spawn timeout $((SOAK_S + 60)) "$TESTBIN/loadgen" "$DOMAIN" $((SOAK_S - 10)) "$i" \
    >"$WORK/load$i.out" 2>"$WORK/load$i.err"
  eval "LOAD$i=\$LAST"
  i=$((i + 1))
done

requests=0
i=1
while [ $i -le $N_PREDICT ]; do
  eval "pid=\$LOAD$i"
  wait "$pid" || fail "loadgen $i exit $?: $(cat "$WORK/load$i.err" "$WORK/load$i.out")"
  cat "$WORK/load$i.out"
  n=$(sed -n 's/.*requests \([0-9]*\),.*/\1/p' "$WORK/load$i.out")
  requests=$((requests + n))
  i=$((i + 1))
done
wait "$RUN" || fail "run exit $?: $(cat "$WORK/run.err")"
cmp "$WORK/run.predict.csv" "$WORK/run.csv" || fail "the run's CSV differs from its prediction"
echo "ok run: $(($(wc -l <"$WORK/run.csv") - 1)) samples, equal to its prediction"

want=$((requests + 1))
m=1
while [ $m -le $N_MONITOR ]; do
  eval "pid=\$MON$m"
  wait "$pid" || fail "monitor $m exit $?: $(cat "$WORK/mon$m.err")"
  f="$WORK/mon$m.csv"
  done_n=$(grep -c '^status,.*,REQ_DONE,' "$f")
  [ "$done_n" = "$want" ] || fail "monitor $m: $done_n requests seen finishing, $want made"
  awk -F, '$1 == "state" { if (n++ && $4 <= last) bad = 1; last = $4 }
           END { exit (n < 100 || bad) }' "$f" || fail "monitor $m: bench states missing or out of order"
  m=$((m + 1))
done
echo "ok $N_MONITOR monitors: each saw all $want requests finish"

echo "daemon RSS (s kB requests-done):" $(tr '\n' ';' <"$WORK/rss.log")
# The check assumes the warm-up (ASan's quarantine, Cyclone's and the
# daemon's pools filling) is over within the first third of the soak, 20 s
# at least: under ASan with a busy loop per core it was not at 10 s of a
# 20 s soak (peak at 15 s, then lower). A shorter soak (tools/dev stress's 20 s)
# cannot tell a warm-up from growth: the series is printed, not judged.
if [ "$SOAK_S" -lt 60 ]; then
  echo "note: RSS not judged: a $SOAK_S s soak is too short to tell the warm-up from growth (60 s at least)"
else
awk -v slack="$SLACK_KB" -v soak="$SOAK_S" -v leak="$CYCLONE_LEAK_B" '
  BEGIN { n = 0 }
  NF == 3 { t[n] = $1; r[n] = $2; q[n] = $3; n++ }
  END {
    if (n < 4) { print "too few RSS samples"; exit 1 }
    for (i = 0; i < n && t[i] < soak / 3; i++) ;
    warm = r[i]; last = r[n - 1]; reqs = q[n - 1] - q[i]
    allowed = slack + reqs * leak / 1024
    printf "daemon_rss_kb_start: %d\ndaemon_rss_kb_after_warmup: %d (t = %d s)\ndaemon_rss_kb_end: %d\n", r[0], warm, t[i], last
    per = reqs > 0 ? 1024 * (last - warm) / reqs : 0
    printf "daemon_rss_growth_b_per_request: %.0f (%d requests after the warm-up; allowed %d kB: %d + %d B a request)\n", per, reqs, allowed, slack, leak
    exit (last - warm > allowed)
  }' "$WORK/rss.log" || fail "the daemon's RSS grew by more than the slack and Cyclone's leak after the warm-up"
fi

kill -TERM "$DPID"
wait "$DPID"; st=$?
[ "$st" = 0 ] || fail "trishaked exit $st on SIGTERM"
if grep -q "LeakSanitizer\|AddressSanitizer\|runtime error" "$WORK/daemon.log"; then
  fail "sanitizer report in the daemon log"
fi
echo "ok soak: ${SOAK_S} s, $requests predictions + 1 run, $N_MONITOR monitors, nothing lost"
