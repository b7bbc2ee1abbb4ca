#!/bin/sh
# Four submitters (three predictions and a run) and three monitors at once:
# every request's CSV equals its local prediction byte for byte (so every
# block arrived, in order, and none was mixed with another request's), and
# every monitor saw the bench state stream and every request finish.
. "$(dirname "$0")/harness.sh"
start_daemon 64

for m in 1 2 3; do
  spawn timeout 30 "$BIN/trishake" monitor --domain "$DOMAIN" --csv --duration 6 \
    > "$WORK/mon$m.csv" 2>"$WORK/mon$m.err"
  eval "MON$m=\$LAST"
done
sleep 0.5

set -- \
  "a|predict|--profile paper-1 --rate 10000 --duration 2" \
  "b|predict|--profile paper-2 --rate 5000 --duration 2 --ramp 0.3" \
  "c|predict|--x 1:13:10 --y 1.5:7 --theta 0.4:9:20 --rate 10000 --duration 1" \
  "d|run|--profile paper-1 --rate 1000 --duration 1 --ramp 0.2"
for job in "$@"; do
  name=${job%%|*}; rest=${job#*|}; mode=${rest%%|*}; flags=${rest#*|}
  # shellcheck disable=SC2086
  ts predict $flags --out "$WORK/$name.predict.csv" 2>/dev/null
  # shellcheck disable=SC2086
  spawn timeout 60 "$BIN/trishake" submit --domain "$DOMAIN" --mode "$mode" $flags \
    --request-id "conc-$name" --out "$WORK/$name.csv" 2>"$WORK/$name.err"
  eval "PID_$name=\$LAST"
done
for name in a b c d; do
  eval "pid=\$PID_$name"
  wait "$pid" || fail "submitter $name exit $?: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.predict.csv" "$WORK/$name.csv" || fail "submitter $name: CSV differs"
  echo "ok submitter $name ($(wc -l < "$WORK/$name.csv") lines)"
done
for m in 1 2 3; do
  eval "pid=\$MON$m"
  wait "$pid" || fail "monitor $m exit $?: $(cat "$WORK/mon$m.err")"
  f="$WORK/mon$m.csv"
  for name in a b c d; do
    grep -q "^status,.*,conc-$name,.*,REQ_DONE," "$f" || fail "monitor $m: no REQ_DONE of conc-$name"
  done
  # BenchState seq strictly increasing, and the run was seen running.
  awk -F, '$1 == "state" { if (n++ && $4 <= last) bad = 1; last = $4 }
           END { exit (n < 100 || bad) }' "$f" || fail "monitor $m: bench states missing or out of order"
  grep -q "^state,.*,BENCH_RUNNING,conc-d," "$f" || fail "monitor $m: never saw conc-d running"
  echo "ok monitor $m ($(grep -c '^state' "$f") states)"
done
