# Captured traffic shows no plaintext profile or command data when secure.
# The same capture of a non-secure run must show the request id and the
# client name (so that the grep would catch plaintext); the secure run's
# must not. Capture on loopback, filtered to the test's own domain ports
# (7400 + 250 * domain .. + 249). Domains 105 (plain) and 106 (secure).
. "$(dirname "$0")/secure.sh"
command -v dumpcap >/dev/null || fail "dumpcap (Debian package tshark) is not installed"

# capture DOMAIN FILE: starts dumpcap on lo for that domain's ports; $CAP.
capture() {
  lo=$((7400 + 250 * $1))
  timeout 60 dumpcap -q -i lo -f "udp portrange $lo-$((lo + 249))" -w "$2" 2>"$WORK/dumpcap.err" &
  CAP=$!
  PIDS="$PIDS $CAP"
  n=0
  until grep -q "Capturing on" "$WORK/dumpcap.err"; do
    n=$((n + 1)); [ $n -le 100 ] || fail "dumpcap did not start: $(cat "$WORK/dumpcap.err")"
    sleep 0.05
  done
}
stop_capture() { sleep 0.5; kill -TERM "$CAP"; wait "$CAP" 2>/dev/null; }
# one_run DOMAIN PCAP REQUEST_ID [--secure DIR]: a daemon, a prediction, captured.
one_run() {
  d=$1 pcap=$2 id=$3; shift 3
  capture "$d" "$pcap"
  if [ $# -gt 0 ]; then start_secure_daemon "$d" "$PKI"; else start_daemon "$d"; fi
  ts submit --domain "$d" "$@" --profile paper-1 --request-id "$id" --out "$WORK/$id.csv" ||
    fail "submit on domain $d"
  stop_capture
  kill -TERM "$DPID"; wait "$DPID" 2>/dev/null
  [ "$(wc -l < "$WORK/$id.csv")" = 601 ] || fail "incomplete CSV on domain $d"
}

one_run 105 "$WORK/plain.pcap" sec-plain-req-4711
grep -aq "sec-plain-req-4711" "$WORK/plain.pcap" || fail "plain capture lacks the request id: the check is blind"
grep -aq "trishake-submit@" "$WORK/plain.pcap" || fail "plain capture lacks the client name: the check is blind"

one_run 106 "$WORK/secure.pcap" sec-secure-req-4711 --secure "$PKI/operator"
[ "$(stat -c %s "$WORK/secure.pcap")" -gt 10000 ] || fail "secure capture is (nearly) empty"
if grep -aq "sec-secure-req-4711" "$WORK/secure.pcap"; then fail "request id in plaintext"; fi
if grep -aq "trishake-submit@" "$WORK/secure.pcap"; then fail "client name in plaintext"; fi
# (Topic and partition names do appear: the handshake carries each side's
# permissions document in plain, as DDS Security specifies. No data does.)
echo ok
