#!/bin/sh
# trishaked --check-config FILE: a good config (with its robot file and a
# flag) is ok, exit 0; an unknown key, a bad robot file, a missing file and
# a bad flag, a bad table policy or wait, and a state dir the daemon could
# not use (missing parent, a file, /proc) are each refused with exit 2 and
# a message naming the file and key. Nothing touches DDS (no participant is
# created), so it returns at once.
set -eu
: "${TRISHAKE_BIN:?}" "${TRISHAKE_SOURCE:?}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/trishake-check.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# check WANT_STATUS PATTERN ARGS...: runs --check-config, bounded.
check() {
  want=$1; pattern=$2; shift 2
  set +e
  timeout 10 "$TRISHAKE_BIN/trishaked" "$@" >"$WORK/out" 2>"$WORK/err"
  got=$?
  set -e
  [ "$got" = "$want" ] || fail "trishaked $*: exit $got, expected $want: $(cat "$WORK/err")"
  cat "$WORK/out" "$WORK/err" | grep -q -- "$pattern" ||
    fail "trishaked $*: no \"$pattern\" in: $(cat "$WORK/out" "$WORK/err")"
  echo "ok: trishaked $* -> $got"
}

ROBOT=$TRISHAKE_SOURCE/io/robots/paper-3prr.json
printf '{"bench_id": "table-A", "block_size": 100, "robot_file": "%s",\n "limits": {"force_peak_N": 200}}\n' \
  "$ROBOT" >"$WORK/good.json"
check 0 "^trishaked: configuration $WORK/good.json is ok\$" --check-config "$WORK/good.json"
check 0 "is ok" --check-config "$WORK/good.json" --bench table-B --domain 7
# The shipped default config is good too (its robot file is the installed
# one: point it at the source tree's copy).
sed "s|\"robot_file\": *\"[^\"]*\"|\"robot_file\": \"$ROBOT\"|" \
  "$TRISHAKE_SOURCE/server/etc/trishaked.json.in" >"$WORK/default.json"
check 0 "is ok" --check-config "$WORK/default.json"

printf '{"block_size": 100, "blok_size": 3}\n' >"$WORK/badkey.json"
check 2 "$WORK/badkey.json: blok_size: unknown key" --check-config "$WORK/badkey.json"
printf '{"limits": {"force_peak": 3}}\n' >"$WORK/badlimit.json"
check 2 "$WORK/badlimit.json: limits.*force_peak" --check-config "$WORK/badlimit.json"
printf '{"block_size": 0}\n' >"$WORK/range.json"
check 2 "block_size" --check-config "$WORK/range.json"
# An empty bench id is refused from the file as from the flag (found by
# fuzz_config: the file's strings had no lower length bound).
printf '{"bench_id": ""}\n' >"$WORK/empty-bench.json"
check 2 "$WORK/empty-bench.json: bench_id: must be at least 1 byte" --check-config "$WORK/empty-bench.json"
check 2 "\-\-bench: must be 1 to 127 bytes" --check-config "$WORK/good.json" --bench ''
# The table policy and its wait (issue 13): named values, a range.
printf '{"table": "none", "table_wait_s": 2.5}\n' >"$WORK/table-none.json"
check 0 "is ok" --check-config "$WORK/table-none.json"
printf '{"table": "maybe"}\n' >"$WORK/table-bad.json"
check 2 "$WORK/table-bad.json: table: must be required or none" --check-config "$WORK/table-bad.json"
printf '{"table_wait_s": 0}\n' >"$WORK/table-wait.json"
check 2 "$WORK/table-wait.json: table_wait_s: must be in \[0.1, 600\]" --check-config "$WORK/table-wait.json"
check 2 "\-\-table: must be required or none" --check-config "$WORK/good.json" --table off
# The run thread's real-time priority: on or off.
printf '{"realtime": "on"}\n' >"$WORK/rt-on.json"
check 0 "is ok" --check-config "$WORK/rt-on.json"
printf '{"realtime": true}\n' >"$WORK/rt-bool.json"
check 2 "$WORK/rt-bool.json: realtime: " --check-config "$WORK/rt-bool.json"
check 2 "\-\-realtime: must be on or off" --check-config "$WORK/good.json" --realtime yes

# A robot file "{}" is the paper robot's, field for field: said, every one
# named (the first and the last here), so that it cannot pass for a robot of
# its own; one that gives some names only the rest.
echo '{}' >"$WORK/robot-empty.json"
printf '{"robot_file": "%s"}\n' "$WORK/robot-empty.json" >"$WORK/cfg-robot-empty.json"
check 0 "^trishaked: $WORK/robot-empty.json: fields not given, the paper robot's taken: base_side_m, .*, limits.cond_h_max\$" \
  --check-config "$WORK/cfg-robot-empty.json"
check 0 "is ok" --check-config "$WORK/cfg-robot-empty.json"
printf '{"robot_file": "%s"}\n' "$ROBOT" >"$WORK/cfg-robot-full.json"
check 0 "is ok" --check-config "$WORK/cfg-robot-full.json"
grep -q "fields not given" "$WORK/out" && fail "a full robot file said to take defaults: $(cat "$WORK/out")"

# A robot file with an unknown key, one with an impossible geometry.
sed 's/"link_mass_kg"/"link_mas_kg"/' "$ROBOT" >"$WORK/robot-key.json"
printf '{"robot_file": "%s"}\n' "$WORK/robot-key.json" >"$WORK/cfg-robot-key.json"
check 2 "$WORK/robot-key.json: link_mas_kg" --check-config "$WORK/cfg-robot-key.json"
sed 's/"link_length_m": [0-9.]*/"link_length_m": 0.01/' "$ROBOT" >"$WORK/robot-geom.json"
printf '{"robot_file": "%s"}\n' "$WORK/robot-geom.json" >"$WORK/cfg-robot-geom.json"
check 2 "robot" --check-config "$WORK/cfg-robot-geom.json"
printf '{"robot_file": "%s/none.json"}\n' "$WORK" >"$WORK/cfg-robot-missing.json"
check 2 "$WORK/none.json" --check-config "$WORK/cfg-robot-missing.json"

# The fault settings (server/README.md, "Faults"): a choice and a path.
mkdir "$WORK/state"
printf '{"client_lost_policy": "continue", "state_dir": "%s/state/table-A"}\n' "$WORK" \
  >"$WORK/faults.json"
check 0 "is ok" --check-config "$WORK/faults.json"
[ ! -e "$WORK/state/table-A" ] || fail "--check-config left the state dir it tried behind"
# A state dir the daemon could not use is refused, as the daemon would be.
check 2 "state_dir /proc/nope: cannot create it" --check-config "$WORK/good.json" \
  --state-dir /proc/nope
: >"$WORK/a-file"
check 2 "state_dir $WORK/a-file: not a directory" --check-config "$WORK/good.json" \
  --state-dir "$WORK/a-file"
check 2 "state_dir $WORK/none/st: cannot create it" --check-config "$WORK/good.json" \
  --state-dir "$WORK/none/st"
check 2 "state_dir /proc/self: cannot write in it" --check-config "$WORK/good.json" \
  --state-dir /proc/self
[ -z "$(ls -A "$WORK/state")" ] || fail "--check-config left files in $WORK/state"
check 0 "is ok" --check-config "$WORK/good.json" --client-lost-policy abort --state-dir "$WORK/st"
printf '{"client_lost_policy": "ignore"}\n' >"$WORK/policy.json"
check 2 "$WORK/policy.json: client_lost_policy: must be abort or continue, got \"ignore\"" \
  --check-config "$WORK/policy.json"
printf '{"client_lost_policy": 1}\n' >"$WORK/policy-type.json"
check 2 "$WORK/policy-type.json: client_lost_policy" --check-config "$WORK/policy-type.json"
check 2 "\-\-client-lost-policy: must be abort or continue" --check-config "$WORK/good.json" \
  --client-lost-policy stop
printf '{"state_dir": "relative/dir"}\n' >"$WORK/state-rel.json"
check 2 "state_dir: must be an absolute path" --check-config "$WORK/state-rel.json"
check 2 "\-\-state-dir: must be 0 to 511 bytes" --check-config "$WORK/good.json" \
  --state-dir "/$(printf '%0600d' 0)"

check 2 "$WORK/missing.json" --check-config "$WORK/missing.json"
printf '{"block_size": ' >"$WORK/trunc.json"
check 2 "$WORK/trunc.json" --check-config "$WORK/trunc.json"
check 2 "block-size" --check-config "$WORK/good.json" --block-size 0
check 2 "needs one file" --check-config
check 0 "--check-config" --help
