#!/bin/sh
# systemd readiness without systemd: the daemon runs with NOTIFY_SOCKET at a
# stand-in socket (notify-listen). READY=1 comes once the bench can be found
# (status sees it at once), STOPPING=1 on SIGTERM, before it exits 0. With
# stderr being the "journal" (JOURNAL_STREAM = its device:inode) log lines
# carry a syslog priority and no timestamp; otherwise a UTC timestamp.
. "$(dirname "$0")/../dds/harness.sh"
set -e
D=92
spawn timeout 30 "$TESTBIN/notify-listen" "$WORK/notify.sock" 25 >"$WORK/notify.out"
LISTENER=$LAST
n=0
while [ ! -S "$WORK/notify.sock" ]; do
  n=$((n + 1)); [ $n -le 100 ] || fail "notify-listen did not bind"
  sleep 0.05
done
: >"$WORK/daemon.log"
JOURNAL_STREAM=$(stat -c '%d:%i' "$WORK/daemon.log") NOTIFY_SOCKET=$WORK/notify.sock \
  "$BIN/trishaked" --domain $D --bench notify-1 2>>"$WORK/daemon.log" &
DPID=$!
PIDS="$PIDS $DPID"
n=0
while ! grep -q 'READY=1' "$WORK/notify.out"; do
  n=$((n + 1)); [ $n -le 300 ] || fail "no READY=1 within 15 s: $(cat "$WORK/notify.out")"
  sleep 0.05
done
grep -q 'STATUS=serving notify-1 on domain 92' "$WORK/notify.out" || fail "no STATUS with READY"
ts status --domain $D --bench notify-1 --wait 2 >/dev/null || fail "READY=1 before the bench is visible"
echo "ok READY=1: $(head -n 1 "$WORK/notify.out")"
kill -TERM "$DPID"
expect_exit 0 "$DPID" "trishaked after SIGTERM"
expect_exit 0 "$LISTENER" "notify-listen"
grep -q 'STOPPING=1' "$WORK/notify.out" || fail "no STOPPING=1: $(cat "$WORK/notify.out")"
echo "ok STOPPING=1"
# Journal lines: "<6>info  trishaked: ...", no timestamp.
grep -q '^<6>info  trishaked: serving notify-1' "$WORK/daemon.log" || fail "journal line: $(head -n 2 "$WORK/daemon.log")"
grep -q '^[0-9]\{4\}-' "$WORK/daemon.log" && fail "timestamps in journal lines"
echo "ok journal lines: $(head -n 1 "$WORK/daemon.log")"

# Not the journal (JOURNAL_STREAM names another file, as when inherited): timestamps.
"$BIN/trishaked" --domain $D --bench notify-2 2>"$WORK/plain.log" &
P2=$!
PIDS="$PIDS $P2"
ts status --domain $D --bench notify-2 --wait 10 >/dev/null || fail "notify-2 not ready"
kill -TERM "$P2"
expect_exit 0 "$P2" "trishaked (plain) after SIGTERM"
grep -q '^[0-9]\{4\}-[0-9][0-9]-[0-9][0-9]T[0-9:.]*Z info  trishaked: serving notify-2' "$WORK/plain.log" ||
  fail "plain line: $(head -n 1 "$WORK/plain.log")"
echo "ok plain lines: $(head -n 1 "$WORK/plain.log")"
