#!/bin/sh
# submit --mode predict writes the same bytes as `trishake predict` (paper-1,
# paper-2, a multi-harmonic profile, 60 000 samples); submit --mode run --ramp R the same as
# predict --ramp R.
. "$(dirname "$0")/harness.sh"
start_daemon 61

# check NAME MODE PROFILE-FLAGS...
check() {
  name=$1; mode=$2; shift 2
  ts predict "$@" --out "$WORK/$name.predict.csv" 2>/dev/null
  p=$?
  ts submit --domain "$DOMAIN" --mode "$mode" "$@" --out "$WORK/$name.submit.csv" 2>"$WORK/$name.err"
  s=$?
  [ $s = $p ] || fail "$name: submit exit $s, predict exit $p: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.predict.csv" "$WORK/$name.submit.csv" || fail "$name: CSVs differ"
  echo "ok $name ($(wc -l < "$WORK/$name.submit.csv") lines)"
}

check paper-1 predict --profile paper-1
check paper-2 predict --profile paper-2 --rate 2000 --duration 0.5
check multi predict --x 1.5:7:30 --x 0.5:23:0:0.2 --y 2:11:90 --y 0.3:31 --theta 0.5:5 --theta 0.2:17:45 \
  --rate 5000 --duration 1 --ramp 0.1
# Long enough for the pass helpers, kept: its chunks straddle the blocks.
check long predict --profile paper-1 --rate 10000 --duration 6
check run run --profile paper-1 --rate 1000 --duration 1 --ramp 0.2
# A run's first and last rows are at rest: its ramp ends on the last sample.
awk -v rate=1000 -f "$(dirname "$0")/check_rest.awk" "$WORK/run.submit.csv" > "$WORK/run.check" ||
  fail "run: $(cat "$WORK/run.check")"
echo "ok run at rest: $(cat "$WORK/run.check")"
# A run without --ramp gets the server's default ramp (0.1 s) and says so.
ts submit --domain "$DOMAIN" --profile paper-2 --duration 0.5 --mode run --out "$WORK/dr.csv" \
  2>"$WORK/dr.err" || fail "default-ramp run: $(cat "$WORK/dr.err")"
grep -q "default ramp of 0.1 s" "$WORK/dr.err" || fail "no default-ramp note: $(cat "$WORK/dr.err")"
ts predict --profile paper-2 --duration 0.5 --ramp 0.1 --out "$WORK/dr.predict.csv" 2>/dev/null
cmp "$WORK/dr.csv" "$WORK/dr.predict.csv" || fail "default-ramp run differs from predict --ramp 0.1"
echo "ok default ramp"
# HDF5 (an .h5 --out): submit's datasets equal predict's bit for bit, and
# the file names the request it came from.
ts predict --profile paper-1 --out "$WORK/p.h5" 2>/dev/null || fail "predict to HDF5"
ts submit --domain "$DOMAIN" --profile paper-1 --request-id h5-identity --out "$WORK/s.h5" \
  2>"$WORK/h5.err" || fail "submit to HDF5: $(cat "$WORK/h5.err")"
for ds in t_s x_m y_m theta_rad rho_m rhodot_mps rhoddot_mps2 tau_N; do
  h5diff "$WORK/p.h5" "$WORK/s.h5" "/$ds" "/$ds" >"$WORK/h5diff.out" ||
    fail "HDF5 /$ds differs: $(head -5 "$WORK/h5diff.out")"
done
h5dump -a /request_id "$WORK/s.h5" | grep -q '"h5-identity"' || fail "s.h5 lacks its request_id"
h5dump -a /program "$WORK/s.h5" | grep -q '"trishake submit"' || fail "s.h5 lacks its program"
echo "ok HDF5: submit's datasets equal predict's"
