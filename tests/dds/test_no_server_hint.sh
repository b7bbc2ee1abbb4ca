#!/bin/sh
# "No server for bench" says what to check: the domain, the benches that are
# there, the client's CYCLONEDDS_URI. A daemon serves table-A; clients ask
# for bench-1 (submit, abort, status) and exit 7 naming table-A; with no
# daemon at all the list is "none". The hint also says how far discovery
# got: the daemon's participant found and its ServerInfo writer matched,
# or nothing at all.
. "$(dirname "$0")/harness.sh"
start_daemon 69 --bench table-A
for c in "submit --profile paper-1 --timeout 1 --out $WORK/x.csv" "abort --timeout 1" "status --bench bench-1 --wait 1"; do
  # shellcheck disable=SC2086
  ts $c --domain "$DOMAIN" >"$WORK/out" 2>"$WORK/err"
  st=$?
  [ $st = 7 ] || fail "$c: exit $st, expected 7: $(cat "$WORK/err")"
  grep -q "no trishake server for bench \"\{0,1\}bench-1\"\{0,1\} .*on domain 69 (benches seen there: table-A); DDS discovered [1-9][0-9]* other participants\{0,1\} there and matched 1 ServerInfo writer; CYCLONEDDS_URI is file://$TRISHAKE_CYCLONE_XML;" "$WORK/err" ||
    fail "$c: $(cat "$WORK/err")"
  echo "ok $c: $(grep -o 'on domain.*table-A)' "$WORK/err")"
done
ts status --domain 70 --wait 1 >"$WORK/out" 2>"$WORK/err"
st=$?
[ $st = 7 ] && grep -q "on domain 70 (benches seen there: none); DDS discovered 0 other participants there and matched 0 ServerInfo writers;" "$WORK/err" ||
  fail "empty domain: exit $st: $(cat "$WORK/err")"
echo "ok an empty domain: $(cat "$WORK/err")"
