#!/bin/sh
# A live client is never taken for lost while the daemon runs its largest
# pass on every core and a CPU hog per core runs beside it (issue 11): N
# runs (20; TRISHAKE_LIVE_RUNS), one after the other, each while
# predictions of the largest size this daemon accepts (--max-duration 60 s
# at --max-rate 20 kHz: 1.2 M samples, pass_threads one per core) are
# validated and sent back to back; every run ends REQ_DONE (exit 0) and the
# daemon never says a client was lost. What keeps it so: the passes at nice
# +5 beside the receive and lease threads, and the client-lost grace
# (server/README.md, "Faults").
. "$(dirname "$0")/../dds/harness.sh"
N=${TRISHAKE_LIVE_RUNS:-20}
CORES=$(getconf _NPROCESSORS_ONLN)

start_daemon 121 --max-duration 60 --max-rate 20000 --log-level info
for _ in $(seq "$CORES"); do
  spawn sh -c 'while :; do :; done'
done
# The largest predictions, back to back, for as long as the runs go on
# (bounded: 200 of them, or the test's own end).
spawn sh -c 'i=0; while [ $i -lt 200 ]; do
    timeout 120 "$0/trishake" submit --domain 121 --request-id "big-$i" --mode predict \
      --profile paper-2 --rate 20000 --duration 60 --out /dev/null 2>/dev/null
    i=$((i + 1)); done' "$BIN"
wait_for_log "big-0 from" 20 || fail "the first large prediction never arrived"

# What it assumes: the large predictions go on while the runs do, two of
# them at least. Under ASan with a busy loop per core one took longer than
# the 20 runs: then the runs go on (at most 3 N) until the second arrives.
big_so_far() { grep -c "big-[0-9]* from" "$WORK/daemon.log"; }
i=0
while [ $i -lt "$N" ] || { [ "$(big_so_far)" -lt 2 ] && [ $i -lt $((3 * N)) ]; }; do
  # Each run starts while a large pass is under way (or its delivery).
  timeout 60 "$BIN/trishake" submit --domain "$DOMAIN" --mode run --profile paper-1 --rate 1000 \
    --duration 1 --ramp 0.2 --request-id "live-$i" --out /dev/null 2>"$WORK/live-$i.err" ||
    fail "run live-$i: exit $?: $(cat "$WORK/live-$i.err")"
  i=$((i + 1))
done
if grep -q "CLIENT_LOST\|: client .* lost at" "$WORK/daemon.log"; then
  fail "a live client was taken for lost: $(grep -m 3 "CLIENT_LOST\|: client .* lost at" "$WORK/daemon.log")"
fi
big=$(big_so_far)
[ "$big" -ge 2 ] || fail "only $big large predictions ran beside $i runs"
echo "ok $i runs done under $CORES hogs and $big predictions of 1.2 M samples; no client taken for lost"
