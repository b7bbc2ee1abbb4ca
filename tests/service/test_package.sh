#!/bin/sh
# The Debian package, built by CPack from the install() rules (into a scratch
# directory, not the build tree), unpacked with dpkg-deb -x into a scratch
# root (never installed on this machine): every file where it belongs (the
# documentation the README links, with its links resolving), the control
# file declares the package and its library dependencies, the configs
# (trishaked.json, bench-1.json for trishaked@bench-1) are conffiles and passes the packaged daemon's --check-config, and
# the systemd unit passes `systemd-analyze verify` and scores "OK" in
# `systemd-analyze security --offline`.
set -eu
: "${TRISHAKE_BUILD:?}" "${TRISHAKE_VERSION:?}"
WORK=$(mktemp -d "${TMPDIR:-/tmp}/trishake-pkg.XXXXXX")
trap 'rm -rf "$WORK"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
for tool in cpack dpkg-deb dpkg-shlibdeps systemd-analyze; do
  command -v $tool >/dev/null 2>&1 ||
    fail "$tool not found: install cmake, dpkg-dev and systemd (tools/debian-packages.txt)"
done

timeout 600 cpack -G DEB --config "$TRISHAKE_BUILD/CPackConfig.cmake" -B "$WORK/pkg" \
  >"$WORK/cpack.log" 2>&1 || { tail -n 20 "$WORK/cpack.log" >&2; fail "cpack -G DEB"; }
DEB=$(ls "$WORK"/pkg/trishake_"$TRISHAKE_VERSION"_*.deb 2>/dev/null | head -n 1)
[ -n "$DEB" ] || fail "no trishake_${TRISHAKE_VERSION}_*.deb in $(ls "$WORK/pkg")"
echo "ok built $(basename "$DEB")"

ROOT=$WORK/root
dpkg-deb -x "$DEB" "$ROOT"
dpkg-deb -e "$DEB" "$WORK/control"
for f in usr/sbin/trishaked usr/bin/trishake usr/bin/trishake-fastdds usr/bin/trishake-table usr/bin/trishake-web; do
  [ -x "$ROOT/$f" ] || fail "/$f missing or not executable"
  ! ldd "$ROOT/$f" | grep -q 'not found' || fail "/$f: $(ldd "$ROOT/$f" | grep 'not found')"
done
[ -x "$ROOT/usr/bin/trishake-make-pki" ] || fail "/usr/bin/trishake-make-pki missing or not executable"
grep -q "openssl" "$WORK/control/control" || fail "the package does not depend on openssl"
for f in etc/trishake/trishaked.json etc/trishake/bench-1.json \
    usr/share/trishake/robots/paper-3prr.json \
    usr/share/trishake/cyclonedds-loopback.xml usr/share/trishake/cyclonedds-multicast.xml \
    usr/share/trishake/cyclonedds-unicast.xml "usr/lib/systemd/system/trishaked@.service" \
    usr/share/trishake/web/index.html usr/share/trishake/web/app.js usr/share/trishake/web/style.css \
    usr/share/trishake/web/uPlot.iife.min.js usr/share/trishake/web/uPlot.min.css; do
  [ -f "$ROOT/$f" ] || fail "/$f missing"
done
# The documentation the README links, linked as in the source tree.
for f in README.md server/README.md table/README.md docs/model.md docs/replay-elcentro-rho.png; do
  cmp "$ROOT/usr/share/doc/trishake/$f" "$TRISHAKE_SOURCE/$f" || fail "/usr/share/doc/trishake/$f"
done
for link in $(grep -oE '\]\([^)#]+\)' "$ROOT/usr/share/doc/trishake/README.md" | sed 's/^](//; s/)$//'); do
  [ -e "$ROOT/usr/share/doc/trishake/$link" ] || fail "installed README links $link, not installed"
done
cmp "$ROOT/usr/share/trishake/robots/paper-3prr.json" "$TRISHAKE_SOURCE/io/robots/paper-3prr.json" ||
  fail "packaged robot file differs"
# Nothing outside /etc and /usr, nothing under /usr/local.
dpkg-deb -c "$DEB" | awk '{print $6}' >"$WORK/files"
! grep -v -e '^\./$' -e '^\./etc/' -e '^\./usr/' "$WORK/files" || fail "files outside /etc and /usr"
! grep -q '^\./usr/local' "$WORK/files" || fail "files under /usr/local"
echo "ok $(grep -cv '/$' "$WORK/files") files in place"

C=$WORK/control/control
grep -qx 'Package: trishake' "$C" || fail "control: Package"
grep -qx "Version: $TRISHAKE_VERSION" "$C" || fail "control: Version"
grep -q '^Maintainer: .*@' "$C" || fail "control: Maintainer"
grep -q '^Description: .' "$C" || fail "control: Description"
for lib in libddsc0debian libjansson4 libgsl libsystemd0 libfastrtps libc6; do
  grep '^Depends:' "$C" | grep -q "$lib" || fail "control: Depends lacks $lib: $(grep '^Depends' "$C")"
done
grep -qx '/etc/trishake/trishaked.json' "$WORK/control/conffiles" || fail "config is no conffile"
grep -qx '/etc/trishake/bench-1.json' "$WORK/control/conffiles" || fail "bench-1.json is no conffile"
echo "ok control: $(grep '^Depends' "$C")"

# The packaged config names the packaged robot file; the packaged daemon
# accepts both (paths moved into the scratch root).
grep -q '"robot_file": "/usr/share/trishake/robots/paper-3prr.json"' \
  "$ROOT/etc/trishake/trishaked.json" || fail "config does not name the installed robot file"
# bench-1.json: what `systemctl start trishaked@bench-1` reads.
sed "s|\"/usr/share/|\"$ROOT/usr/share/|" "$ROOT/etc/trishake/bench-1.json" >"$WORK/bench-1.json"
timeout 10 "$ROOT/usr/sbin/trishaked" --check-config "$WORK/bench-1.json" --bench bench-1 ||
  fail "packaged config refused"

U=$ROOT/usr/lib/systemd/system/trishaked@.service
# The state directory (server/README.md, "Faults"): systemd creates it, the
# daemon is pointed at it.
for line in 'Type=notify' \
    'ExecStart=/usr/sbin/trishaked --config /etc/trishake/%i.json --bench %i --state-dir /var/lib/trishake/%i' \
    'StateDirectory=trishake/%i' \
    'DynamicUser=yes' 'Restart=on-failure' 'NoNewPrivileges=yes' 'ProtectSystem=strict'; do
  grep -qxF "$line" "$U" || fail "unit lacks: $line"
done
# verify checks the commands exist: point them at the scratch root (the
# packaged path itself was checked just above).
mkdir "$WORK/units"
sed "s|/usr/sbin/trishaked|$ROOT/usr/sbin/trishaked|g" "$U" >"$WORK/units/trishaked@.service"
timeout 60 systemd-analyze verify "$WORK/units/trishaked@bench-1.service" >"$WORK/verify" 2>&1 ||
  fail "systemd-analyze verify: $(cat "$WORK/verify")"
[ ! -s "$WORK/verify" ] || fail "systemd-analyze verify warns: $(cat "$WORK/verify")"
echo "ok systemd-analyze verify trishaked@bench-1.service"
timeout 60 systemd-analyze security --offline=yes "$WORK/units/trishaked@bench-1.service" \
  >"$WORK/security" 2>&1 || fail "systemd-analyze security: $(tail -n 3 "$WORK/security")"
level=$(sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\) .*/\1/p' "$WORK/security")
[ -n "$level" ] || fail "no exposure level in: $(tail -n 3 "$WORK/security")"
awk -v l="$level" 'BEGIN { exit !(l <= 2.5) }' || fail "exposure $level > 2.5"
# The packaged config puts the run thread at SCHED_FIFO; a unit that
# restricted real time would refuse it (the daemon would warn and run
# without it).
grep -q '"realtime": "on"' "$ROOT/etc/trishake/trishaked.json" || fail "packaged config lacks \"realtime\": \"on\""
grep -q 'RestrictRealtime=.*may acquire realtime scheduling' "$WORK/security" ||
  fail "the unit restricts real time, which the packaged config asks for: $(grep RestrictRealtime "$WORK/security")"
grep -qx 'LimitRTPRIO=40' "$U" || fail "unit lacks LimitRTPRIO=40"
echo "ok the packaged config asks for real time (SCHED_FIFO 40) and the unit allows it"
echo "ok systemd-analyze security: exposure $level"
