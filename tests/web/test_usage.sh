#!/bin/sh
# trishake-web's command line: --help and --version exit 0; a bad flag,
# value or address exits 2 with a line that names it; an address in use
# exits 1 and says so.
. "$(dirname "$0")/../dds/harness.sh"
W=$BIN/trishake-web
"$W" --help >"$WORK/help" || fail "--help: exit $?"
grep -q '^usage: trishake-web ' "$WORK/help" || fail "--help: no usage line"
grep -q -- '--listen ADDR:PORT' "$WORK/help" || fail "--help: no --listen"
grep -q -- '--allow-abort' "$WORK/help" || fail "--help: no --allow-abort"
grep -q -- '--allow-host NAME' "$WORK/help" || fail "--help: no --allow-host"
grep -q -- 'POST /api/abort' "$WORK/help" || fail "--help: no POST /api/abort"
"$W" --version | grep -q '^trishake-web [0-9]' || fail "--version"
bad() {
  want=$1; shift
  "$W" "$@" >"$WORK/out" 2>"$WORK/err"
  rc=$?
  [ $rc = 2 ] || fail "trishake-web $*: exit $rc, expected 2"
  grep -q -- "$want" "$WORK/err" || fail "trishake-web $*: no \"$want\" in: $(cat "$WORK/err")"
}
bad '--listen: nowhere' --listen nowhere
bad '--listen: 127.0.0.1:99999' --listen 127.0.0.1:99999
bad '--listen: \[::1\]8080' --listen '[::1]8080'
bad '--history: 0' --history 0
bad '--history: -5' --history -5
bad '--domain: 300' --domain 300
bad 'unknown option --frobnicate' --frobnicate
bad '--domain needs a value' --domain
bad 'unexpected argument "extra"' extra
bad '--allow-host: bench-pc:8080: needs a host name alone' --allow-host bench-pc:8080
bad '--allow-host: http://x/: needs a host name alone' --allow-host http://x/
bad '--allow-host: : needs a host name alone' --allow-host ''
set -- ; for i in $(seq 17); do set -- "$@" --allow-host "h$i"; done
bad '--allow-host: h17: at most 16 names' "$@"
"$W" --listen 999.1.2.3:8080 --domain 190 >"$WORK/out" 2>"$WORK/err"
rc=$?
[ $rc = 1 ] || fail "a numeric address that is none: exit $rc, expected 1"
grep -q 'not known\|Name or service\|numeric' "$WORK/err" || fail "bad address: $(cat "$WORK/err")"
# A port in use: the second gateway says so and exits 1.
DOMAIN=190
. "$(dirname "$0")/web.sh"
start_web
port=${WEB_URL##*:}; port=${port%/}
"$W" --domain 190 --listen "127.0.0.1:$port" >"$WORK/out" 2>"$WORK/err"
rc=$?
[ $rc = 1 ] || fail "port in use: exit $rc, expected 1"
grep -q "cannot listen on 127.0.0.1:$port" "$WORK/err" || fail "port in use: $(cat "$WORK/err")"
echo "ok usage, bad flags (2), bad address and port in use (1)"
