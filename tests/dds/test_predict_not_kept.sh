#!/bin/sh
# A prediction the daemon does not keep (--cache-mb 0) is computed again,
# block by block, while it is delivered: the same bytes as `trishake
# predict`, one block (200 samples) and many (60 000 samples, blocks of 5000).
. "$(dirname "$0")/harness.sh"
start_daemon 79 --cache-mb 0 --log-level debug

for spec in "short:--profile paper-2 --duration 0.2" "long:--profile paper-1 --rate 10000 --duration 6"; do
  name=${spec%%:*}
  # shellcheck disable=SC2086
  set -- ${spec#*:}
  ts predict "$@" --out "$WORK/$name.predict.csv" 2>/dev/null || fail "$name: predict failed"
  ts submit --domain "$DOMAIN" --request-id "nk-$name" "$@" --out "$WORK/$name.csv" \
    2>"$WORK/$name.err" || fail "$name: submit failed: $(cat "$WORK/$name.err")"
  cmp "$WORK/$name.predict.csv" "$WORK/$name.csv" || fail "$name: CSV differs from predict"
  wait_for_log "predict nk-$name: .*(not kept: computed twice)" 5 ||
    fail "$name: the daemon's log does not say it computed the prediction again"
  echo "ok $name: not kept, computed again at delivery ($(wc -l < "$WORK/$name.csv") lines)"
done
