#!/bin/sh
# The Fast DDS client's figures beside the Cyclone client's, against the
# same daemon build with its default settings, loopback only:
#
#   clients/fastdds/bench.sh [--quick] [BUILD_DIR]      (default: build)
#
#   cyclone_first_block_latency_us_p50/_p99, cyclone_predict_samples_per_s
#       from bench-server (which starts its own daemon)
#   fastdds_first_block_latency_us_p50/_p99, fastdds_predict_samples_per_s
#       from `trishake-fastdds bench` against a daemon this script starts
#
# Both: paper-1 predictions, 1 s at 1 kHz one after the other (300 counted,
# --quick 30) for the latency, 60 s at 10 kHz (--quick 6 s) for the
# throughput; rows counted, not printed. Prints "name: VALUE UNIT" lines.
set -u
here=$(cd "$(dirname "$0")" && pwd)
quick=""
[ "${1:-}" = "--quick" ] && { quick=1; shift; }
bin=$(cd "${1:-$here/../../build}" && pwd)/bin
for p in trishaked trishake trishake-fastdds bench-server; do
  [ -x "$bin/$p" ] || { echo "bench.sh: no $bin/$p (build first)" >&2; exit 1; }
done
CYCLONEDDS_URI=file://$here/../../server/etc/cyclonedds-loopback.xml
FASTRTPS_DEFAULT_PROFILES_FILE=$here/etc/fastdds-loopback.xml
export CYCLONEDDS_URI FASTRTPS_DEFAULT_PROFILES_FILE

if [ -n "$quick" ]; then
  requests=30; duration=6; server_flags=--quick
else
  requests=300; duration=60; server_flags=
fi

# Cyclone: bench-server's own figures for the C client.
# shellcheck disable=SC2086
"$bin/bench-server" $server_flags > "${TMPDIR:-/tmp}/bench-server.$$" 2>&1 ||
  { cat "${TMPDIR:-/tmp}/bench-server.$$" >&2; rm -f "${TMPDIR:-/tmp}/bench-server.$$"; exit 1; }
grep -E '^(first_block_latency_us_p50|first_block_latency_us_p99|predict_samples_per_s):' \
  "${TMPDIR:-/tmp}/bench-server.$$" | sed 's/^/cyclone_/'
rm -f "${TMPDIR:-/tmp}/bench-server.$$"

# Fast DDS: a daemon of our own on a domain nobody serves.
domain=$((200 + $$ % 30))
while [ $domain -lt 232 ] && "$bin/trishake" status --domain $domain --wait 0 >/dev/null 2>&1; do
  domain=$((domain + 1))
done
log=${TMPDIR:-/tmp}/bench-fastdds-daemon.$$
"$bin/trishaked" --domain $domain 2>"$log" &
daemon=$!
trap 'kill -TERM $daemon 2>/dev/null; wait $daemon 2>/dev/null; rm -f "$log"' EXIT
trap 'exit 1' INT TERM
timeout 15 "$bin/trishake" status --domain $domain --wait 10 >/dev/null ||
  { echo "bench.sh: trishaked on domain $domain not ready" >&2; cat "$log" >&2; exit 1; }
timeout $((duration + requests + 120)) "$bin/trishake-fastdds" bench --domain $domain \
  --requests $requests --throughput-duration $duration
