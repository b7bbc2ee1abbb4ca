# Sourced by the Fast DDS tests: the DDS tests' harness (tests/dds/harness.sh:
# a trishaked on the test's own domain, `ts` for the Cyclone client, spawn,
# fail, cleanup of every process at exit), plus `tf` for trishake-fastdds
# with the shipped loopback profile. Environment (set by CTest): as the
# harness, and TRISHAKE_FASTDDS_XML (clients/fastdds/etc/fastdds-loopback.xml).
: "${TRISHAKE_FASTDDS_XML:?}"

# Each test in a network namespace of its own when the host allows it
# (root, or unprivileged namespaces): only its own loopback, so that two
# runs of this suite at once (two build trees, CI beside a developer) cannot
# meet on a domain id. Seen without it: a second run's daemon on the same
# domain answered "DUPLICATE_ID". Elsewhere the tests share the host's lo.
if [ -z "${TSF_NETNS:-}" ] && command -v unshare >/dev/null 2>&1 &&
  unshare -n true 2>/dev/null; then
  TSF_NETNS=1 exec unshare -n sh -c 'ip link set lo up && exec sh "$0"' "$0"
fi
. "$(dirname "$0")/../dds/harness.sh"
FASTRTPS_DEFAULT_PROFILES_FILE=$TRISHAKE_FASTDDS_XML
export FASTRTPS_DEFAULT_PROFILES_FILE
# Under AddressSanitizer (tools/dev test): libfastrtps 2.9.1 itself deletes a
# StatisticsReaderImpl through a pointer of another size
# (new-delete-type-mismatch, from DataReaderImpl::~DataReaderImpl during
# delete_contained_entities). Not ours: that one check is off for these
# tests, every other option kept.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}new_delete_type_mismatch=0"
export ASAN_OPTIONS

# tf ARGS...: `trishake-fastdds ARGS`, bounded.
tf() { timeout 60 "$BIN/trishake-fastdds" "$@"; }

# wait_for_file PATTERN FILE SECONDS: polls FILE for a line (bounded).
wait_for_file() {
  n=0
  while ! grep -q "$1" "$2" 2>/dev/null; do
    n=$((n + 1)); [ $n -gt $(($3 * 20)) ] && return 1
    sleep 0.05
  done
  return 0
}
