#!/bin/sh
# trishake-fastdds submit writes the same bytes as `trishake predict`, in
# predict and in run mode, for paper-1, paper-2 and a multi-harmonic profile
# with a ramp: the Fast DDS client reassembles the Cyclone daemon's blocks
# exactly (every double bit for bit, t = k / rate in double).
. "$(dirname "$0")/fast.sh"
start_daemon 81

MULTI="--x 1.5:7:30 --x 0.5:23:0:0.2 --y 2:11:90 --y 0.3:31 --theta 0.5:5 --theta 0.2:17:45"

# check NAME MODE PROFILE-FLAGS...
check() {
  name=$1; mode=$2; shift 2
  ts predict "$@" --out "$WORK/$name.predict.csv" 2>/dev/null
  p=$?
  tf submit --domain "$DOMAIN" --mode "$mode" "$@" --out "$WORK/$name.csv" 2>"$WORK/$name.err"
  s=$?
  [ $s = $p ] || fail "$name: fastdds submit exit $s, predict exit $p: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.predict.csv" "$WORK/$name.csv" || fail "$name: CSVs differ"
  echo "ok $name ($(wc -l < "$WORK/$name.csv") lines)"
}

check predict-paper-1 predict --profile paper-1
check predict-paper-2 predict --profile paper-2 --rate 2000 --duration 0.5
# shellcheck disable=SC2086
check predict-multi predict $MULTI --rate 5000 --duration 1 --ramp 0.1
check run-paper-1 run --profile paper-1 --rate 1000 --duration 1 --ramp 0.2
check run-paper-2 run --profile paper-2 --rate 1000 --duration 1 --ramp 0.1
# shellcheck disable=SC2086
check run-multi run $MULTI --rate 1000 --duration 1 --ramp 0.2

# A run without --ramp gets the server's default ramp (0.1 s), and the
# Fast DDS client says so as the C client does.
tf submit --domain "$DOMAIN" --profile paper-2 --duration 0.5 --mode run --out "$WORK/dr.csv" \
  2>"$WORK/dr.err" || fail "default-ramp run: $(cat "$WORK/dr.err")"
grep -q "default ramp of 0.1 s" "$WORK/dr.err" || fail "no default-ramp note: $(cat "$WORK/dr.err")"
ts predict --profile paper-2 --duration 0.5 --ramp 0.1 --out "$WORK/dr.predict.csv" 2>/dev/null
cmp "$WORK/dr.csv" "$WORK/dr.predict.csv" || fail "default-ramp run differs from predict --ramp 0.1"
echo "ok default ramp"

# A predict that breaks a limit is written in full, exit 3, as predict.
check limit predict --x 2:60 --duration 0.5 --ramp 0.1
grep -q "tau1 reaches" "$WORK/limit.err" || fail "limit: violations not reported: $(cat "$WORK/limit.err")"
echo "ok limit: $(cat "$WORK/limit.err")"
