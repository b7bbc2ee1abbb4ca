#!/bin/sh
# Large samples Cyclone -> Fast DDS: a daemon with --predict-block-size
# 100000 sends a 60 s, 10 kHz prediction in blocks of 100 000 samples (one
# CommandBlock of 9.6 MB, one ForceBlock of 2.4 MB), more than the Fast DDS
# client's socket buffer holds at once; lost fragments are repaired and the
# CSV still equals `trishake predict`, for harmonics and for a 10 kHz record
# (which crosses the other way first, in one 4.8 MB request).
. "$(dirname "$0")/fast.sh"
start_daemon 91 --predict-block-size 100000 --log-level debug

ts synth --seed 12 --duration 60 --dt 0.0001 --out "$WORK/kt10k.AT2" 2>/dev/null || fail "synth 10 kHz"

# check NAME FLAGS...
check() {
  name=$1; shift
  ts predict "$@" --out "$WORK/$name.predict.csv" 2>/dev/null || fail "$name: predict exit $?"
  timeout 120 "$BIN/trishake-fastdds" submit --domain "$DOMAIN" "$@" --timeout 100 \
    --out "$WORK/$name.csv" 2>"$WORK/$name.err" || fail "$name: fastdds submit exit $?: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.csv" "$WORK/$name.predict.csv" || fail "$name: fastdds submit and predict differ"
  rows=$(($(wc -l < "$WORK/$name.csv") - 1))
  rm -f "$WORK/$name.csv" "$WORK/$name.predict.csv" # up to 189 MB each
  echo "ok $name: $rows samples identical"
}

check harmonics --x 2:15 --theta 1:7 --y 1:3:90 --rate 10000 --duration 60 --ramp 0.5
check record --record "$WORK/kt10k.AT2" --rate 10000 --scale 0.05
wait_for_log "600000 samples, 7 blocks" 5 || fail "the daemon did not send 7 blocks (1 + 6 of 100000)"
echo "ok blocks of 100000 samples"
