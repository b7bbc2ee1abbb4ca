#!/bin/sh
# A Fast DDS submitter and a Cyclone submitter at once, predictions and runs:
# each gets exactly its own results (CSV = local prediction, byte for byte).
# Then rejections addressed to the Fast DDS client: exit 5 with the daemon's
# reason and message, the same words the Cyclone client prints, no output.
. "$(dirname "$0")/fast.sh"
start_daemon 83

set -- \
  "fa|tf|predict|--profile paper-1 --rate 10000 --duration 2" \
  "cb|ts|predict|--profile paper-2 --rate 5000 --duration 2 --ramp 0.3" \
  "fc|tf|run|--x 1:13:10 --y 1.5:7 --theta 0.4:9:20 --rate 1000 --duration 1 --ramp 0.2" \
  "cd|ts|predict|--x 1:13:10 --y 1.5:7 --theta 0.4:9:20 --rate 10000 --duration 1"
for job in "$@"; do
  name=${job%%|*}; rest=${job#*|}; client=${rest%%|*}; rest=${rest#*|}
  mode=${rest%%|*}; flags=${rest#*|}
  [ "$client" = tf ] && prog=trishake-fastdds || prog=trishake
  # shellcheck disable=SC2086
  ts predict $flags --out "$WORK/$name.predict.csv" 2>/dev/null
  # shellcheck disable=SC2086
  spawn timeout 60 "$BIN/$prog" submit --domain "$DOMAIN" --mode "$mode" $flags \
    --request-id "conc-$name" --out "$WORK/$name.csv" 2>"$WORK/$name.err"
  eval "PID_$name=\$LAST"
done
for name in fa cb fc cd; do
  eval "pid=\$PID_$name"
  wait "$pid" || fail "submitter $name exit $?: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.predict.csv" "$WORK/$name.csv" || fail "submitter $name: CSV differs"
  echo "ok submitter $name ($(wc -l < "$WORK/$name.csv") lines)"
done

# reject NAME REASON MODE PROFILE-FLAGS...: the Fast DDS client exits 5 with
# REASON, writes nothing, and says what the Cyclone client says.
reject() {
  name=$1; reason=$2; mode=$3; shift 3
  tf submit --domain "$DOMAIN" --mode "$mode" "$@" --request-id "f-$name" --out "$WORK/$name.csv" \
    2>"$WORK/$name.err"
  st=$?
  [ $st = 5 ] || fail "$name: exit $st, expected 5: $(cat "$WORK/$name.err")"
  grep -q "REJECTED ($reason): " "$WORK/$name.err" || fail "$name: no $reason in: $(cat "$WORK/$name.err")"
  [ ! -e "$WORK/$name.csv" ] || fail "$name: an output file was written"
  ts submit --domain "$DOMAIN" --mode "$mode" "$@" --request-id "c-$name" --out "$WORK/$name.c.csv" \
    2>"$WORK/$name.c.err"
  [ $? = 5 ] || fail "$name: the Cyclone client was not rejected: $(cat "$WORK/$name.c.err")"
  # The same words after "<program> submit: <request id> ".
  f=$(sed 's/^trishake-fastdds submit: f-[a-z-]* //' "$WORK/$name.err")
  c=$(sed 's/^trishake submit: c-[a-z-]* //' "$WORK/$name.c.err")
  [ "$f" = "$c" ] || fail "$name: Fast DDS client says '$f', Cyclone client '$c'"
  echo "ok $name: $(cat "$WORK/$name.err")"
}
reject force LIMIT_FORCE run --x 2:60 --duration 0.5 --ramp 0.1
grep -q "tau[123] reaches" "$WORK/force.err" || fail "force: message does not name tau"
reject rate RATE_RANGE predict --profile paper-1 --rate 30000
reject workspace OUT_OF_WORKSPACE predict --x 100:1 --duration 1 --ramp 0.2

# A request id the Cyclone client used: the daemon answers on the same
# status instance; the Fast DDS client knows the answer is its own by
# client_name.
tf submit --domain "$DOMAIN" --profile paper-1 --request-id conc-cb --out "$WORK/dup.csv" \
  2>"$WORK/dup.err"
st=$?
[ $st = 5 ] && grep -q "REJECTED (DUPLICATE_ID)" "$WORK/dup.err" ||
  fail "duplicate id: exit $st: $(cat "$WORK/dup.err")"
echo "ok duplicate id: $(cat "$WORK/dup.err")"
kill -0 "$DPID" 2>/dev/null || fail "the daemon died"
