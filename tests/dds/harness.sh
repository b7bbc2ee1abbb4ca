# Test harness for the DDS tests (POSIX sh, sourced). Starts trishaked on
# the test's own domain over loopback, waits until it answers, runs clients
# under `timeout`, and stops every process it started when the test exits
# (pass or fail). Environment (set by CTest): TRISHAKE_BIN (build/bin),
# TRISHAKE_TESTBIN (rawpub), TRISHAKE_CYCLONE_XML (the loopback config).
set -u
: "${TRISHAKE_BIN:?}" "${TRISHAKE_CYCLONE_XML:?}"
CYCLONEDDS_URI=file://$TRISHAKE_CYCLONE_XML
export CYCLONEDDS_URI
BIN=$TRISHAKE_BIN
# The daemon may come from another build than the clients (the TSan pass
# checks the daemon's threads with plain clients beside it).
DAEMON=${TRISHAKE_DAEMON_BIN:-$BIN/trishaked}
TESTBIN=${TRISHAKE_TESTBIN:-$BIN}
WORK=$(mktemp -d "${TMPDIR:-/tmp}/trishake-dds.XXXXXX")
PIDS=""
DPID=""

cleanup() {
  set +e # best effort: a process that already exited is no error
  for p in $PIDS; do kill -CONT "$p" 2>/dev/null; kill -TERM "$p" 2>/dev/null; done
  # Bounded: give them a second, then kill what is left.
  i=0
  while [ $i -lt 10 ]; do
    alive=0
    for p in $PIDS; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1; i=$((i + 1))
  done
  # What is left is killed with its children: a client run under `timeout`
  # that ignores the forwarded SIGTERM (seen: one spinning inside Fast DDS)
  # would outlive a killed `timeout`.
  for p in $PIDS; do
    kill -KILL $(cat "/proc/$p/task/$p/children" 2>/dev/null) "$p" 2>/dev/null
  done
  wait 2>/dev/null
  [ -n "${KEEP_WORK:-}" ] || rm -rf "$WORK"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

fail() {
  echo "FAIL: $*" >&2
  if [ -f "$WORK/daemon.log" ]; then echo "--- daemon log (tail)" >&2; tail -n 25 "$WORK/daemon.log" >&2; fi
  exit 1
}

# skip WHY: this machine cannot run the test (no root, no namespaces):
# exit 77, which CTest reports as skipped (SKIP_RETURN_CODE).
skip() {
  echo "SKIP: $*" >&2
  exit 77
}

# start_daemon DOMAIN [trishaked flags...]: log in $WORK/daemon.log. The
# daemon runs open loop (--table none) unless TABLE says otherwise
# (TABLE=required start_daemon ...: runs wait for a table, e.g. faketable);
# a --table among the flags wins too.
start_daemon() {
  DOMAIN=$1; shift
  "$DAEMON" --domain "$DOMAIN" --table "${TABLE:-none}" "$@" 2>"$WORK/daemon.log" &
  DPID=$!
  PIDS="$PIDS $DPID"
  timeout 15 "$BIN/trishake" status --domain "$DOMAIN" --wait 10 >/dev/null ||
    fail "trishaked on domain $DOMAIN not ready within 10 s"
  # Found, then serving once it has made sure the bench is its own (1.5 s).
  wait_for_log "serving " 10 || fail "trishaked on domain $DOMAIN did not serve within 10 s"
}

# pacing_of ID: "p99 max" (us) from the daemon's pacing line of run ID.
pacing_of() {
  line=$(grep "pacing $1:" "$WORK/daemon.log") || fail "no pacing figures for $1"
  echo "$line" | sed 's/.*p99=\([0-9.]*\) max=\([0-9.]*\).*/\1 \2/'
}

# spawn CMD...: start in the background, remembered for cleanup; pid in $LAST.
spawn() {
  "$@" &
  LAST=$!
  PIDS="$PIDS $LAST"
}

# expect_exit WANT PID: waits (the process runs under its own timeout).
expect_exit() {
  want=$1; pid=$2; shift 2
  wait "$pid"; got=$?
  [ "$got" = "$want" ] || fail "${*:-process $pid}: exit $got, expected $want"
}

# ts ARGS...: `trishake ARGS` on the test domain, bounded.
ts() { timeout 60 "$BIN/trishake" "$@"; }

# run_and_queued LONG_S [QUEUED_PROGRAM]: run "long-run" (paper-1, LONG_S s,
# pid in PA) running and run "waiting" (paper-2, 1 s, pid in PB, submitted by
# QUEUED_PROGRAM, default trishake) queued behind it; CSVs a.csv and b.csv.
# The daemon needs a queue of 2 or more.
run_and_queued() {
  spawn timeout 30 "$BIN/trishake" submit --domain "$DOMAIN" --mode run --profile paper-1 \
    --duration "$1" --ramp 0.2 --request-id long-run --out "$WORK/a.csv" 2>"$WORK/a.err"
  PA=$LAST
  wait_for_log "long-run REQ_RUNNING" 10 || fail "long-run never ran"
  spawn timeout 30 "${2:-$BIN/trishake}" submit --domain "$DOMAIN" --mode run --profile paper-2 \
    --duration 1 --ramp 0.2 --request-id waiting --out "$WORK/b.csv" 2>"$WORK/b.err"
  PB=$LAST
  wait_for_log "waiting REQ_QUEUED" 10 || fail "waiting was not queued"
}

# wait_for_log PATTERN SECONDS: polls the daemon log (bounded).
wait_for_log() {
  n=0
  while ! grep -q "$1" "$WORK/daemon.log"; do
    n=$((n + 1)); [ $n -gt $(($2 * 20)) ] && return 1
    sleep 0.05
  done
  return 0
}
