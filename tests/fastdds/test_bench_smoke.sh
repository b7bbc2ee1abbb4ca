#!/bin/sh
# `trishake-fastdds bench` on a short count: more than ten requests from one
# participant (Fast DDS's default writer limit is ten instances; each
# request is one), and the "name: VALUE UNIT" lines bench.sh prints.
. "$(dirname "$0")/fast.sh"
start_daemon 89
tf bench --domain "$DOMAIN" --requests 20 --throughput-duration 1 > "$WORK/bench.out" \
  2>"$WORK/bench.err" || fail "bench: exit $?: $(cat "$WORK/bench.err")"
for name in fastdds_first_block_latency_us_p50 fastdds_first_block_latency_us_p99; do
  grep -Eq "^$name: [0-9.]+ us$" "$WORK/bench.out" || fail "no $name line: $(cat "$WORK/bench.out")"
done
grep -Eq '^fastdds_predict_samples_per_s: [0-9]+ samples/s \(10000 samples in [0-9.]+ s\)$' \
  "$WORK/bench.out" || fail "no throughput line: $(cat "$WORK/bench.out")"
n=$(grep -c "from trishake-fastdds-bench@" "$WORK/daemon.log")
[ "$n" = 26 ] || fail "the daemon got $n requests, expected 5 + 20 + 1"
echo "ok bench: $(tr '\n' ';' < "$WORK/bench.out")"
