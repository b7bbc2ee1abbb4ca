# The daemon refuses to start secure with missing or invalid credentials,
# exit 2 with a message naming what is wrong; no DDS traffic needed, but it
# runs on its own domain (100) all the same.
. "$(dirname "$0")/secure.sh"
D=100
bad=$WORK/bad
try_daemon() { # WANT_PATTERN: trishaked --secure $bad exits 2 saying so
  expect_fail 2 "$1" timeout 20 "$BIN/trishaked" --domain $D --secure "$bad"
}

# A directory that does not exist, then each file missing in turn.
rm -rf "$bad"
try_daemon "--secure: $bad/identity_ca.pem: No such file"
for f in identity_ca.pem cert.pem key.pem permissions_ca.pem governance.p7s permissions.p7s; do
  rm -rf "$bad"; cp -r "$PKI/daemon" "$bad"; rm "$bad/$f"
  try_daemon "--secure: $bad/$f: No such file"
done
# --check-config says the same, without starting.
echo '{}' > "$WORK/empty.json"
expect_fail 2 "$bad/permissions.p7s: No such file" \
  timeout 20 "$BIN/trishaked" --check-config "$WORK/empty.json" --secure "$bad"

# A certificate of another identity CA.
rm -rf "$bad"; cp -r "$PKI/daemon" "$bad"; cp "$PKI_HIGH/daemon/cert.pem" "$PKI_HIGH/daemon/key.pem" "$bad/"
try_daemon "cert.pem: rejected by the identity CA .*(signature failure|local issuer)"
# An expired certificate (made with --days -1).
rm -rf "$bad"; cp -r "$PKI/expired" "$bad"
try_daemon "cert.pem: rejected by the identity CA .*certificate has expired"
# A key that is not the certificate's.
rm -rf "$bad"; cp -r "$PKI/daemon" "$bad"; cp "$PKI/operator/key.pem" "$bad/"
try_daemon "key.pem: is not the key of"
# Permissions signed by another permissions CA.
rm -rf "$bad"; cp -r "$PKI/daemon" "$bad"; cp "$PKI_HIGH/daemon/permissions.p7s" "$bad/"
try_daemon "permissions.p7s: not signed by the permissions CA"
# Garbage in place of the governance.
rm -rf "$bad"; cp -r "$PKI/daemon" "$bad"; echo garbage > "$bad/governance.p7s"
try_daemon "governance.p7s: not an S/MIME signed document"
# Well signed, but another identity's permissions: only the plugins can
# tell (the subject differs), and the daemon says which directory.
rm -rf "$bad"; cp -r "$PKI/daemon" "$bad"; cp "$PKI/operator/permissions.p7s" "$bad/"
try_daemon "--secure $bad: the DDS Security plugins refused these credentials"

# A client with bad credentials: the same checks, its own exit status 1.
expect_fail 1 "--secure: $bad/nothing/identity_ca.pem: No such file" \
  timeout 20 "$BIN/trishake" status --domain $D --secure "$bad/nothing"
expect_fail 1 "cert.pem: rejected by the identity CA .*certificate has expired" \
  timeout 20 "$BIN/trishake" submit --domain $D --secure "$PKI/expired" --profile paper-1 --out -
# trishake-fastdds: the same missing file, named.
expect_fail 1 "--secure .*/nothing: No such file" \
  timeout 20 "$BIN/trishake-fastdds" status --domain $D --secure "$bad/nothing"
echo ok
