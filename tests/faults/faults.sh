# Helpers of the fault tests (POSIX sh, sourced after tests/dds/harness.sh).

# now: wall clock, s (with ns).
now() { date +%s.%N; }

# since T0: seconds from T0 to now, 3 decimals.
since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.3f", b - a }'; }

# below VALUE LIMIT: true when VALUE < LIMIT (decimals).
below() { awk -v v="$1" -v l="$2" 'BEGIN { exit !(v < l) }'; }

# child_of PID: the pid of the one program `timeout` (PID) runs, so that a
# test can kill the program itself (killing `timeout` leaves it running).
child_of() {
  n=0
  until c=$(cat "/proc/$1/task/$1/children" 2>/dev/null) && [ -n "$c" ]; do
    n=$((n + 1)); [ $n -gt 100 ] && fail "process $1 has no child"
    sleep 0.02
  done
  echo "$c" | tr -d ' '
}

# wait_log_time PATTERN SECONDS: waits for PATTERN in the daemon log and
# prints the time it was seen (the harness polls every 50 ms).
wait_log_time() { wait_for_log "$1" "$2" && now; }

# submit_bg ID ARGS...: `trishake submit --request-id ID ARGS` in the
# background, bounded, its stderr in $WORK/ID.err; $LAST is its `timeout`,
# $CLIENT the submit process itself (what a test kills).
submit_bg() {
  id=$1; shift
  spawn timeout 60 "$BIN/trishake" submit --domain "$DOMAIN" --request-id "$id" "$@" \
    2>"$WORK/$id.err"
  CLIENT=$(child_of "$LAST")
}

# final_status_is ID PATTERN: a late-joining monitor gets ID's newest status
# (durable) and it matches PATTERN (its CSV row from the state column on).
final_status_is() {
  ts monitor --domain "$DOMAIN" --csv --duration 1 >"$WORK/late-$1.csv" 2>/dev/null ||
    fail "late monitor failed"
  grep "^status,.*,$1," "$WORK/late-$1.csv" | tail -n 1 | grep -q -- "$2" ||
    fail "late monitor, $1: $(grep ",$1," "$WORK/late-$1.csv")"
}
