#!/bin/sh
# Readers that stop reading (SIGSTOP) slow nobody: with a stalled monitor
# and a stalled predict submitter attached, a run's blocks still go out on
# schedule (the daemon's own publish-time-vs-schedule figures), another
# prediction completes, and a monitor joining late still gets the server
# description.
. "$(dirname "$0")/harness.sh"
# A lead of 250 ms: what this test guards against, a stalled reader blocking
# the run's writer, costs ~10 s (the lease), so the check stays sharp, while
# a sanitizer build on two busy cores does not fail it on a scheduling hiccup.
LEAD_US=250000
start_daemon 66 --lead-time 0.25

RUN="--profile paper-1 --rate 1000 --duration 3 --ramp 0.2"
# Baseline: the same run with nobody stalled.
# shellcheck disable=SC2086
ts submit --domain "$DOMAIN" --mode run $RUN --request-id base-run --out /dev/null 2>/dev/null ||
  fail "baseline run failed"
set -- $(pacing_of base-run); BASE_P99=$1; BASE_MAX=$2

# Monitor 1 and the stalled submitter run without `timeout`, so that
# SIGSTOP stops the client itself (stopping `timeout` left its child
# reading); the harness stops them at the end.
spawn "$BIN/trishake" monitor --domain "$DOMAIN" --csv --duration 40 > "$WORK/mon1.csv" 2>/dev/null
MON1=$LAST
for m in 2 3; do
  spawn timeout 60 "$BIN/trishake" monitor --domain "$DOMAIN" --csv --duration 40 \
    > "$WORK/mon$m.csv" 2>/dev/null
done
# Stop monitor 1 once it is matched (it has the server description).
n=0
until grep -q '^info,' "$WORK/mon1.csv"; do
  n=$((n + 1)); [ $n -gt 200 ] && fail "monitor 1 never got the server description"; sleep 0.05
done
kill -STOP "$MON1"
# A predict submitter that stops reading: 30 s at 10 kHz, far more than the
# socket buffers hold.
spawn "$BIN/trishake" submit --domain "$DOMAIN" --profile paper-1 --rate 10000 \
  --duration 300 --request-id stalled --out /dev/null 2>/dev/null
STALLED=$LAST
wait_for_log "stalled from" 10 || fail "the stalled submitter's request never arrived"
kill -STOP "$STALLED" || fail "the stalled submitter ended before it was stopped"

# shellcheck disable=SC2086
ts predict $RUN --out "$WORK/run.predict.csv" 2>/dev/null
t0=$(date +%s.%N)
# shellcheck disable=SC2086
ts submit --domain "$DOMAIN" --mode run $RUN --request-id live-run --out "$WORK/run.csv" \
  2>"$WORK/run.err" || fail "run with stalled readers: $(cat "$WORK/run.err")"
t1=$(date +%s.%N)
cmp "$WORK/run.csv" "$WORK/run.predict.csv" || fail "run: CSV differs from predict"
awk -v a="$t0" -v b="$t1" 'BEGIN { exit !(b - a < 3 + 1.5) }' || fail "run took $t0 .. $t1"
set -- $(pacing_of live-run); P99=$1; MAX=$2
# On time: every block published before its first sample is due, i.e. no
# later than the lead time after its publication slot. (The p99 is printed
# beside the baseline's; with sanitizers it grows from CPU load.)
awk -v m="$MAX" -v lead="$LEAD_US" 'BEGIN { exit !(m < lead) }' ||
  fail "run blocks late with stalled readers: p99 $P99 us max $MAX us (baseline p99 $BASE_P99 us)"
echo "ok run on schedule with stalled readers: p99 $P99 us, max $MAX us (baseline p99 $BASE_P99 us, max $BASE_MAX us)"

ts predict --profile paper-2 --rate 10000 --duration 2 --out "$WORK/p2.predict.csv" 2>/dev/null
ts submit --domain "$DOMAIN" --profile paper-2 --rate 10000 --duration 2 --timeout 10 \
  --out "$WORK/p2.csv" 2>"$WORK/p2.err" || fail "predict beside a stalled one: $(cat "$WORK/p2.err")"
cmp "$WORK/p2.csv" "$WORK/p2.predict.csv" || fail "predict beside a stalled one: CSV differs"
echo "ok predict beside a stalled submitter"

for m in 2 3; do
  f="$WORK/mon$m.csv"
  grep -q '^status,.*,live-run,.*,REQ_DONE,' "$f" || fail "monitor $m did not see live-run finish"
done
echo "ok live monitors kept up"

ts monitor --domain "$DOMAIN" --csv --duration 1 > "$WORK/late.csv" 2>/dev/null ||
  fail "late monitor failed"
grep -q '^info,.*,bench-1,' "$WORK/late.csv" || fail "late monitor got no server description"
grep -q '^status,.*,live-run,.*,REQ_DONE,' "$WORK/late.csv" ||
  fail "late monitor did not get the last status of live-run"
echo "ok late-joining monitor got the server description and past statuses"
kill -CONT "$MON1" "$STALLED"
