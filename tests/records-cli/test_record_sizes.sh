#!/bin/sh
# Records of realistic size cross the wire in one ProfileRequest, in both
# modes: 60 s at 200 Hz (12 001 samples) and 60 s at the 10 kHz control rate
# itself (600 001 samples, ~4.8 MB in one sample). What comes back equals
# `trishake predict --record` on the same record, byte for byte.
: "${RCLI_DDS_HARNESS:?}"
. "$RCLI_DDS_HARNESS"
start_daemon 73

ts synth --seed 11 --duration 60 --dt 0.005 --out "$WORK/kt200.AT2" 2>/dev/null || fail "synth 200 Hz"
ts synth --seed 12 --duration 60 --dt 0.0001 --out "$WORK/kt10k.AT2" 2>/dev/null || fail "synth 10 kHz"

# same NAME MODE RECORD FLAGS...: submit and predict agree.
same() {
  name=$1; mode=$2; rec=$3; shift 3
  ts predict --record "$rec" "$@" --out "$WORK/$name.predict.csv" 2>"$WORK/$name.perr" ||
    fail "$name: predict: $(cat "$WORK/$name.perr")"
  timeout 120 "$BIN/trishake" submit --domain "$DOMAIN" --mode "$mode" --record "$rec" "$@" \
    --timeout 100 --out "$WORK/$name.csv" 2>"$WORK/$name.err" ||
    fail "$name: submit: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.csv" "$WORK/$name.predict.csv" || fail "$name: submit and predict differ"
  echo "ok $name: $(($(wc -l < "$WORK/$name.csv") - 1)) samples identical"
}

# predict mode: the whole minute at 10 kHz
same predict-200hz predict "$WORK/kt200.AT2" --rate 10000 --scale 0.05
same predict-10khz predict "$WORK/kt10k.AT2" --rate 10000 --scale 0.05
# run mode: the whole record crosses, the bench plays its first 2 s
same run-200hz run "$WORK/kt200.AT2" --rate 1000 --duration 2 --ramp 0.2 --scale 0.05
same run-10khz run "$WORK/kt10k.AT2" --rate 1000 --duration 2 --ramp 0.2 --scale 0.05
