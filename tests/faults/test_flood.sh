#!/bin/sh
# One client writes 500 predict requests as fast as its writer takes them
# (tests/dds/rawpub --flood) and takes their results; meanwhile another
# client's predictions keep a first-block latency within 1 s (generous: a
# loaded 2-core CI machine, not a timing test; the workers serve the
# client with the fewest predictions in service first, so it waits for
# about one flood prediction, not for the flood). Every flood request is
# answered. Prints the latencies without and during the flood.
. "$(dirname "$0")/../dds/harness.sh"
. "$(dirname "$0")/faults.sh"
MAX_MS=1000
start_daemon 123
base=$(timeout 60 "$TESTBIN/latency" --domain "$DOMAIN" --count 20 --max-ms "$MAX_MS") ||
  fail "baseline latency: $base"
spawn timeout 60 "$TESTBIN/rawpub" --domain "$DOMAIN" --flood 500 --id flood --rate 10000 \
  --duration 1 --harm x:0.001:5:0 --timeout 40 >"$WORK/flood.out" 2>&1
FLOOD=$LAST
wait_for_log "flood-0 from" 20 || fail "the flood never started"
during=$(timeout 60 "$TESTBIN/latency" --domain "$DOMAIN" --count 20 --max-ms "$MAX_MS") ||
  fail "latency during the flood: $during"
kill -0 "$FLOOD" 2>/dev/null || fail "the flood ended before the latency probe did: nothing measured"
expect_exit 0 "$FLOOD" "flood: $(cat "$WORK/flood.out")"
echo "other client, no flood: $base"
echo "other client, during the flood: $during (bound $MAX_MS ms)"
echo "ok $(cat "$WORK/flood.out")"
