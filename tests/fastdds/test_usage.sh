#!/bin/sh
# The command line of trishake-fastdds without a daemon: help, usage errors
# (exit 2, one line naming the option), and a domain nobody serves (exit 7
# within the time asked for).
. "$(dirname "$0")/fast.sh"
F="$BIN/trishake-fastdds"

for c in submit monitor status abort bench; do
  timeout 10 "$F" "$c" --help > "$WORK/help.out" || fail "$c --help: exit $?"
  grep -q "^usage: trishake-fastdds $c" "$WORK/help.out" || fail "$c --help: $(head -n 1 "$WORK/help.out")"
done
timeout 10 "$F" help submit | grep -q "^usage: trishake-fastdds submit" || fail "help submit"
echo "ok help"

# usage WANT-TEXT ARGS...: exit 2 and one line on stderr with WANT-TEXT.
usage() {
  want=$1; shift
  timeout 10 "$F" "$@" > "$WORK/u.out" 2> "$WORK/u.err"
  st=$?
  [ $st = 2 ] || fail "$*: exit $st, expected 2: $(cat "$WORK/u.err")"
  [ "$(wc -l < "$WORK/u.err")" = 1 ] && grep -q -- "$want" "$WORK/u.err" ||
    fail "$*: stderr '$(cat "$WORK/u.err")', expected '$want'"
  [ ! -s "$WORK/u.out" ] || fail "$*: wrote to stdout"
}
usage "unknown command 'frobnicate'" frobnicate
usage "no motion" submit --domain 88
usage "FREQ_HZ: not a number" submit --x 1:abc
usage "--mode: must be predict or run" submit --profile paper-1 --mode fly
usage "--domain: must be an integer in \[0, 232\]" submit --profile paper-1 --domain 300
usage "--timeout: must be a number of seconds" submit --profile paper-1 --timeout -1
usage "unknown option '--nope'" monitor --nope
usage "option '--wait' needs an argument" status --wait
usage "--request: must be 1 to 127 bytes" abort --request ""
usage "unexpected argument 'x'" status x
echo "ok usage errors"

# Nobody serves domain 88.
timeout 10 "$F" status --domain 88 --wait 1 > /dev/null 2> "$WORK/s.err"
st=$?
[ $st = 7 ] && grep -q "no trishake server on domain 88" "$WORK/s.err" || fail "status: exit $st: $(cat "$WORK/s.err")"
timeout 10 "$F" submit --domain 88 --profile paper-1 --timeout 1 --out "$WORK/none.csv" 2> "$WORK/n.err"
st=$?
[ $st = 7 ] && grep -q 'no server for bench "bench-1" answered within 1 s' "$WORK/n.err" ||
  fail "submit: exit $st: $(cat "$WORK/n.err")"
[ ! -e "$WORK/none.csv" ] || fail "submit without a server left an output file"
timeout 10 "$F" abort --domain 88 --timeout 1 2> "$WORK/a.err"
[ $? = 7 ] || fail "abort without a server: $(cat "$WORK/a.err")"
echo "ok no server: exit 7"
