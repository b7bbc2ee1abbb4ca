# A secure Fast DDS client against the secure Cyclone daemon, in both
# handshake orders. Which side starts follows from the participants' GUIDs
# (the lower starts), and those derive from the certificates' subjects:
# trishake-make-pki gives the daemon the lowest, so it starts and the
# handshake completes; with --daemon-guid high the Fast DDS client starts,
# Cyclone 0.10.2 cannot parse Fast DDS 2.9.1's request, and the client must
# fail within its timeout saying why. Domains 103 and 104.
. "$(dirname "$0")/secure.sh"

# Daemon first in the order: an operator's prediction, a monitor, an abort.
D=103
start_secure_daemon $D "$PKI"
# A Fast DDS monitor follows the bench throughout (checked at the end).
spawn timeout 30 "$BIN/trishake-fastdds" monitor --domain $D --secure "$PKI/monitor" --duration 8 \
  >"$WORK/fmon.out"
FMON=$LAST
operator_predicts tf
# --wait 30: a new secure participant's handshakes with the daemon (and
# the monitor already running) are public-key work on a shared CPU: they
# took more than 5 s once under ASan beside another test, and more than 10 s
# once in the plain build at load 40 (load_soak's neighbours). A bound, not
# a figure: the test is that they complete.
tf status --domain $D --secure "$PKI/monitor" --wait 30 | grep -q "^bench-1 " ||
  fail "Fast DDS monitor does not see the bench"
tf abort --domain $D --secure "$PKI/operator" --timeout 5 >/dev/null ||
  fail "Fast DDS operator abort (nothing to abort) failed"
# The monitor's writers are refused by its own permissions.
expect_fail 1 "" tf submit --domain $D --secure "$PKI/monitor" --profile paper-1 --timeout 3 \
  --out -
expect_exit 0 "$FMON" "the Fast DDS monitor"
grep -q "^[0-9:.]* bench-1 served by" "$WORK/fmon.out" || fail "Fast DDS monitor did not follow the bench"
grep -q "^[0-9:.]* bench-1 .* predict #[0-9]* DONE 600/600" "$WORK/fmon.out" ||
  fail "Fast DDS monitor did not see the operator's prediction"
# Under the daemon's secure log line: its GUID starts with 0x80 (subject
# hash byte 0x00), below every client's.
grep -q "participant GUID prefix 80" "$WORK/daemon.log" || fail "daemon GUID not logged/low"

# The other order: the Fast DDS client starts the handshake, which Cyclone
# fails ("Begin handshake reply failed"), so no daemon answers.
kill -TERM "$DPID"; wait "$DPID" 2>/dev/null
D=104
start_secure_daemon $D "$PKI_HIGH" # a Cyclone operator still gets in
t0=$(date +%s)
# --timeout 8: the client must have discovered the daemon and sent its
# handshake request before it gives up. With 4 s, on a CI machine running
# the suite two tests at a time, it gave up first once, and the daemon
# logged no handshake at all. 20 s leaves room for a loaded machine under ASan.
expect_fail 7 "GUID is [0-9a-f]+, the daemon logs its own" \
  tf submit --domain $D --secure "$PKI_HIGH/operator" --profile paper-1 --timeout 8 --out -
[ $(($(date +%s) - t0)) -le 20 ] || fail "the failing order took more than 20 s to fail"
wait_for_log "Begin handshake reply failed" 5 ||
  fail "expected Cyclone's handshake failure in the daemon log"
echo ok
