# Participants without valid credentials of this domain see nothing and
# inject nothing: no credentials at all, and an operator certified by
# another CA. (An expired certificate is refused before it can join:
# test_credentials.) Domain 102.
. "$(dirname "$0")/secure.sh"
D=102
start_secure_daemon $D "$PKI"
# Seeing: no ServerInfo reaches them.
expect_fail 7 "no trishake server" ts status --domain $D --wait 2
expect_fail 7 "no trishake server" ts status --domain $D --wait 2 --secure "$PKI_HIGH/operator"
expect_fail 7 "no trishake server" tf status --domain $D --wait 2
# Injecting: their requests never reach the daemon (no server answers).
expect_fail 7 "" ts submit --domain $D --profile paper-1 --request-id sec-intr-1 --timeout 2 --out -
expect_fail 7 "" ts submit --domain $D --secure "$PKI_HIGH/operator" --profile paper-1 \
  --request-id sec-intr-2 --timeout 2 --out -
# A raw writer that does not wait for a match: written, never delivered.
timeout 10 "$TESTBIN/rawpub" --domain $D --id sec-intr-3 --timeout 2 >/dev/null 2>&1 || true
# The daemon still serves its operator, and never saw any of them.
ts status --domain $D --secure "$PKI/operator" --wait 5 >/dev/null || fail "daemon gone"
if grep -q "sec-intr" "$WORK/daemon.log"; then fail "an intruder's request reached the daemon"; fi
echo ok
